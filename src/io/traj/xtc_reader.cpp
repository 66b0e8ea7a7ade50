// GROMACS XTC: per frame a big-endian header (magic 1995, natoms, step, time, box in nm) and the
// compressed coordinates. The index scan reads only the 92-byte header of each frame and jumps by
// the compressed byte count, so it touches a few KB of a GB file.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "io/traj/indexed_reader.hpp"
#include "io/traj/xdr_coords.hpp"

namespace tessera::io::traj {
namespace {

constexpr std::int32_t kMagic = 1995;
constexpr std::int32_t kMagicLarge = 2023;  // GROMACS 2023+: 64-bit compressed byte count
constexpr std::size_t kHeaderBytes = 92;    // up to and including the byte count

struct FrameLayout {
  std::uint64_t bytes = 0;  // whole frame on disk
  const char* error = nullptr;
};

FrameLayout frame_layout(const unsigned char* h, std::size_t have, std::int32_t& natoms_out) {
  FrameLayout l;
  if (have < 56) { l.error = "frame header cut short"; return l; }
  std::int32_t magic = load_be_i32(h);
  if (magic != kMagic && magic != kMagicLarge) { l.error = "bad magic number (not an XTC frame)"; return l; }
  std::int32_t natoms = load_be_i32(h + 4);
  if (natoms <= 0 || load_be_i32(h + 52) != natoms) { l.error = "inconsistent atom count"; return l; }
  natoms_out = natoms;
  if (natoms <= 9) { l.bytes = 56 + 12ull * std::uint64_t(natoms); return l; }
  std::uint64_t need = magic == kMagicLarge ? 96 : 92;
  if (have < need) { l.error = "frame header cut short"; return l; }
  std::uint64_t count = magic == kMagicLarge
                            ? (std::uint64_t(load_be32(h + 88)) << 32) | load_be32(h + 92)
                            : std::uint64_t(std::uint32_t(load_be_i32(h + 88)));
  if (magic == kMagic && load_be_i32(h + 88) < 0) { l.error = "negative compressed size"; return l; }
  l.bytes = need + ((count + 3) & ~std::uint64_t(3));
  // The densest run encoding still spends more than a bit per atom; a larger count is a header
  // that lies, and must not size a buffer.
  if (std::uint64_t(natoms) > 8 * count + 64) { l.error = "atom count is too large for the compressed size"; return l; }
  return l;
}

class XtcReader final : public IndexedReader {
 public:
  XtcReader(const std::filesystem::path& path, const TrajectoryOpenOptions& opt) : IndexedReader(path) {
    open_index(opt, "xtc", [this] { return scan(); }, "byte 0: no frames (the file is empty)");
  }

  const char* format() const override { return "XTC"; }

  void read_frame(std::size_t i, mol::Frame& out) override {
    const auto [off, bytes] = read_frame_bytes(i, buf_, kXtcPadding);
    const unsigned char* h = buf_.data();
    std::int32_t natoms = 0;
    FrameLayout l = frame_layout(h, bytes, natoms);
    if (l.error) throw_frame_error(file_, i, off, l.error);
    if (std::size_t(natoms) != atom_count()) throw_frame_error(file_, i, off, "atom count differs from frame 0");
    out.index = i;
    out.step = load_be_i32(h + 8);
    out.time_ps = load_be_f32(h + 12);
    glm::vec3 v[3];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) v[r][c] = load_be_f32(h + 16 + 4 * (3 * r + c)) * 10.0f;
    out.box = mol::Box::from_vectors(v[0], v[1], v[2]);
    out.positions.resize(std::size_t(natoms));
    float* xyz = &out.positions[0].x;
    check_finite_box(file_, i, off, out.box);
    if (natoms <= 9) {
      for (int k = 0; k < 3 * natoms; ++k) xyz[k] = load_be_f32(h + 56 + 4 * k) * 10.0f;
      check_finite_positions(file_, i, off, out.positions);
      return;
    }
    XtcCompressedHeader ch;
    ch.precision = load_be_f32(h + 56);
    for (int k = 0; k < 3; ++k) {
      ch.minint[k] = load_be_i32(h + 60 + 4 * k);
      ch.maxint[k] = load_be_i32(h + 72 + 4 * k);
    }
    ch.smallidx = load_be_i32(h + 84);
    if (!(ch.precision > 0) || !std::isfinite(ch.precision))
    {
      char v[32];
      std::snprintf(v, sizeof v, "%g", double(ch.precision));
      throw_frame_error(file_, i, off, std::string("precision ") + v + " is not a positive number");
    }
    const std::size_t data_at = load_be_i32(h) == kMagicLarge ? 96 : 92;
    const std::size_t count = std::size_t(l.bytes - data_at);
    // Same arithmetic as xdrfile (int * (1/precision)) so values round alike, then nm -> Å.
    const float inv = 1.0f / ch.precision;
    if (const char* err = decode_xtc_coords(ch, h + data_at, count, std::size_t(natoms), inv, xyz))
      throw_frame_error(file_, i, off, err);
    for (int k = 0; k < 3 * natoms; ++k) xyz[k] *= 10.0f;
    // Decoded values are ints (|v| <= 2^31) times inv: when the largest such product is finite,
    // every coordinate is, and the per-atom pass (16 % of the decode) is not needed.
    if (!std::isfinite(inv * 10.0f * 2147483648.0f)) check_finite_positions(file_, i, off, out.positions);
  }

 private:
  FrameIndex scan() const {
    return scan_frame_headers<96>(file_, [](const unsigned char* h, std::size_t have) {
      std::int32_t natoms = 0;
      const FrameLayout l = frame_layout(h, have, natoms);
      return FrameHeader{std::uint64_t(natoms), l.bytes, l.error};
    });
  }

  std::vector<unsigned char> buf_;
};

}  // namespace

std::unique_ptr<mol::TrajectoryReader> open_xtc(const std::filesystem::path& path, const TrajectoryOpenOptions& opt) {
  return std::make_unique<XtcReader>(path, opt);
}

}  // namespace tessera::io::traj
