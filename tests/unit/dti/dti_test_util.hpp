#pragma once
// Shared builders for the dti tests: gradient tables and noise-free DWI from known tensors.
#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "tessera/dti/tensor_volume.hpp"

namespace tessera::dti::test {

/// n directions on a Fibonacci sphere (well spread, never degenerate for n >= 6).
inline std::vector<Eigen::Vector3d> fibonacci_directions(int n) {
  std::vector<Eigen::Vector3d> out;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (i + 0.5) * 2.0 / n, r = std::sqrt(1 - z * z), t = golden * i;
    out.emplace_back(r * std::cos(t), r * std::sin(t), z);
  }
  return out;
}

/// DWI with one b0 and `directions` gradients at b, signal S0 exp(-b g^T D g) of the voxel-frame
/// tensors; the grid is `grid`.
inline DwiVolume synthetic_dwi(const VolumeGrid& grid, const std::vector<Eigen::Matrix3d>& voxel_tensors, double s0 = 1000,
                               double b = 1000, int directions = 30) {
  DwiVolume dwi;
  dwi.grid = grid;
  dwi.volume_count = directions + 1;
  dwi.bvals.push_back(0);
  dwi.bvecs.push_back(Eigen::Vector3d::Zero());
  for (const auto& g : fibonacci_directions(directions)) {
    dwi.bvals.push_back(b);
    dwi.bvecs.push_back(g);
  }
  for (const auto& d : voxel_tensors)
    for (int v = 0; v < dwi.volume_count; ++v)
      dwi.signal.push_back(float(s0 * std::exp(-dwi.bvals[v] * dwi.bvecs[v].dot(d * dwi.bvecs[v]))));
  return dwi;
}

inline Eigen::Matrix3d tensor_from(const Eigen::Vector3d& values, const Eigen::Matrix3d& frame) {
  return frame * values.asDiagonal() * frame.transpose();
}

}  // namespace tessera::dti::test
