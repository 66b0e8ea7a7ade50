// GROMACS TRR (full precision): per frame an XDR header (magic 1993, version string, 13 block
// sizes, step, time, lambda) and the blocks box, virial, pressure, x, v, f in single or double
// precision. The index scan reads headers only and jumps by the announced block sizes.
#include <cstring>
#include <vector>

#include "io/traj/indexed_reader.hpp"

namespace tessera::io::traj {
namespace {

constexpr std::int32_t kMagic = 1993;

struct TrrHeader {
  std::uint64_t header_bytes = 0, frame_bytes = 0;
  std::int32_t box_size = 0, vir_size = 0, pres_size = 0, x_size = 0, v_size = 0, f_size = 0;
  std::int32_t natoms = 0, step = 0;
  bool dbl = false;
  double time = 0;
  const char* error = nullptr;
};

TrrHeader parse_header(const unsigned char* h, std::size_t have) {
  TrrHeader t;
  if (have < 12) { t.error = "frame header cut short"; return t; }
  if (load_be_i32(h) != kMagic) { t.error = "bad magic number (not a TRR frame)"; return t; }
  std::int32_t slen = load_be_i32(h + 8);
  if (slen < 0 || slen > 128) { t.error = "bad version string length"; return t; }
  std::size_t p = 12 + ((std::size_t(slen) + 3) & ~std::size_t(3));
  if (have < p + 13 * 4) { t.error = "frame header cut short"; return t; }
  std::int32_t s[13];
  for (int k = 0; k < 13; ++k) s[k] = load_be_i32(h + p + 4 * k);
  p += 13 * 4;
  t.box_size = s[2]; t.vir_size = s[3]; t.pres_size = s[4];
  t.x_size = s[7]; t.v_size = s[8]; t.f_size = s[9]; t.natoms = s[10]; t.step = s[11];
  for (std::int32_t v : s)
    if (v < 0) { t.error = "negative block size"; return t; }
  if (t.natoms <= 0) { t.error = "no atoms"; return t; }
  std::int64_t per = 0;
  if (t.box_size) per = t.box_size / 9;
  else if (t.x_size) per = t.x_size / (3 * std::int64_t(t.natoms));
  else if (t.v_size) per = t.v_size / (3 * std::int64_t(t.natoms));
  else if (t.f_size) per = t.f_size / (3 * std::int64_t(t.natoms));
  if (per != 4 && per != 8) { t.error = "cannot tell single from double precision"; return t; }
  t.dbl = per == 8;
  if (have < p + 2 * std::size_t(per)) { t.error = "frame header cut short"; return t; }
  t.time = t.dbl ? load_be_f64(h + p) : load_be_f32(h + p);
  p += 2 * std::size_t(per);
  t.header_bytes = p;
  if ((t.x_size && t.x_size != per * 3 * t.natoms) || (t.box_size && t.box_size != per * 9)) {
    t.error = "block size does not match the atom count";
    return t;
  }
  t.frame_bytes = p + std::uint64_t(t.box_size) + t.vir_size + t.pres_size + t.x_size + t.v_size + t.f_size;
  return t;
}

class TrrReader final : public IndexedReader {
 public:
  TrrReader(const std::filesystem::path& path, const TrajectoryOpenOptions& opt) : IndexedReader(path) {
    open_index(opt, "trr", [this] { return scan(); }, "byte 0: no frames (the file is empty)");
  }
  const char* format() const override { return "TRR"; }

  void read_frame(std::size_t i, mol::Frame& out) override {
    const auto [off, bytes] = read_frame_bytes(i, buf_);
    TrrHeader t = parse_header(buf_.data(), bytes);
    if (t.error) throw_frame_error(file_, i, off, t.error);
    if (std::size_t(t.natoms) != atom_count()) throw_frame_error(file_, i, off, "atom count differs from frame 0");
    const unsigned char* p = buf_.data() + t.header_bytes;
    auto real = [&](const unsigned char* q) { return t.dbl ? float(load_be_f64(q)) : load_be_f32(q); };
    const std::size_t w = t.dbl ? 8 : 4;
    out.index = i;
    out.step = t.step;
    out.time_ps = t.time;
    out.box = {};
    if (t.box_size) {
      glm::vec3 v[3];
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) v[r][c] = real(p + w * (3 * r + c)) * 10.0f;
      out.box = mol::Box::from_vectors(v[0], v[1], v[2]);
    }
    p += std::size_t(t.box_size) + t.vir_size + t.pres_size;
    // Before sizing anything by the atom count: only a position block (checked against the frame's
    // bytes) vouches for it.
    if (!t.x_size) throw_frame_error(file_, i, off, "frame has no positions (velocities/forces only)");
    out.positions.resize(atom_count());
    for (std::size_t a = 0; a < atom_count(); ++a)
      for (int c = 0; c < 3; ++c) out.positions[a][c] = real(p + w * (3 * a + c)) * 10.0f;
    check_finite(i, off, out);
  }

 private:
  FrameIndex scan() const {
    return scan_frame_headers<256>(file_, [](const unsigned char* h, std::size_t have) {
      const TrrHeader t = parse_header(h, have);
      return FrameHeader{std::uint64_t(t.natoms), t.frame_bytes, t.error};
    });
  }

  std::vector<unsigned char> buf_;
};

}  // namespace

std::unique_ptr<mol::TrajectoryReader> open_trr(const std::filesystem::path& path, const TrajectoryOpenOptions& opt) {
  return std::make_unique<TrrReader>(path, opt);
}

}  // namespace tessera::io::traj
