#pragma once
// A TensorVolume as a continuous field (thesis §3.7.2: tracking needs the tensor between voxel
// centres) and the per-voxel scalar maps derived from it (FA, MD, Westin, direction colour).
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "tessera/dti/tensor_volume.hpp"

namespace tessera::dti {

enum class TensorInterpolation {
  nearest,        // the voxel whose centre is closest
  trilinear,      // component-wise over the 8 neighbours that are masked in, weights renormalised
  log_euclidean,  // exp of the weighted mean of matrix logs (Arsigny 2006): no swelling of the determinant
};

/// Samples tensors at continuous voxel indices or world points. Log-Euclidean keeps a matrix log
/// per voxel, computed once here.
class TensorField {
 public:
  explicit TensorField(const TensorVolume& volume, TensorInterpolation interpolation = TensorInterpolation::trilinear);

  /// False when the point is outside the grid box or every contributing voxel is masked out.
  bool sample_voxel(const Eigen::Vector3d& ijk, Eigen::Matrix3d& tensor) const;
  bool sample_world(const Eigen::Vector3d& world, Eigen::Matrix3d& tensor) const {
    return sample_voxel(to_voxel(world), tensor);
  }
  Eigen::Vector3d to_voxel(const Eigen::Vector3d& world) const { return world_to_voxel_ * world + offset_; }
  /// Masked in at the nearest voxel (false outside).
  bool masked_in(const Eigen::Vector3d& ijk) const;
  const TensorVolume& volume() const { return *volume_; }
  TensorInterpolation interpolation() const { return interpolation_; }

 private:
  const TensorVolume* volume_;
  TensorInterpolation interpolation_;
  Eigen::Matrix3d world_to_voxel_;
  Eigen::Vector3d offset_;
  std::vector<Tensor6> logs_;  // log_euclidean only
};

/// Matrix log / exp of a symmetric matrix through its eigensystem (log needs positive eigenvalues).
Eigen::Matrix3d spd_log(const Eigen::Matrix3d& tensor);
Eigen::Matrix3d spd_exp(const Eigen::Matrix3d& tensor);

/// Per-voxel maps on the tensor grid; masked-out voxels are 0.
ScalarVolume fa_volume(const TensorVolume& volume);
ScalarVolume md_volume(const TensorVolume& volume);
struct WestinVolumes {
  ScalarVolume linear, planar, spherical;  // cl, cp, cs
};
WestinVolumes westin_volumes(const TensorVolume& volume);
/// Direction colour |e1| * FA per voxel (x red, y green, z blue in world), components in [0, 1].
struct RgbVolume {
  VolumeGrid grid;
  std::vector<Eigen::Vector3f> values;
};
RgbVolume rgb_volume(const TensorVolume& volume);
/// Smallest and largest FA over the masked-in voxels ({0, 0} when none is).
std::pair<double, double> fa_range(const TensorVolume& volume);

}  // namespace tessera::dti
