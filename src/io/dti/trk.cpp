#include "tessera/io/dti/trk.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <sstream>

#include "io/dti/dti_common.hpp"
#include "io/traj/binary_file.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/input_file.hpp"

namespace tessera::io::dti {
namespace {

using namespace dti_detail;
constexpr std::size_t kHeaderBytes = 1000;

// Byte offsets in the 1000-byte header (TrackVis file format, version 2).
enum Offset : std::size_t {
  kMagic = 0, kDim = 6, kVoxelSize = 12, kNScalars = 36, kNProperties = 238, kVoxToRas = 440,
  kVoxelOrder = 948, kNCount = 988, kVersion = 992, kHdrSize = 996
};

struct Reader {
  const unsigned char* p;
  bool swap;
  template <class T>
  T get(std::size_t off) const {
    T v;
    std::memcpy(&v, p + off, sizeof v);
    if (swap) {
      unsigned char b[sizeof v];
      std::memcpy(b, &v, sizeof v);
      for (std::size_t i = 0; i < sizeof v / 2; ++i) std::swap(b[i], b[sizeof v - 1 - i]);
      std::memcpy(&v, b, sizeof v);
    }
    return v;
  }
};

// Letter of the world axis a voxel axis mostly points along (nibabel's aff2axcodes for the
// non-degenerate affines TrackVis files carry).
struct AxisCode {
  int axis;
  int sign;
};
AxisCode code_of_column(const Eigen::Vector3d& c) {
  Eigen::Index r;
  c.cwiseAbs().maxCoeff(&r);
  return {int(r), c[r] >= 0 ? 1 : -1};
}
char letter(AxisCode a) {
  static const char pos[] = "RAS", neg[] = "LPI";
  return a.sign > 0 ? pos[a.axis] : neg[a.axis];
}
bool parse_letter(char ch, AxisCode& a) {
  static const char pos[] = "RAS", neg[] = "LPI";
  for (int i = 0; i < 3; ++i) {
    if (ch == pos[i]) { a = {i, 1}; return true; }
    if (ch == neg[i]) { a = {i, -1}; return true; }
  }
  return false;
}

// voxmm -> world: vox_to_ras * flips(voxel order vs affine) * (-0.5 voxel shift) * (1 / voxel size).
Eigen::Matrix4d voxmm_to_world(const std::filesystem::path& path, const Eigen::Matrix4d& vox_to_ras,
                               const Eigen::Vector3d& voxel_size, const std::array<int, 3>& dims, std::string order) {
  Eigen::Matrix4d scale = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 3; ++i) scale(i, i) = 1.0 / voxel_size[i];
  Eigen::Matrix4d shift = Eigen::Matrix4d::Identity();
  shift.topRightCorner<3, 1>().setConstant(-0.5);
  if (order.empty()) order = "LPS";  // what nibabel assumes for a blank voxel_order
  Eigen::Matrix4d flip = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 3; ++i) {
    AxisCode h{}, a = code_of_column(vox_to_ras.block<3, 1>(0, i));
    if (order.size() != 3 || !parse_letter(char(std::toupper(static_cast<unsigned char>(order[i]))), h)) {
      std::string msg = "voxel_order \"";
      msg.append(shorten_for_message(order));
      msg.append("\" is not three of the letters R/L A/P S/I");
      fail(path, msg, StatusCode::parse_error);
    }
    if (h.axis != a.axis) {
      std::string msg = "voxel_order ";
      msg.append(order);
      msg.append(" is a permutation of the vox_to_ras axes (");
      for (int k = 0; k < 3; ++k) msg.push_back(letter(code_of_column(vox_to_ras.block<3, 1>(0, k))));
      msg.append("); only flips are supported");
      fail(path, msg, StatusCode::unsupported);
    }
    if (h.sign != a.sign) {
      flip(i, i) = -1;
      flip(i, 3) = dims[i] - 1;
    }
  }
  return vox_to_ras * flip * shift * scale;
}

}  // namespace

tessera::dti::Tracks read_trk(const std::filesystem::path& path) {
  traj::BinaryFile file(path);
  if (file.size() < kHeaderBytes) fail(path, "too short for a TrackVis header (1000 bytes)", StatusCode::parse_error);
  unsigned char h[kHeaderBytes];
  file.read_exact(0, h, kHeaderBytes, "the header");
  if (std::memcmp(h + kMagic, "TRACK", 5) != 0) fail(path, "not a TrackVis file (expected \"TRACK\" at byte 0)", StatusCode::parse_error);
  Reader r{h, false};
  if (r.get<std::int32_t>(kHdrSize) != 1000) {
    r.swap = true;
    if (r.get<std::int32_t>(kHdrSize) != 1000) fail(path, "hdr_size at byte 996 is not 1000 in either byte order", StatusCode::parse_error);
  }
  const int version = r.get<std::int32_t>(kVersion);
  if (version != 1 && version != 2) fail(path, "version is not 1 or 2", StatusCode::unsupported);
  std::array<int, 3> dims{};
  Eigen::Vector3d vs;
  for (int i = 0; i < 3; ++i) {
    dims[i] = r.get<std::int16_t>(kDim + 2 * i);
    vs[i] = r.get<float>(kVoxelSize + 4 * i);
  }
  if (!(vs.allFinite() && vs.minCoeff() > 0)) fail(path, "voxel_size must be three positive numbers", StatusCode::parse_error);
  Eigen::Matrix4d vox_to_ras = Eigen::Matrix4d::Zero();
  if (version == 2)
    for (int row = 0; row < 4; ++row)
      for (int c = 0; c < 4; ++c) vox_to_ras(row, c) = r.get<float>(kVoxToRas + 4 * (4 * row + c));
  if (vox_to_ras(3, 3) == 0) vox_to_ras.setIdentity();  // not recorded (nibabel does the same)
  check_affine(path, vox_to_ras);
  const int ns = r.get<std::int16_t>(kNScalars), np = r.get<std::int16_t>(kNProperties);
  if (ns < 0 || np < 0) fail(path, "n_scalars or n_properties is negative", StatusCode::parse_error);
  const std::int32_t n_count = r.get<std::int32_t>(kNCount);
  if (n_count < 0) fail(path, "n_count is negative", StatusCode::parse_error);
  std::string order(reinterpret_cast<const char*>(h + kVoxelOrder), strnlen(reinterpret_cast<const char*>(h + kVoxelOrder), 4));
  while (!order.empty() && order.back() == ' ') order.pop_back();
  const Eigen::Matrix4d to_world = voxmm_to_world(path, vox_to_ras, vs, dims, order);

  tessera::dti::Tracks tracks;
  tracks.grid.dims = dims;
  tracks.grid.voxel_to_world = vox_to_ras;
  std::uint64_t off = kHeaderBytes;
  std::vector<float> buf;
  const std::uint64_t per_point = 4 * (3 + std::uint64_t(ns));
  for (std::int64_t t = 0; n_count == 0 ? off < file.size() : t < n_count; ++t) {
    unsigned char nb[4];
    char what[64];
    std::snprintf(what, sizeof what, "the point count of track %lld", static_cast<long long>(t + 1));
    file.read_exact(off, nb, 4, what);
    const std::int32_t n = Reader{nb, r.swap}.get<std::int32_t>(0);
    off += 4;
    const std::uint64_t bytes = std::uint64_t(n < 0 ? 0 : n) * per_point + 4 * std::uint64_t(np);
    if (n < 0 || bytes > file.size() - off) {
      char msg[200];
      std::snprintf(msg, sizeof msg, n < 0 ? "byte %llu: track %lld has a negative point count (%d)"
                                           : "byte %llu: track %lld claims %d points, more than the rest of the file holds",
                    static_cast<unsigned long long>(off - 4), static_cast<long long>(t + 1), n);
      fail(path, msg, StatusCode::parse_error);
    }
    buf.resize(bytes / 4);
    file.read_exact(off, buf.data(), bytes, "a track");
    off += bytes;
    Reader pr{reinterpret_cast<const unsigned char*>(buf.data()), r.swap};
    for (std::int32_t i = 0; i < n; ++i) {
      const std::size_t base = std::size_t(i) * per_point;
      Eigen::Vector4d p(pr.get<float>(base), pr.get<float>(base + 4), pr.get<float>(base + 8), 1.0);
      if (!p.allFinite()) {
        char msg[120];
        std::snprintf(msg, sizeof msg, "track %lld point %d is not finite", static_cast<long long>(t + 1), i + 1);
        fail(path, msg, StatusCode::parse_error);
      }
      const Eigen::Vector3f w = (to_world * p).head<3>().cast<float>();
      if (!w.allFinite()) {  // a finite voxmm point can overflow float through a huge vox_to_ras
        char msg[120];
        std::snprintf(msg, sizeof msg, "track %lld point %d is outside the float range in world coordinates",
                      static_cast<long long>(t + 1), i + 1);
        fail(path, msg, StatusCode::parse_error);
      }
      tracks.points.push_back(w);
    }
    tracks.offsets.push_back(tracks.points.size());
  }
  if (off != file.size()) {
    char msg[160];
    std::snprintf(msg, sizeof msg, "%llu bytes after the %d tracks n_count announces (damaged or wrong n_count)",
                  static_cast<unsigned long long>(file.size() - off), n_count);
    fail(path, msg, StatusCode::parse_error);
  }
  return tracks;
}

void write_trk(const std::filesystem::path& path, const tessera::dti::Tracks& tracks) {
  std::array<int, 3> dims = tracks.grid.dims;
  Eigen::Matrix4d vox_to_ras = tracks.grid.voxel_to_world;
  if (tracks.grid.voxel_count() == 0) {
    dims = {1, 1, 1};
    vox_to_ras.setIdentity();
  }
  check_affine(path, vox_to_ras);
  for (int d : dims)
    if (d < 1 || d > 32767) fail(path, "grid dimensions must be 1..32767 for a TrackVis header", StatusCode::invalid_input);
  if (tracks.offsets.empty() || tracks.offsets.front() != 0 || tracks.offsets.back() != tracks.points.size())
    fail(path, "internal: track offsets do not match the points", StatusCode::internal);
  if (tracks.track_count() > 0x7fffffffu) fail(path, "more than 2^31 - 1 tracks do not fit a TrackVis n_count", StatusCode::invalid_input);
  const Eigen::Vector3d vs = vox_to_ras.topLeftCorner<3, 3>().colwise().norm().transpose();
  std::string order;
  for (int i = 0; i < 3; ++i) order.push_back(letter(code_of_column(vox_to_ras.block<3, 1>(0, i))));
  const Eigen::Matrix4d to_voxmm = voxmm_to_world(path, vox_to_ras, vs, dims, order).inverse();

  unsigned char h[kHeaderBytes] = {};
  auto put = [&](std::size_t off, auto v) { std::memcpy(h + off, &v, sizeof v); };
  std::memcpy(h + kMagic, "TRACK", 5);
  for (int i = 0; i < 3; ++i) {
    put(kDim + 2 * i, std::int16_t(dims[i]));
    put(kVoxelSize + 4 * i, float(vs[i]));
  }
  for (int row = 0; row < 4; ++row)
    for (int c = 0; c < 4; ++c) put(kVoxToRas + 4 * (4 * row + c), float(vox_to_ras(row, c)));
  std::memcpy(h + kVoxelOrder, order.data(), 3);
  put(kNCount, std::int32_t(tracks.track_count()));
  put(kVersion, std::int32_t(2));
  put(kHdrSize, std::int32_t(1000));
  write_file_atomic(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(h), kHeaderBytes);
    std::vector<float> buf;
    for (std::size_t t = 0; t < tracks.track_count(); ++t) {
      const std::int32_t n = std::int32_t(tracks.size(t));
      out.write(reinterpret_cast<const char*>(&n), 4);
      buf.clear();
      for (std::uint64_t i = tracks.offsets[t]; i < tracks.offsets[t + 1]; ++i) {
        const Eigen::Vector4d p = to_voxmm * tracks.points[i].cast<double>().homogeneous();
        buf.insert(buf.end(), {float(p[0]), float(p[1]), float(p[2])});
        if (!std::isfinite(buf.back()) || !std::isfinite(buf[buf.size() - 2]) || !std::isfinite(buf[buf.size() - 3]))
          fail(path, "a track point is not finite in TrackVis voxmm coordinates", StatusCode::invalid_input);
      }
      out.write(reinterpret_cast<const char*>(buf.data()), std::streamsize(buf.size() * 4));
    }
  });
}

}  // namespace tessera::io::dti
