#include "tessera/dti/tensor_volume.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace tessera::dti {

Eigen::Matrix3d Tensor6::matrix() const {
  Eigen::Matrix3d m;
  m << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  return m;
}

Tensor6 Tensor6::from_matrix(const Eigen::Matrix3d& m) {
  return {float(m(0, 0)), float(0.5 * (m(0, 1) + m(1, 0))), float(0.5 * (m(0, 2) + m(2, 0))),
          float(m(1, 1)), float(0.5 * (m(1, 2) + m(2, 1))), float(m(2, 2))};
}

bool Tensor6::finite() const {
  return std::isfinite(xx) && std::isfinite(xy) && std::isfinite(xz) && std::isfinite(yy) && std::isfinite(yz) &&
         std::isfinite(zz);
}

Eigen::Vector3d VolumeGrid::to_world(const Eigen::Vector3d& ijk) const {
  return voxel_to_world.topLeftCorner<3, 3>() * ijk + voxel_to_world.topRightCorner<3, 1>();
}

Eigen::Vector3d VolumeGrid::to_voxel(const Eigen::Vector3d& world) const {
  return voxel_to_world.topLeftCorner<3, 3>().inverse() * (world - voxel_to_world.topRightCorner<3, 1>());
}

Eigen::Vector3d VolumeGrid::spacing() const { return voxel_to_world.topLeftCorner<3, 3>().colwise().norm().transpose(); }

Eigen::Matrix3d VolumeGrid::rotation() const {
  Eigen::Matrix3d r = voxel_to_world.topLeftCorner<3, 3>();
  for (int c = 0; c < 3; ++c) {
    const double n = r.col(c).norm();
    if (n > 0) r.col(c) /= n;
  }
  return r;
}

bool VolumeGrid::contains_voxel(const Eigen::Vector3d& ijk) const {
  for (int a = 0; a < 3; ++a)
    if (!(ijk[a] >= -0.5 && ijk[a] <= dims[a] - 0.5)) return false;
  return true;
}

void Tracks::add(const std::vector<Eigen::Vector3f>& track) {
  points.insert(points.end(), track.begin(), track.end());
  offsets.push_back(points.size());
}

}  // namespace tessera::dti
