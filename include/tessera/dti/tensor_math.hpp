#pragma once
// Per-tensor measures (thesis §3.7.2): the eigensystem sorted by eigenvalue, descending, as a
// right-handed frame (the tubelets' local coordinate system, §3.7.3), fractional anisotropy,
// mean diffusivity and Westin's shape measures (trace-normalised, as dipy computes them):
//   cl = (l1 - l2) / S,  cp = 2 (l2 - l3) / S,  cs = 3 l3 / S,  S = l1 + l2 + l3.
#include <Eigen/Core>

#include "tessera/dti/tensor_volume.hpp"

namespace tessera::dti {

struct Eigensystem {
  Eigen::Vector3d values{0, 0, 0};                           // l1 >= l2 >= l3
  Eigen::Matrix3d vectors = Eigen::Matrix3d::Identity();     // columns e1 e2 e3, e1 x e2 = e3
};

struct Westin {
  double linear = 0, planar = 0, spherical = 0;  // cl, cp, cs; sum to 1 for a positive tensor
};

/// Eigen's self-adjoint solver, sorted descending, e3 flipped so the frame is right-handed.
Eigensystem eigensystem(const Eigen::Matrix3d& tensor);
inline Eigensystem eigensystem(const Tensor6& tensor) { return eigensystem(tensor.matrix()); }

/// FA = sqrt(1/2) * sqrt((l1-l2)^2 + (l2-l3)^2 + (l3-l1)^2) / sqrt(l1^2 + l2^2 + l3^2); 0 for a zero tensor.
double fractional_anisotropy(const Eigen::Vector3d& values);
double mean_diffusivity(const Eigen::Vector3d& values);  // (l1 + l2 + l3) / 3
Westin westin(const Eigen::Vector3d& values);            // all 0 for a zero trace
/// Positive definite: the smallest eigenvalue above `tolerance` times the largest (and > 0).
bool positive_definite(const Eigen::Vector3d& values, double tolerance = 0.0);

}  // namespace tessera::dti
