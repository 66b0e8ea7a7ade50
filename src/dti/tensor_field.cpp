#include "tessera/dti/tensor_field.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "tessera/dti/tensor_math.hpp"

namespace tessera::dti {

Eigen::Matrix3d spd_log(const Eigen::Matrix3d& tensor) {
  const Eigensystem e = eigensystem(tensor);
  const Eigen::Vector3d l = e.values.array().max(1e-300).log();
  return e.vectors * l.asDiagonal() * e.vectors.transpose();
}

Eigen::Matrix3d spd_exp(const Eigen::Matrix3d& tensor) {
  const Eigensystem e = eigensystem(tensor);
  const Eigen::Vector3d l = e.values.array().exp();
  return e.vectors * l.asDiagonal() * e.vectors.transpose();
}

TensorField::TensorField(const TensorVolume& volume, TensorInterpolation interpolation)
    : volume_(&volume), interpolation_(interpolation) {
  world_to_voxel_ = volume.grid.voxel_to_world.topLeftCorner<3, 3>().inverse();
  offset_ = -world_to_voxel_ * volume.grid.voxel_to_world.topRightCorner<3, 1>();
  if (interpolation == TensorInterpolation::log_euclidean) {
    logs_.resize(volume.tensors.size());
    for (std::size_t v = 0; v < logs_.size(); ++v)
      if (volume.mask[v]) logs_[v] = Tensor6::from_matrix(spd_log(volume.tensors[v].matrix()));
  }
}

namespace {
// Nearest voxel index on one axis; inside the grid box, so floor(x + 0.5) is in [0, dims] and
// the clamp only handles the box's outer half voxel.
inline int nearest_index(double x, int dim) { return std::clamp(int(std::floor(x + 0.5)), 0, dim - 1); }
}  // namespace

bool TensorField::masked_in(const Eigen::Vector3d& ijk) const {
  const VolumeGrid& g = volume_->grid;
  if (!g.contains_voxel(ijk)) return false;
  return volume_->mask[g.index(nearest_index(ijk.x(), g.dims[0]), nearest_index(ijk.y(), g.dims[1]),
                               nearest_index(ijk.z(), g.dims[2]))] != 0;
}

bool TensorField::sample_voxel(const Eigen::Vector3d& ijk, Eigen::Matrix3d& tensor) const {
  const VolumeGrid& g = volume_->grid;
  if (!g.contains_voxel(ijk)) return false;
  if (interpolation_ == TensorInterpolation::nearest) {
    if (!masked_in(ijk)) return false;
    tensor = volume_->tensors[g.index(nearest_index(ijk.x(), g.dims[0]), nearest_index(ijk.y(), g.dims[1]),
                                      nearest_index(ijk.z(), g.dims[2]))].matrix();
    return true;
  }
  const int i0 = int(std::floor(ijk.x())), j0 = int(std::floor(ijk.y())), k0 = int(std::floor(ijk.z()));
  const double fx = ijk.x() - i0, fy = ijk.y() - j0, fz = ijk.z() - k0;
  const std::vector<Tensor6>& src = interpolation_ == TensorInterpolation::log_euclidean ? logs_ : volume_->tensors;
  double sum[6] = {0, 0, 0, 0, 0, 0};
  double total = 0;
  const double wx[2] = {1 - fx, fx}, wy[2] = {1 - fy, fy}, wz[2] = {1 - fz, fz};
  if (i0 >= 0 && j0 >= 0 && k0 >= 0 && i0 + 1 < g.dims[0] && j0 + 1 < g.dims[1] && k0 + 1 < g.dims[2]) {
    // Interior: the 8 corners exist; only the mask can drop one.
    const std::size_t base = g.index(i0, j0, k0), sy = std::size_t(g.dims[0]), sz = sy * std::size_t(g.dims[1]);
    for (int c = 0; c < 8; ++c) {
      const std::size_t v = base + std::size_t(c & 1) + ((c >> 1) & 1) * sy + ((c >> 2) & 1) * sz;
      if (!volume_->mask[v]) continue;
      const double w = wx[c & 1] * wy[(c >> 1) & 1] * wz[(c >> 2) & 1];
      const Tensor6& t = src[v];
      sum[0] += w * t.xx, sum[1] += w * t.xy, sum[2] += w * t.xz, sum[3] += w * t.yy, sum[4] += w * t.yz, sum[5] += w * t.zz;
      total += w;
    }
  } else {
    for (int c = 0; c < 8; ++c) {
      const int i = i0 + (c & 1), j = j0 + ((c >> 1) & 1), k = k0 + ((c >> 2) & 1);
      if (!g.contains_index(i, j, k)) continue;
      const std::size_t v = g.index(i, j, k);
      if (!volume_->mask[v]) continue;
      const double w = ((c & 1) ? fx : 1 - fx) * (((c >> 1) & 1) ? fy : 1 - fy) * (((c >> 2) & 1) ? fz : 1 - fz);
      if (w <= 0) continue;
      const Tensor6& t = src[v];
      sum[0] += w * t.xx, sum[1] += w * t.xy, sum[2] += w * t.xz, sum[3] += w * t.yy, sum[4] += w * t.yz, sum[5] += w * t.zz;
      total += w;
    }
  }
  if (!(total > 0)) return false;
  const double s = 1.0 / total;
  tensor << sum[0] * s, sum[1] * s, sum[2] * s, sum[1] * s, sum[3] * s, sum[4] * s, sum[2] * s, sum[4] * s, sum[5] * s;
  if (interpolation_ == TensorInterpolation::log_euclidean) tensor = spd_exp(tensor);
  return true;
}

namespace {

template <class F>
ScalarVolume map_volume(const TensorVolume& volume, F&& f) {
  ScalarVolume out;
  out.grid = volume.grid;
  out.source = volume.source;
  out.values.assign(volume.tensors.size(), 0.0f);
  for (std::size_t v = 0; v < volume.tensors.size(); ++v)
    if (volume.mask[v]) out.values[v] = float(f(eigensystem(volume.tensors[v]).values));
  return out;
}

}  // namespace

ScalarVolume fa_volume(const TensorVolume& volume) {
  return map_volume(volume, [](const Eigen::Vector3d& l) { return fractional_anisotropy(l); });
}

ScalarVolume md_volume(const TensorVolume& volume) {
  return map_volume(volume, [](const Eigen::Vector3d& l) { return mean_diffusivity(l); });
}

WestinVolumes westin_volumes(const TensorVolume& volume) {
  return {map_volume(volume, [](const Eigen::Vector3d& l) { return westin(l).linear; }),
          map_volume(volume, [](const Eigen::Vector3d& l) { return westin(l).planar; }),
          map_volume(volume, [](const Eigen::Vector3d& l) { return westin(l).spherical; })};
}

RgbVolume rgb_volume(const TensorVolume& volume) {
  RgbVolume out;
  out.grid = volume.grid;
  out.values.assign(volume.tensors.size(), Eigen::Vector3f::Zero());
  for (std::size_t v = 0; v < volume.tensors.size(); ++v) {
    if (!volume.mask[v]) continue;
    const Eigensystem e = eigensystem(volume.tensors[v]);
    const double fa = std::clamp(fractional_anisotropy(e.values), 0.0, 1.0);
    out.values[v] = (e.vectors.col(0).cwiseAbs() * fa).cast<float>();
  }
  return out;
}

std::pair<double, double> fa_range(const TensorVolume& volume) {
  double lo = 0, hi = 0;
  bool any = false;
  for (std::size_t v = 0; v < volume.tensors.size(); ++v) {
    if (!volume.mask[v]) continue;
    const double fa = fractional_anisotropy(eigensystem(volume.tensors[v]).values);
    lo = any ? std::min(lo, fa) : fa;
    hi = any ? std::max(hi, fa) : fa;
    any = true;
  }
  return {lo, hi};
}

}  // namespace tessera::dti
