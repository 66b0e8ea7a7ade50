#include "tessera/dti/synthetic_fields.hpp"

#include <cmath>

namespace tessera::dti {

namespace {

template <class Direction>
TensorVolume make_field(const SyntheticFieldParams& p, Direction&& direction) {
  TensorVolume out;
  out.grid.dims = p.dims;
  out.grid.voxel_to_world.setIdentity();
  out.grid.voxel_to_world.topLeftCorner<3, 3>() *= p.spacing_mm;
  out.grid.voxel_to_world.topRightCorner<3, 1>() = p.origin;
  out.tensors.resize(out.grid.voxel_count());
  out.mask.assign(out.grid.voxel_count(), 1);
  out.source = "synthetic";
  for (int k = 0; k < p.dims[2]; ++k)
    for (int j = 0; j < p.dims[1]; ++j)
      for (int i = 0; i < p.dims[0]; ++i) {
        const Eigen::Vector3d x = out.grid.to_world(Eigen::Vector3d(i, j, k));
        Eigen::Vector3d e1;
        Eigen::Matrix3d d = p.isotropic * Eigen::Matrix3d::Identity();
        if (direction(x, e1)) {
          const Eigen::Matrix3d pe = e1 * e1.transpose();
          d = p.axial * pe + p.radial * (Eigen::Matrix3d::Identity() - pe);
        }
        out.tensors[out.grid.index(i, j, k)] = Tensor6::from_matrix(d);
      }
  return out;
}

}  // namespace

TensorVolume circle_arc_field(const SyntheticFieldParams& params, const Eigen::Vector3d& centre, double radius_min,
                              double radius_max) {
  return make_field(params, [&](const Eigen::Vector3d& x, Eigen::Vector3d& e1) {
    const Eigen::Vector2d r(x.x() - centre.x(), x.y() - centre.y());
    const double n = r.norm();
    if (n < radius_min || n > radius_max || n == 0) return false;
    e1 = Eigen::Vector3d(-r.y(), r.x(), 0) / n;
    return true;
  });
}

TensorVolume helix_field(const SyntheticFieldParams& params, const Eigen::Vector3d& centre, double radius_min,
                         double radius_max, double pitch_mm) {
  return make_field(params, [&](const Eigen::Vector3d& x, Eigen::Vector3d& e1) {
    const Eigen::Vector2d r(x.x() - centre.x(), x.y() - centre.y());
    const double n = r.norm();
    if (n < radius_min || n > radius_max || n == 0) return false;
    // d/dt (r cos t, r sin t, pitch t / 2pi) = (-r sin t, r cos t, pitch / 2pi)
    e1 = Eigen::Vector3d(-r.y(), r.x(), pitch_mm / (2 * M_PI)).normalized();
    return true;
  });
}

TensorVolume benchmark_field_128() {
  SyntheticFieldParams p;
  p.dims = {128, 128, 128};
  const Eigen::Vector3d c(63.5, 63.5, 0);
  return make_field(p, [&](const Eigen::Vector3d& x, Eigen::Vector3d& e1) {
    const Eigen::Vector2d r(x.x() - c.x(), x.y() - c.y());
    const double n = r.norm();
    if (n < 16 || n > 56 || r.x() < 0 || r.y() < 0) return false;
    e1 = Eigen::Vector3d(-r.y(), r.x(), 0) / n;
    return true;
  });
}

}  // namespace tessera::dti
