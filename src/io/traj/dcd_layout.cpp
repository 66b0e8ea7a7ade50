// DCD header records: "CORD" + 20 ints, title, atom count, optional free-atom list.
#include "io/traj/dcd_layout.hpp"

#include <algorithm>
#include <cstring>
#include <string>

#include "tessera/core/status.hpp"

namespace tessera::io::traj {
namespace {

constexpr double kAkmaPs = 0.0488882129;  // AKMA time unit in ps (MDAnalysis: 4.888821e-14 s)

std::int32_t i32(const DcdLayout& l, const unsigned char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return std::int32_t(l.swap ? __builtin_bswap32(v) : v);
}
float f32(const DcdLayout& l, const unsigned char* p) {
  std::uint32_t v = std::uint32_t(i32(l, p));
  float f;
  std::memcpy(&f, &v, 4);
  return f;
}
double f64(const DcdLayout& l, const unsigned char* p) {
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  if (l.swap) v = __builtin_bswap64(v);
  double d;
  std::memcpy(&d, &v, 8);
  return d;
}

// Marker width and byte order of a header starting at h (16 bytes), or false.
bool detect(const unsigned char* h, DcdLayout& l) {
  if (std::memcmp(h + 4, "CORD", 4) == 0) l.marker = 4;
  else if (std::memcmp(h + 8, "CORD", 4) == 0) l.marker = 8;
  else return false;
  l.swap = false;
  if (dcd_marker(l, h) == 84) return true;
  l.swap = true;
  return dcd_marker(l, h) == 84;
}

}  // namespace

std::uint64_t dcd_marker(const DcdLayout& l, const unsigned char* p) {
  if (l.marker == 4) return std::uint32_t(i32(l, p));
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  return l.swap ? __builtin_bswap64(v) : v;
}

bool dcd_header_starts_at(const BinaryFile& file, std::uint64_t at) {
  unsigned char h[16];
  if (file.read_at(at, h, 16) != 16) return false;
  DcdLayout l;
  return detect(h, l);
}

DcdLayout read_dcd_header(const BinaryFile& file, std::uint64_t at) {
  const std::string path = file.path().string();
  auto fail = [&](std::uint64_t byte, const std::string& what) -> void {
    throw ParseError(SourceLocation{path}, "byte " + std::to_string(byte) + ": " + what);
  };
  DcdLayout l;
  l.header_at = at;
  unsigned char h[16];
  if (file.read_at(at, h, 16) != 16) fail(at, "too short for a DCD header");
  if (std::memcmp(h + 4, "CORD", 4) != 0 && std::memcmp(h + 8, "CORD", 4) != 0)
    fail(at, "no \"CORD\" signature: not a DCD file");
  if (!detect(h, l)) fail(at, "first record is not 84 bytes long");
  // The header records are small, except a free-atom list; read what is there, at most 1 MiB,
  // and more only when a record that fits in the file asks for it.
  std::vector<unsigned char> head(std::size_t(std::min<std::uint64_t>(file.size() - at, 1 << 20)));
  head.resize(file.read_at(at, head.data(), head.size()));
  auto need = [&](std::uint64_t end) {
    if (end <= head.size()) return;
    if (at + end > file.size()) fail(at + head.size(), "file ends inside the DCD header");
    const std::size_t old = head.size();
    head.resize(std::size_t(end));
    file.read_exact(at + old, head.data() + old, head.size() - old, "DCD header");
  };
  auto rec = [&](std::uint64_t pos, std::uint64_t& len) -> std::uint64_t {  // returns payload offset
    need(pos + std::uint64_t(l.marker));
    len = dcd_marker(l, head.data() + pos);
    if (len > file.size()) fail(at + pos, "header record length " + std::to_string(len) + " is beyond the file size");
    need(pos + 2 * std::uint64_t(l.marker) + len);
    if (dcd_marker(l, head.data() + pos + std::uint64_t(l.marker) + len) != len)
      fail(at + pos, "DCD header record markers disagree");
    return pos + std::uint64_t(l.marker);
  };
  const std::uint64_t m = std::uint64_t(l.marker);
  std::uint64_t len = 0;
  std::uint64_t p = rec(0, len);
  const unsigned char* c = head.data() + p;
  const bool charmm = i32(l, c + 80) != 0;
  l.istart = i32(l, c + 8);
  l.nsavc = i32(l, c + 12);
  l.nfixed = i32(l, c + 36);
  const double delta = charmm ? double(f32(l, c + 40)) : f64(l, c + 40);
  l.has_cell = charmm && i32(l, c + 44) != 0;
  l.has_4d = charmm && i32(l, c + 48) == 1;
  l.dt_ps = delta * l.nsavc * kAkmaPs;
  std::uint64_t pos = p + len + m;
  rec(pos, len);  // title
  pos += 2 * m + len;
  p = rec(pos, len);
  if (len != 4) fail(at + pos, "atom-count record is not 4 bytes");
  const std::int32_t n = i32(l, head.data() + p);
  if (n <= 0) fail(at + p, "atom count " + std::to_string(n));
  l.natoms = std::size_t(n);
  pos = p + len + m;
  if (l.nfixed < 0 || (l.nfixed > 0 && std::size_t(l.nfixed) >= l.natoms))
    fail(at + m + 36, "fixed atom count " + std::to_string(l.nfixed) + " for " + std::to_string(n) + " atoms");
  if (l.nfixed > 0) {
    p = rec(pos, len);
    const std::size_t nfree = l.natoms - std::size_t(l.nfixed);
    if (len != 4 * std::uint64_t(nfree)) fail(at + pos, "free-atom list has the wrong length");
    l.free.resize(nfree);  // len bytes are in memory already: nfree is bounded by the file
    for (std::size_t k = 0; k < nfree; ++k) {
      const std::int32_t idx = i32(l, head.data() + p + 4 * k);
      if (idx < 1 || std::size_t(idx) > l.natoms)
        fail(at + p + 4 * k, "free-atom index " + std::to_string(idx) + " out of range");
      l.free[k] = std::size_t(idx - 1);
    }
    pos = p + len + m;
  }
  l.first_frame = at + pos;
  const std::uint64_t cell = l.has_cell ? 48 + 2 * m : 0;
  const std::uint64_t dims = 3 + (l.has_4d ? 1 : 0);
  l.first_size = cell + dims * (4 * std::uint64_t(l.natoms) + 2 * m);
  l.other_size = l.nfixed ? cell + dims * (4 * std::uint64_t(l.free.size()) + 2 * m) : l.first_size;
  return l;
}

}  // namespace tessera::io::traj
