#include "tessera/dti/tensor_math.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace tessera::dti {

Eigensystem eigensystem(const Eigen::Matrix3d& tensor) {
  // computeDirect: closed form for 3x3, several times faster than the iterative solver and exact
  // enough for tensors (relative error ~1e-12 on well-scaled input).
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(tensor);
  Eigensystem out;
  // Eigen sorts ascending.
  for (int c = 0; c < 3; ++c) {
    out.values[c] = solver.eigenvalues()[2 - c];
    out.vectors.col(c) = solver.eigenvectors().col(2 - c);
  }
  if (out.vectors.col(0).cross(out.vectors.col(1)).dot(out.vectors.col(2)) < 0) out.vectors.col(2) *= -1.0;
  return out;
}

double fractional_anisotropy(const Eigen::Vector3d& l) {
  const double den = l.squaredNorm();
  if (!(den > 0)) return 0.0;
  const double num = (l[0] - l[1]) * (l[0] - l[1]) + (l[1] - l[2]) * (l[1] - l[2]) + (l[2] - l[0]) * (l[2] - l[0]);
  return std::sqrt(0.5 * num / den);
}

double mean_diffusivity(const Eigen::Vector3d& l) { return l.sum() / 3.0; }

Westin westin(const Eigen::Vector3d& l) {
  const double s = l.sum();
  if (!(s > 0)) return {};
  return {(l[0] - l[1]) / s, 2.0 * (l[1] - l[2]) / s, 3.0 * l[2] / s};
}

bool positive_definite(const Eigen::Vector3d& l, double tolerance) {
  return l[0] > 0 && l[2] > tolerance * l[0] && l.allFinite();
}

}  // namespace tessera::dti
