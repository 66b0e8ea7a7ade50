// CHARMM / NAMD / X-PLOR DCD: Fortran unformatted records (4- or 8-byte length markers, either
// byte order). Header record "CORD" + 20 ints, title record, atom count, optional free-atom list
// (fixed atoms: later frames hold only the free ones), then per frame an optional 6-double unit
// cell, X, Y, Z float records and an optional 4th dimension. Frames have a fixed size, so the
// index is arithmetic; only a short last frame is damage.
#include <cmath>
#include <bit>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <cstring>
#include <type_traits>
#include <vector>

#include "io/traj/readers.hpp"

namespace tessera::io::traj {
namespace {

constexpr double kAkmaPs = 0.0488882129;  // AKMA time unit in ps (MDAnalysis: 4.888821e-14 s)

class DcdReader final : public mol::TrajectoryReader {
 public:
  DcdReader(const std::filesystem::path& path) : file_(path) { read_header(); }

  std::size_t frame_count() const override { return frames_; }
  std::size_t atom_count() const override { return natoms_; }
  const char* format() const override { return "DCD"; }

  void read_frame(std::size_t i, mol::Frame& out) override {
    if (i >= frames_) throw Error(StatusCode::invalid_input, "DCD frame index out of range");
    if (i > 0 && nfixed_ != 0 && first_positions_.empty()) {
      mol::Frame f0;
      read_frame(0, f0);
    }
    std::uint64_t off = i == 0 ? first_frame_ : first_frame_ + first_size_ + (i - 1) * other_size_;
    const std::size_t bytes = std::size_t(i == 0 ? first_size_ : other_size_);
    const unsigned char* p = file_.view(off, bytes);
    if (!p) {
      buf_.resize(bytes);
      if (file_.read_at(off, buf_.data(), bytes) != bytes) throw_frame_error(file_, i, off, "file ends inside the frame");
      p = buf_.data();
    }
    out.index = i;
    out.step = std::int64_t(istart_) + std::int64_t(i) * nsavc_;
    out.time_ps = (double(i) + (nsavc_ ? double(istart_) / nsavc_ : 0.0)) * dt_ps_;
    out.box = {};
    if (has_cell_) {
      double uc[6];
      p = record(p, 48, i, off);
      for (int k = 0; k < 6; ++k) uc[k] = f64(p - 48 - marker_ + 8 * k + 0);
      set_box(uc, out.box);
    }
    const std::size_t n = (i == 0 || nfixed_ == 0) ? natoms_ : free_.size();
    if (i == 0 || nfixed_ == 0) out.positions.resize(natoms_);
    else out.positions = first_positions_;
    const unsigned char* axes[3];
    for (int axis = 0; axis < 3; ++axis) {
      axes[axis] = record(p, 4 * n, i, off) - 4 * n - marker_;
      p = axes[axis] + 4 * n + marker_;
    }
    if (n == natoms_) {
      interleave(axes, n, out.positions.data());  // one pass, contiguous writes
    } else {
      for (int axis = 0; axis < 3; ++axis) scatter(axes[axis], n, axis, free_.data(), out.positions.data());
    }
    if (i == 0 && nfixed_ != 0) first_positions_ = out.positions;
  }

 private:
  // The three coordinate records (x, y, z blocks) into interleaved positions in one pass.
  void interleave(const unsigned char* const axes[3], std::size_t n, glm::vec3* pos) const {
    // Straight float stores (a 12-byte temporary made GCC bounce every atom through the stack),
    // and an SSE2 transpose of four atoms where the byte order is native.
    float* out = &pos[0].x;
    auto loop = [&](auto swap) {
      const unsigned char *x = axes[0], *y = axes[1], *z = axes[2];
      std::size_t a = 0;
#if defined(__SSE2__)
      if constexpr (!decltype(swap)::value) {
        // Four atoms at a time: (x0..x3, y0..y3, z0..z3) -> x0 y0 z0 x1 | y1 z1 x2 y2 | z2 x3 y3 z3.
        for (; a + 4 <= n; a += 4) {
          const __m128 vx = _mm_loadu_ps(reinterpret_cast<const float*>(x + 4 * a));
          const __m128 vy = _mm_loadu_ps(reinterpret_cast<const float*>(y + 4 * a));
          const __m128 vz = _mm_loadu_ps(reinterpret_cast<const float*>(z + 4 * a));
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
        out[3 * a] = std::bit_cast<float>(vx);
        out[3 * a + 1] = std::bit_cast<float>(vy);
        out[3 * a + 2] = std::bit_cast<float>(vz);
      }
    };
    if (swap_) loop(std::true_type{});
    else loop(std::false_type{});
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
  // the pointer past it.
  const unsigned char* record(const unsigned char* p, std::size_t len, std::size_t frame, std::uint64_t off) {
    if (marker(p) != len || marker(p + marker_ + len) != len)
      throw_frame_error(file_, frame, off + std::uint64_t(p - buf_.data()), "record length marker mismatch (corrupt DCD)");
    return p + 2 * marker_ + len;
  }

  std::uint64_t marker(const unsigned char* p) const {
    if (marker_ == 4) return std::uint32_t(i32(p));
    std::uint64_t v;
    std::memcpy(&v, p, 8);
    return swap_ ? __builtin_bswap64(v) : v;
  }
  std::int32_t i32(const unsigned char* p) const {
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return std::int32_t(swap_ ? __builtin_bswap32(v) : v);
  }
  float f32(const unsigned char* p) const {
    std::uint32_t v = std::uint32_t(i32(p));
    float f;
    std::memcpy(&f, &v, 4);
    return f;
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

  void read_header() {
    unsigned char h[16];
    if (file_.read_at(0, h, 16) != 16) throw ParseError(SourceLocation{file_.path().string()}, "too short for a DCD file");
    if (std::memcmp(h + 4, "CORD", 4) == 0) marker_ = 4;
    else if (std::memcmp(h + 8, "CORD", 4) == 0) marker_ = 8;
    else throw ParseError(SourceLocation{file_.path().string()}, "no \"CORD\" signature: not a DCD file");
    swap_ = false;
    if (marker(h) != 84) {
      swap_ = true;
      if (marker(h) != 84) throw ParseError(SourceLocation{file_.path().string()}, "first record is not 84 bytes long");
    }
    // Header, title and atom-count records, then the free-atom list when atoms are fixed.
    std::vector<unsigned char> head(std::size_t(std::min<std::uint64_t>(file_.size(), 1 << 20)));
    head.resize(file_.read_at(0, head.data(), head.size()));
    auto need = [&](std::uint64_t end) {
      if (end > head.size()) {
        if (end > file_.size()) throw ParseError(SourceLocation{file_.path().string()}, "file ends inside the DCD header");
        std::size_t old = head.size();
        head.resize(std::size_t(end));
        file_.read_exact(old, head.data() + old, head.size() - old, "DCD header");
      }
    };
    auto rec = [&](std::uint64_t at, std::uint64_t& len) -> std::uint64_t {  // returns payload offset
      need(at + marker_);
      len = marker(head.data() + at);
      need(at + 2 * marker_ + len);
      if (marker(head.data() + at + marker_ + len) != len)
        throw ParseError(SourceLocation{file_.path().string()},
                         "byte " + std::to_string(at) + ": DCD header record markers disagree");
      return at + marker_;
    };
    std::uint64_t len = 0;
    std::uint64_t p = rec(0, len);
    const unsigned char* c = head.data() + p;
    const bool charmm = i32(c + 80) != 0;
    istart_ = i32(c + 8);
    nsavc_ = i32(c + 12);
    nfixed_ = i32(c + 36);
    double delta = charmm ? double(f32(c + 40)) : f64(c + 40);
    has_cell_ = charmm && i32(c + 44) != 0;
    has_4d_ = charmm && i32(c + 48) == 1;
    dt_ps_ = delta * nsavc_ * kAkmaPs;
    std::uint64_t at = p + len + marker_;
    rec(at, len);  // title
    at += 2 * marker_ + len;
    p = rec(at, len);
    if (len != 4) throw ParseError(SourceLocation{file_.path().string()}, "atom-count record is not 4 bytes");
    std::int32_t n = i32(head.data() + p);
    if (n <= 0) throw ParseError(SourceLocation{file_.path().string()}, "atom count " + std::to_string(n));
    natoms_ = std::size_t(n);
    at = p + len + marker_;
    if (nfixed_ < 0 || (nfixed_ > 0 && std::size_t(nfixed_) >= natoms_))
      throw ParseError(SourceLocation{file_.path().string()}, "fixed atom count " + std::to_string(nfixed_));
    if (nfixed_ > 0) {
      p = rec(at, len);
      const std::size_t nfree = natoms_ - std::size_t(nfixed_);
      if (len != 4 * nfree) throw ParseError(SourceLocation{file_.path().string()}, "free-atom list has the wrong length");
      free_.resize(nfree);
      for (std::size_t k = 0; k < nfree; ++k) {
        std::int32_t idx = i32(head.data() + p + 4 * k);
        if (idx < 1 || std::size_t(idx) > natoms_)
          throw ParseError(SourceLocation{file_.path().string()}, "free-atom index " + std::to_string(idx) + " out of range");
        free_[k] = std::size_t(idx - 1);
      }
      at = p + len + marker_;
    }
    first_frame_ = at;
    const std::uint64_t cell = has_cell_ ? 48 + 2 * marker_ : 0;
    const std::uint64_t dims = 3 + (has_4d_ ? 1 : 0);
    first_size_ = cell + dims * (4 * natoms_ + 2 * marker_);
    other_size_ = nfixed_ ? cell + dims * (4 * free_.size() + 2 * marker_) : first_size_;
    const std::uint64_t body = file_.size() - first_frame_;
    if (body < first_size_) {
      damage_.damaged = file_.size() > first_frame_;
      frames_ = 0;
      throw ParseError(SourceLocation{file_.path().string()}, "byte " + std::to_string(first_frame_) +
                                                                  ": file ends inside frame 0 (no complete frame)");
    }
    frames_ = 1 + std::size_t((body - first_size_) / other_size_);
    const std::uint64_t tail = (body - first_size_) % other_size_;
    if (tail != 0) {
      FrameIndex tmp;
      mark_damage(tmp, file_, frames_, first_frame_ + first_size_ + (frames_ - 1) * other_size_,
                  "file ends inside the frame (truncated, " + std::to_string(tail) + " of " +
                      std::to_string(other_size_) + " bytes)");
      damage_ = tmp.damage;
    }
  }

  BinaryFile file_;
  int marker_ = 4;
  bool swap_ = false;
  bool has_cell_ = false, has_4d_ = false;
  std::int32_t istart_ = 0, nsavc_ = 1, nfixed_ = 0;
  double dt_ps_ = 0;
  std::size_t natoms_ = 0, frames_ = 0;
  std::vector<std::size_t> free_;
  std::uint64_t first_frame_ = 0, first_size_ = 0, other_size_ = 0;
  std::vector<unsigned char> buf_;
  std::vector<glm::vec3> first_positions_;  // fixed atoms keep their frame-0 positions
};

}  // namespace

std::unique_ptr<mol::TrajectoryReader> open_dcd(const std::filesystem::path& path, const TrajectoryOpenOptions&) {
  return std::make_unique<DcdReader>(path);
}

}  // namespace tessera::io::traj
