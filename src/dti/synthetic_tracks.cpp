#include "tessera/dti/synthetic_tracks.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace tessera::dti {

void add_helix(SyntheticTracks& out, const HelixParams& p) {
  constexpr double kTwoPi = 6.283185307179586;
  const int n = std::max(2, int(std::lround(p.turns * p.points_per_turn)) + 1);
  const double c = p.pitch / kTwoPi;  // rise per radian
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < n; ++i) {
    const double s = double(i) / double(n - 1);  // 0..1 along the track
    const double a = s * p.turns * kTwoPi;
    const Eigen::Vector3d pos = p.center + Eigen::Vector3d(p.radius * std::cos(a), p.radius * std::sin(a), c * a);
    const Eigen::Vector3d t = Eigen::Vector3d(-p.radius * std::sin(a), p.radius * std::cos(a), c).normalized();
    const Eigen::Vector3d nrm(-std::cos(a), -std::sin(a), 0.0);  // principal normal, towards the axis
    const Eigen::Vector3d b = t.cross(nrm);
    const double twist = s * p.twist_turns * kTwoPi;
    const Eigen::Vector3d e2 = std::cos(twist) * nrm + std::sin(twist) * b;
    const Eigen::Vector3d e3 = t.cross(e2);
    Eigen::Vector3d l = p.eigenvalues;
    if (p.vary_shape) {
      // linear (l1 >> l2 = l3) at the start, planar (l1 = l2 >> l3) halfway, spherical at the end
      const double m = l.sum() / 3.0;
      const Eigen::Vector3d lin(3.0 * m * 0.8, 3.0 * m * 0.1, 3.0 * m * 0.1);
      const Eigen::Vector3d pla(3.0 * m * 0.46, 3.0 * m * 0.44, 3.0 * m * 0.1);
      const Eigen::Vector3d sph(m * 1.04, m * 1.0, m * 0.96);
      l = s < 0.5 ? lin + (pla - lin) * (2.0 * s) : pla + (sph - pla) * (2.0 * s - 1.0);
    }
    const Eigen::Matrix3d d = l[0] * t * t.transpose() + l[1] * e2 * e2.transpose() + l[2] * e3 * e3.transpose();
    pts.push_back(pos.cast<float>());
    out.tensors.push_back(Tensor6::from_matrix(d));
  }
  out.tracks.add(pts);
}

}  // namespace tessera::dti
