// Tensor sampling: trilinear of equal tensors is the tensor, masked voxels do not contribute,
// log-Euclidean averages determinants geometrically, results stay positive definite; FA maps.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>

#include "dti_test_util.hpp"
#include "tessera/dti/tensor_field.hpp"
#include "tessera/dti/tensor_math.hpp"

namespace tessera::dti {
namespace {

TensorVolume two_by_two(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  TensorVolume v;
  v.grid.dims = {2, 2, 2};
  v.tensors.resize(8);
  v.mask.assign(8, 1);
  for (int i = 0; i < 8; ++i) v.tensors[i] = Tensor6::from_matrix((i & 1) ? b : a);  // a at i = 0, b at i = 1
  return v;
}

const Eigen::Matrix3d kA = test::tensor_from({1.7e-3, 0.3e-3, 0.2e-3}, Eigen::Matrix3d::Identity());
const Eigen::Matrix3d kB = test::tensor_from({0.9e-3, 0.8e-3, 0.1e-3},
                                             Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix());

TEST(TensorField, TrilinearOfEqualTensorsIsTheTensor) {
  const TensorVolume v = two_by_two(kA, kA);
  for (auto mode : {TensorInterpolation::nearest, TensorInterpolation::trilinear, TensorInterpolation::log_euclidean}) {
    const TensorField f(v, mode);
    Eigen::Matrix3d t;
    ASSERT_TRUE(f.sample_voxel({0.3, 0.6, 0.45}, t));
    EXPECT_LT((t - kA).norm() / kA.norm(), 1e-6) << int(mode);
  }
}

TEST(TensorField, TrilinearIsComponentWiseAndSkipsMaskedVoxels) {
  TensorVolume v = two_by_two(kA, kB);
  const TensorField f(v, TensorInterpolation::trilinear);
  Eigen::Matrix3d t;
  ASSERT_TRUE(f.sample_voxel({0.25, 0.5, 0.5}, t));
  EXPECT_LT((t - (0.75 * kA + 0.25 * kB)).norm() / kA.norm(), 1e-6);
  for (int i = 1; i < 8; i += 2) v.mask[i] = 0;  // every b voxel out
  ASSERT_TRUE(f.sample_voxel({0.25, 0.5, 0.5}, t));
  EXPECT_LT((t - kA).norm() / kA.norm(), 1e-6);  // weights renormalised over the a voxels
  v.mask.assign(8, 0);
  EXPECT_FALSE(f.sample_voxel({0.25, 0.5, 0.5}, t));  // all masked: no sample
  v.mask.assign(8, 1);
  EXPECT_FALSE(f.sample_voxel({-0.6, 0.5, 0.5}, t));  // outside the grid box
  EXPECT_FALSE(f.sample_world({0.5, 1.6, 0.5}, t));
}

TEST(TensorField, LogEuclideanAveragesDeterminantsGeometricallyAndStaysPositive) {
  const TensorVolume v = two_by_two(kA, kB);
  const TensorField le(v, TensorInterpolation::log_euclidean), tri(v, TensorInterpolation::trilinear);
  for (double x : {0.1, 0.3, 0.5, 0.8}) {
    Eigen::Matrix3d t, u;
    ASSERT_TRUE(le.sample_voxel({x, 0.2, 0.7}, t));
    ASSERT_TRUE(tri.sample_voxel({x, 0.2, 0.7}, u));
    const double expected = std::exp((1 - x) * std::log(kA.determinant()) + x * std::log(kB.determinant()));
    EXPECT_NEAR(t.determinant() / expected, 1.0, 1e-5) << x;
    EXPECT_TRUE(positive_definite(eigensystem(t).values)) << x;
    EXPECT_TRUE(positive_definite(eigensystem(u).values)) << x;
    EXPECT_GE(u.determinant(), t.determinant() * (1 - 1e-6)) << x;  // linear interpolation swells
  }
}

TEST(TensorField, ScalarMapsAndFaRange) {
  TensorVolume v = two_by_two(kA, kB);
  v.mask[7] = 0;
  const ScalarVolume fa = fa_volume(v);
  EXPECT_NEAR(fa.values[0], fractional_anisotropy(Eigen::Vector3d(1.7e-3, 0.3e-3, 0.2e-3)), 1e-6);
  EXPECT_EQ(fa.values[7], 0.0f);
  const auto [lo, hi] = fa_range(v);
  EXPECT_NEAR(lo, std::min(fa.values[0], fa.values[1]), 1e-6);
  EXPECT_NEAR(hi, std::max(fa.values[0], fa.values[1]), 1e-6);
  EXPECT_NEAR(md_volume(v).values[0], 2.2e-3 / 3, 1e-9);
  const WestinVolumes w = westin_volumes(v);
  EXPECT_NEAR(w.linear.values[0] + w.planar.values[0] + w.spherical.values[0], 1.0, 1e-6);
  const RgbVolume rgb = rgb_volume(v);
  EXPECT_NEAR(rgb.values[0].x(), fa.values[0], 1e-6);  // e1 = x
  EXPECT_NEAR(rgb.values[0].y(), 0.0, 1e-6);
}

}  // namespace
}  // namespace tessera::dti
