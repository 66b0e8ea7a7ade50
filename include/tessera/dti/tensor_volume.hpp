#pragma once
// Diffusion tensor volumes as the dti module and its readers (io/dti) share them: a voxel grid
// with its index-to-world affine, one symmetric tensor per voxel in the world frame, a mask.
// World means the file's patient space, RAS, millimetres (NIfTI sform/qform, NRRD space
// directions + origin); readers rotate tensors given in the voxel or measurement frame into it,
// so nothing downstream needs to know the file's conventions (docs/dti.md).
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace tessera::dti {

/// A symmetric 3x3 tensor, upper triangle row by row: xx xy xz yy yz zz (mm^2/s for diffusion).
struct Tensor6 {
  float xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  Eigen::Matrix3d matrix() const;
  static Tensor6 from_matrix(const Eigen::Matrix3d& m);
  bool finite() const;
};

/// A regular grid: dims[0] fastest in memory (i, then j, then k), voxel centres at integer indices.
struct VolumeGrid {
  std::array<int, 3> dims{0, 0, 0};
  Eigen::Matrix4d voxel_to_world = Eigen::Matrix4d::Identity();  // (i, j, k, 1) -> world mm

  std::size_t voxel_count() const { return std::size_t(dims[0]) * std::size_t(dims[1]) * std::size_t(dims[2]); }
  std::size_t index(int i, int j, int k) const {
    return std::size_t(i) + std::size_t(dims[0]) * (std::size_t(j) + std::size_t(dims[1]) * std::size_t(k));
  }
  bool contains_index(int i, int j, int k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < dims[0] && j < dims[1] && k < dims[2];
  }
  Eigen::Vector3d to_world(const Eigen::Vector3d& ijk) const;
  Eigen::Vector3d to_voxel(const Eigen::Vector3d& world) const;  // continuous index
  /// Lengths of the three index axes in mm.
  Eigen::Vector3d spacing() const;
  /// The affine's linear part with its columns normalised: rotates voxel-frame vectors and
  /// tensors into the world frame (a reflection stays a reflection).
  Eigen::Matrix3d rotation() const;
  /// Inside the grid's box in continuous index space, [-0.5, dims - 0.5] per axis.
  bool contains_voxel(const Eigen::Vector3d& ijk) const;
};

/// One tensor per voxel (world frame) and a mask (1 = inside the brain / fitted, 0 = outside).
struct TensorVolume {
  VolumeGrid grid;
  std::vector<Tensor6> tensors;  // grid.voxel_count()
  std::vector<std::uint8_t> mask;  // grid.voxel_count(), all 1 when the file has none
  std::string source;  // file it came from, for messages
  /// Voxels a reader or fit set to zero and masked out (NaN, non-positive-definite, zero): the
  /// count is reported, never silently dropped.
  std::size_t rejected_voxels = 0;
};

/// A scalar volume (FA, MD, a T1 or b0 image, a mask read as numbers).
struct ScalarVolume {
  VolumeGrid grid;
  std::vector<float> values;  // grid.voxel_count()
  std::string source;
};

/// Diffusion weighted images with their gradient table, as scanners export them (NIfTI +
/// bvals/bvecs). Gradients are in the voxel frame (FSL and dipy convention); fitting rotates the
/// tensors into the world frame.
struct DwiVolume {
  VolumeGrid grid;
  int volume_count = 0;
  std::vector<float> signal;  // voxel-major: signal[voxel * volume_count + v]
  std::vector<double> bvals;  // s/mm^2, volume_count
  std::vector<Eigen::Vector3d> bvecs;  // unit (or zero for b0), volume_count
  std::string source;
};

/// Fibre tracks as polylines in world mm, packed like TRX: points of track t are
/// points[offsets[t] .. offsets[t+1]).
struct Tracks {
  std::vector<Eigen::Vector3f> points;
  std::vector<std::uint64_t> offsets{0};  // track_count() + 1 entries
  VolumeGrid grid;  // the reference space they were tracked in (written to .trk/TRX headers)

  std::size_t track_count() const { return offsets.size() - 1; }
  std::size_t size(std::size_t t) const { return std::size_t(offsets[t + 1] - offsets[t]); }
  void add(const std::vector<Eigen::Vector3f>& track);
};

}  // namespace tessera::dti
