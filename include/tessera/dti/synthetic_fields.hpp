#pragma once
// Tensor volumes whose fibres are known in closed form, for tests and benchmarks: tracking must
// follow the curve the field was built from. Tensors are l1 e1 e1^T + l2 (I - e1 e1^T) with e1
// the curve's tangent at the voxel centre.
#include <Eigen/Core>
#include <array>

#include "tessera/dti/tensor_volume.hpp"

namespace tessera::dti {

struct SyntheticFieldParams {
  std::array<int, 3> dims{48, 48, 8};       // grid size, voxels; default 48 x 48 x 8
  double spacing_mm = 1.0;                  // isotropic voxel size, mm; default 1
  Eigen::Vector3d origin{0, 0, 0};          // world position of voxel (0,0,0), mm; default 0
  double axial = 1.7e-3;                    // l1, mm^2/s; default 1.7e-3 (white matter)
  double radial = 0.3e-3;                   // l2 = l3, mm^2/s; default 0.3e-3 (FA ~0.80)
  double isotropic = 0.8e-3;                // tensor outside the fibre region (FA 0), mm^2/s; default 0.8e-3
};

/// Concentric circles around the axis through world point `centre` along z: e1 = z x (p - c) / |..|
/// wherever radius_min <= r <= radius_max (mm), isotropic elsewhere.
TensorVolume circle_arc_field(const SyntheticFieldParams& params, const Eigen::Vector3d& centre,
                              double radius_min, double radius_max);

/// Helix x = c + r cos t, y = c + r sin t, z = z0 + pitch t / (2 pi): e1 = the tangent of the
/// helix of the same pitch through the voxel centre (field lines are helices with that pitch).
TensorVolume helix_field(const SyntheticFieldParams& params, const Eigen::Vector3d& centre,
                         double radius_min, double radius_max, double pitch_mm);

/// The benchmark's 128^3 field: arcs around the volume's z axis in an annulus of radius 16..56
/// voxels, anisotropic only in the quadrant x, y > centre so fibres end (quarter circles,
/// 25..88 mm long).
TensorVolume benchmark_field_128();

}  // namespace tessera::dti
