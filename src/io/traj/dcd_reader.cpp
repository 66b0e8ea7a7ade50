// CHARMM / NAMD / X-PLOR DCD: Fortran unformatted records (4- or 8-byte length markers, either
// byte order). Header (dcd_layout.cpp), then per frame an optional 6-double unit cell, X, Y, Z
// float records and an optional 4th dimension. Frames have a fixed size, so the index is
// arithmetic; opening still checks the leading record marker of every frame (one 8-byte read per
// frame), which finds a second header where DCD files were concatenated: its frames continue the
// trajectory when the atom count matches, else the file is damaged there.
#include <algorithm>
#include <bit>
#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <cstring>
#include <type_traits>
#include <vector>

#include "io/traj/dcd_layout.hpp"
#include "io/traj/readers.hpp"

namespace tessera::io::traj {
namespace {

struct Segment {
  DcdLayout layout;
  std::size_t first_index = 0;              // trajectory frame number of this header's frame 0
  std::size_t frames = 0;
  std::vector<glm::vec3> first_positions;   // fixed atoms keep their positions of the segment's frame 0
};

class DcdReader final : public mol::TrajectoryReader {
 public:
  DcdReader(const std::filesystem::path& path) : file_(path) { index(); }

  std::size_t frame_count() const override { return frames_; }
  std::size_t atom_count() const override { return natoms_; }
  const char* format() const override { return "DCD"; }

  void read_frame(std::size_t i, mol::Frame& out) override {
    if (i >= frames_) throw Error(StatusCode::invalid_input, "DCD frame index out of range");
    auto it = std::upper_bound(segments_.begin(), segments_.end(), i,
                               [](std::size_t v, const Segment& s) { return v < s.first_index; });
    Segment& seg = *(it - 1);
    const DcdLayout& L = seg.layout;
    const std::size_t k = i - seg.first_index;
    if (k > 0 && L.nfixed != 0 && seg.first_positions.empty()) {
      mol::Frame f0;
      read_frame(seg.first_index, f0);
    }
    const std::uint64_t off = L.frame_offset(k);
    const std::size_t bytes = std::size_t(k == 0 ? L.first_size : L.other_size);
    const unsigned char* base = file_.view(off, bytes);
    if (!base) {
      buf_.resize(bytes);
      if (file_.read_at(off, buf_.data(), bytes) != bytes) throw_frame_error(file_, i, off, "file ends inside the frame");
      base = buf_.data();
    }
    const unsigned char* p = base;
    out.index = i;
    out.step = std::int64_t(L.istart) + std::int64_t(k) * L.nsavc;
    out.time_ps = (double(k) + (L.nsavc ? double(L.istart) / L.nsavc : 0.0)) * L.dt_ps;
    out.box = {};
    const std::uint64_t m = std::uint64_t(L.marker);
    if (L.has_cell) {
      const unsigned char* q = record(L, p, 48, i, off, base);
      double uc[6];
      for (int c = 0; c < 6; ++c) uc[c] = f64(q + 8 * c);
      set_box(uc, out.box);
      p = q + 48 + m;
    }
    const bool full = k == 0 || L.nfixed == 0;
    const std::size_t n = full ? natoms_ : L.free.size();
    if (full) out.positions.resize(natoms_);
    else out.positions = seg.first_positions;
    const unsigned char* axes[3];
    for (int axis = 0; axis < 3; ++axis) {
      axes[axis] = record(L, p, 4 * n, i, off, base);
      p = axes[axis] + 4 * n + m;
    }
    if (L.has_4d) record(L, p, 4 * n, i, off, base);
    bool finite = true;
    if (n == natoms_) {
      finite = interleave(axes, n, out.positions.data());  // one pass, contiguous writes
    } else {
      for (int axis = 0; axis < 3; ++axis) scatter(axes[axis], n, axis, L.free.data(), out.positions.data());
    }
    if (!finite || n != natoms_) check_finite_positions(file_, i, off, out.positions);
    if (k == 0 && L.nfixed != 0) seg.first_positions = out.positions;
  }

 private:
  // The three coordinate records (x, y, z blocks) into interleaved positions in one pass.
  // Returns false when a value may not be finite (the caller then checks exactly), found on the
  // way rather than in a second pass over the frame.
  bool interleave(const unsigned char* const axes[3], std::size_t n, glm::vec3* pos) const {
    // Straight float stores (a 12-byte temporary made GCC bounce every atom through the stack),
    // and an SSE2 transpose of four atoms where the byte order is native.
    float* out = &pos[0].x;
    std::uint32_t bad = 0;
    auto loop = [&](auto swap) {
      const unsigned char *x = axes[0], *y = axes[1], *z = axes[2];
      std::size_t a = 0;
#if defined(__SSE2__)
      if constexpr (!decltype(swap)::value) {
        // Four atoms at a time: (x0..x3, y0..y3, z0..z3) -> x0 y0 z0 x1 | y1 z1 x2 y2 | z2 x3 y3 z3.
        // A running sum of all coordinates: inf and NaN survive addition, so a finite sum means
        // every value was finite (an overflowing sum of finite values only costs the exact
        // check). Three adds per four atoms, one on the loop-carried chain.
        __m128 sum = _mm_setzero_ps();
        for (; a + 4 <= n; a += 4) {
          const __m128 vx = _mm_loadu_ps(reinterpret_cast<const float*>(x + 4 * a));
          const __m128 vy = _mm_loadu_ps(reinterpret_cast<const float*>(y + 4 * a));
          const __m128 vz = _mm_loadu_ps(reinterpret_cast<const float*>(z + 4 * a));
          sum = _mm_add_ps(sum, _mm_add_ps(_mm_add_ps(vx, vy), vz));
          const __m128 xy01 = _mm_unpacklo_ps(vx, vy);                        // x0 y0 x1 y1
          const __m128 xy23 = _mm_unpackhi_ps(vx, vy);                        // x2 y2 x3 y3
          const __m128 z0x1 = _mm_shuffle_ps(vz, vx, _MM_SHUFFLE(1, 1, 0, 0));   // z0 z0 x1 x1
          const __m128 y1z1 = _mm_shuffle_ps(vy, vz, _MM_SHUFFLE(1, 1, 1, 1));   // y1 y1 z1 z1
          const __m128 z2x3 = _mm_shuffle_ps(vz, xy23, _MM_SHUFFLE(2, 2, 2, 2)); // z2 z2 x3 x3
          const __m128 y3z3 = _mm_shuffle_ps(xy23, vz, _MM_SHUFFLE(3, 3, 3, 2)); // x3 y3 z3 z3
          float* d = out + 3 * a;
          _mm_storeu_ps(d, _mm_shuffle_ps(xy01, z0x1, _MM_SHUFFLE(2, 0, 1, 0)));
          _mm_storeu_ps(d + 4, _mm_shuffle_ps(y1z1, xy23, _MM_SHUFFLE(1, 0, 2, 0)));
          _mm_storeu_ps(d + 8, _mm_shuffle_ps(z2x3, y3z3, _MM_SHUFFLE(2, 1, 2, 0)));
        }
        alignas(16) float lanes[4];
        _mm_store_ps(lanes, sum);
        for (float v : lanes) bad |= std::uint32_t(!std::isfinite(v));
      }
#endif
      for (; a < n; ++a) {
        std::uint32_t vx, vy, vz;
        std::memcpy(&vx, x + 4 * a, 4);
        std::memcpy(&vy, y + 4 * a, 4);
        std::memcpy(&vz, z + 4 * a, 4);
        if constexpr (decltype(swap)::value) {
          vx = __builtin_bswap32(vx);
          vy = __builtin_bswap32(vy);
          vz = __builtin_bswap32(vz);
        }
        bad |= std::uint32_t((vx & 0x7f800000u) == 0x7f800000u) | std::uint32_t((vy & 0x7f800000u) == 0x7f800000u) |
               std::uint32_t((vz & 0x7f800000u) == 0x7f800000u);
        out[3 * a] = std::bit_cast<float>(vx);
        out[3 * a + 1] = std::bit_cast<float>(vy);
        out[3 * a + 2] = std::bit_cast<float>(vz);
      }
    };
    if (swap_) loop(std::true_type{});
    else loop(std::false_type{});
    return bad == 0;
  }

  // One coordinate record into one axis of the positions; byte order fixed per loop so the
  // compiler vectorises it.
  void scatter(const unsigned char* q, std::size_t n, int axis, const std::size_t* index, glm::vec3* pos) const {
    float* base = &pos[0].x + axis;
    auto loop = [&](auto swap, auto indexed) {
      for (std::size_t a = 0; a < n; ++a) {
        std::uint32_t v;
        std::memcpy(&v, q + 4 * a, 4);
        if constexpr (decltype(swap)::value) v = __builtin_bswap32(v);
        float f;
        std::memcpy(&f, &v, 4);
        if constexpr (decltype(indexed)::value) base[3 * index[a]] = f;
        else base[3 * a] = f;
      }
    };
    if (swap_) index ? loop(std::true_type{}, std::true_type{}) : loop(std::true_type{}, std::false_type{});
    else index ? loop(std::false_type{}, std::true_type{}) : loop(std::false_type{}, std::false_type{});
  }

  // Checks the record at p (leading marker, payload of `len` bytes, trailing marker) and returns
  // its payload; errors name the byte offset of the marker in the file.
  const unsigned char* record(const DcdLayout& L, const unsigned char* p, std::size_t len, std::size_t frame,
                              std::uint64_t off, const unsigned char* base) const {
    const std::uint64_t at = off + std::uint64_t(p - base);
    const std::uint64_t lead = dcd_marker(L, p);
    if (lead != len)
      throw_frame_error(file_, frame, at, "record length marker is " + std::to_string(lead) + ", expected " +
                                              std::to_string(len) + " (corrupt DCD)");
    if (dcd_marker(L, p + L.marker + len) != len)
      throw_frame_error(file_, frame, at + std::uint64_t(L.marker) + len,
                        "trailing record marker does not match the leading one (corrupt DCD)");
    return p + L.marker;
  }

  double f64(const unsigned char* p) const {
    std::uint64_t v;
    std::memcpy(&v, p, 8);
    if (swap_) v = __builtin_bswap64(v);
    double d;
    std::memcpy(&d, &v, 8);
    return d;
  }

  // Unit cell as MDAnalysis reads it: stored [A, gamma, B, beta, alpha, C]; angles as cosines
  // (CHARMM, NAMD > 2.5) when all three lie in [-1, 1], else degrees (NAMD 2.5) or, when lengths
  // or angles are implausible, CHARMM's symmetric box matrix.
  static void set_box(const double uc6[6], mol::Box& box) {
    double uc[6] = {uc6[0], uc6[2], uc6[5], uc6[4], uc6[3], uc6[1]};
    auto cosine = [](double c) { return c >= -1.0 && c <= 1.0; };
    if (cosine(uc[3]) && cosine(uc[4]) && cosine(uc[5])) {
      for (int k = 3; k < 6; ++k) uc[k] = 90.0 - std::asin(uc[k]) * 90.0 / (3.14159265358979323846 / 2);
    } else if (uc[0] < 0 || uc[1] < 0 || uc[2] < 0 || uc[3] < 0 || uc[4] < 0 || uc[5] < 0 || uc[3] > 180 ||
               uc[4] > 180 || uc[5] > 180) {
      const double* h = uc6;
      mol::Box b = mol::Box::from_vectors(glm::vec3(h[0], h[1], h[3]), glm::vec3(h[1], h[2], h[4]),
                                          glm::vec3(h[3], h[4], h[5]));
      box = b;
      return;
    }
    if (!(uc[0] > 0) || !(uc[1] > 0) || !(uc[2] > 0)) return;  // zero cell: none
    box.present = true;
    for (int k = 0; k < 3; ++k) {
      box.lengths[k] = float(uc[k]);
      box.angles_deg[k] = float(uc[3 + k]);
    }
  }

  // Frames of each header in turn; a header found where a frame should start opens the next
  // segment. Stops, with damage_ set, at the first frame whose marker is wrong or that is cut.
  void index() {
    segments_.push_back({read_dcd_header(file_, 0), 0, 0, {}});
    natoms_ = segments_[0].layout.natoms;
    swap_ = segments_[0].layout.swap;
    for (;;) {
      Segment& s = segments_.back();
      const DcdLayout& L = s.layout;
      std::uint64_t off = L.first_frame;
      std::size_t k = 0;
      bool header = false;
      while (off < file_.size() && !damage_.damaged) {
        const std::size_t frame = s.first_index + k;
        const std::uint64_t bytes = k == 0 ? L.first_size : L.other_size;
        unsigned char h[8];
        const std::size_t have = file_.read_at(off, h, std::size_t(L.marker));
        const std::uint64_t want = L.first_record_length(k);
        if (have == std::size_t(L.marker) && dcd_marker(L, h) == want) {
          if (off + bytes > file_.size()) {
            damage(frame, off, "file ends inside the frame (truncated, " + std::to_string(file_.size() - off) +
                                   " of " + std::to_string(bytes) + " bytes)");
            break;
          }
          ++k;
          off += bytes;
          continue;
        }
        if (dcd_header_starts_at(file_, off)) {
          header = true;
          break;
        }
        // A bad marker where the next frame starts right (or the file ends exactly) is damage of
        // this frame only: keep it in the index, read_frame names it, --skip-bad-frames steps over.
        if (off + bytes <= file_.size()) {
          unsigned char g[8];
          const std::uint64_t next = off + bytes;
          const bool at_end = next == file_.size();
          const bool next_ok = !at_end && file_.read_at(next, g, std::size_t(L.marker)) == std::size_t(L.marker) &&
                               dcd_marker(L, g) == L.first_record_length(k + 1);
          if (at_end || next_ok || dcd_header_starts_at(file_, next)) {
            ++k;
            off = next;
            continue;
          }
        }
        if (have < std::size_t(L.marker)) damage(frame, off, "file ends inside the frame (truncated)");
        else
          damage(frame, off, "record length marker is " + std::to_string(dcd_marker(L, h)) + ", expected " +
                                 std::to_string(want) + " (corrupt DCD)");
      }
      s.frames = k;
      frames_ = s.first_index + k;
      if (!header) break;
      // A second header: files concatenated with cat. Its frames continue the trajectory when it
      // describes the same atoms in the same encoding.
      DcdLayout next;
      try {
        next = read_dcd_header(file_, off);
      } catch (const ParseError& e) {
        damage(frames_, off, std::string("a second DCD header (concatenated files?) cannot be read: ") + e.what());
        break;
      }
      if (next.natoms != natoms_) {
        damage(frames_, off, "a second DCD header (concatenated files) for " + std::to_string(next.natoms) +
                                 " atoms, not " + std::to_string(natoms_));
        break;
      }
      if (next.swap != swap_ || next.marker != L.marker) {
        damage(frames_, off, "a second DCD header (concatenated files) in another byte order or marker width");
        break;
      }
      segments_.push_back({std::move(next), frames_, 0, {}});
    }
    if (frames_ == 0)
      throw ParseError(SourceLocation{file_.path().string()},
                       damage_.damaged ? damage_.message.substr(damage_.message.find(": ") + 2)
                                       : "byte " + std::to_string(segments_[0].layout.first_frame) +
                                             ": no complete frame after the header");
    if (segments_.size() > 1 && segments_.back().frames == 0 && !damage_.damaged) segments_.pop_back();
  }

  void damage(std::size_t frame, std::uint64_t off, const std::string& what) {
    FrameIndex tmp;
    mark_damage(tmp, file_, frame, off, what);
    damage_ = tmp.damage;
  }

  BinaryFile file_;
  bool swap_ = false;
  std::size_t natoms_ = 0, frames_ = 0;
  std::vector<Segment> segments_;
  std::vector<unsigned char> buf_;
};

}  // namespace

std::unique_ptr<mol::TrajectoryReader> open_dcd(const std::filesystem::path& path, const TrajectoryOpenOptions&) {
  return std::make_unique<DcdReader>(path);
}

}  // namespace tessera::io::traj
