#include "io/dti/dti_common.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <system_error>
#include <unistd.h>

#include "tessera/dti/tensor_math.hpp"

namespace tessera::io::dti_detail {

void fail(const std::filesystem::path& path, std::string_view what, StatusCode code) {
  std::string msg = path.string();
  msg.append(": ");
  msg.append(what);
  throw Error(code, msg);
}

std::uint64_t checked_bytes(const std::filesystem::path& path, const std::vector<std::uint64_t>& factors,
                            std::string_view what) {
  std::uint64_t total = 1;
  for (std::uint64_t f : factors) {
    if (f != 0 && total > max_volume_bytes / f) {
      char buf[160];
      std::snprintf(buf, sizeof buf, " needs more than %llu bytes (the readers' limit for one array); refused",
                    static_cast<unsigned long long>(max_volume_bytes));
      std::string msg(what);
      msg.append(buf);
      fail(path, msg);
    }
    total *= f;
  }
  return total;
}

void check_affine(const std::filesystem::path& path, const Eigen::Matrix4d& affine) {
  if (!affine.allFinite()) fail(path, "the voxel-to-world transform has non-finite entries");
  const Eigen::Matrix3d a = affine.topLeftCorner<3, 3>();
  const double scale = a.colwise().norm().minCoeff();
  if (!(scale > 0) || !(std::abs(a.determinant()) > 1e-12 * std::pow(a.colwise().norm().maxCoeff(), 3)))
    fail(path, "the voxel-to-world transform is singular (a zero spacing or two parallel axes)");
}

tessera::dti::Tensor6 rotate(const tessera::dti::Tensor6& t, const Eigen::Matrix3d& r) {
  return tessera::dti::Tensor6::from_matrix(r * t.matrix() * r.transpose());
}

std::size_t reject_bad_tensors(std::vector<tessera::dti::Tensor6>& tensors, std::vector<std::uint8_t>& mask) {
  std::size_t rejected = 0;
  for (std::size_t v = 0; v < tensors.size(); ++v) {
    if (!mask[v]) {
      tensors[v] = {};
      continue;
    }
    const tessera::dti::Tensor6& t = tensors[v];
    bool ok = t.finite();
    if (ok) {
      const Eigen::Matrix3d m = t.matrix();
      ok = m.cwiseAbs().maxCoeff() > 0 && tessera::dti::positive_definite(dti::eigensystem(m).values);
    }
    if (!ok) {
      tensors[v] = {};
      mask[v] = 0;
      ++rejected;
    }
  }
  return rejected;
}

StagedOutput::StagedOutput(const std::filesystem::path& target) : target_(target) {
  std::filesystem::path parent = target.parent_path();
  if (parent.empty()) parent = ".";
  std::string hidden = ".";
  hidden.append(target.filename().string());
  hidden.append(".tessera-stage-XXXXXX");
  const std::string pattern = (parent / hidden).string();
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  if (!::mkdtemp(buf.data())) {
    std::string msg = target.string();
    msg.append(": cannot create a temporary folder beside it: ");
    msg.append(std::strerror(errno));
    throw Error(StatusCode::io_error, msg);
  }
  dir_ = buf.data();
}

StagedOutput::~StagedOutput() {
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

void StagedOutput::commit() {
  std::filesystem::path parent = target_.parent_path();
  if (parent.empty()) parent = ".";
  for (const auto& entry : std::filesystem::directory_iterator(dir_)) {
    std::error_code ec;
    std::filesystem::rename(entry.path(), parent / entry.path().filename(), ec);
    if (ec) {
      std::string msg = (parent / entry.path().filename()).string();
      msg.append(": cannot move the written file into place: ");
      msg.append(ec.message());
      throw Error(StatusCode::io_error, msg);
    }
  }
}

std::string format_suffix(const std::filesystem::path& path) {
  std::string name = path.filename().string();
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  auto ends = [&](std::string_view s) { return name.size() >= s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0; };
  for (std::string_view s : {".nii.gz", ".nii", ".nrrd", ".nhdr", ".trk", ".trx"})
    if (ends(s)) return std::string(s);
  return path.extension().string();
}

}  // namespace tessera::io::dti_detail
