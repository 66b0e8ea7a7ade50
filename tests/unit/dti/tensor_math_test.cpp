// Eigensystem, FA, MD and Westin against their closed forms.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "dti_test_util.hpp"
#include "tessera/dti/tensor_math.hpp"

namespace tessera::dti {
namespace {

TEST(TensorMath, EigensystemOfARotatedDiagonalTensor) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d l(1.7e-3, 0.5e-3, 0.2e-3);
  const Eigensystem e = eigensystem(test::tensor_from(l, r));
  EXPECT_NEAR((e.values - l).norm() / l.norm(), 0, 1e-12);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(std::abs(e.vectors.col(c).dot(r.col(c))), 1.0, 1e-10) << c;
  EXPECT_NEAR(e.vectors.col(0).cross(e.vectors.col(1)).dot(e.vectors.col(2)), 1.0, 1e-12);  // right-handed
}

TEST(TensorMath, FaMdWestinClosedForms) {
  const Eigen::Vector3d l(3, 2, 1);
  // FA = sqrt(1/2) sqrt(1 + 1 + 4) / sqrt(14)
  EXPECT_NEAR(fractional_anisotropy(l), std::sqrt(0.5 * 6.0 / 14.0), 1e-15);
  EXPECT_NEAR(mean_diffusivity(l), 2.0, 1e-15);
  const Westin w = westin(l);
  EXPECT_NEAR(w.linear, 1.0 / 6, 1e-15);
  EXPECT_NEAR(w.planar, 2.0 / 6, 1e-15);
  EXPECT_NEAR(w.spherical, 3.0 / 6, 1e-15);
  EXPECT_NEAR(w.linear + w.planar + w.spherical, 1.0, 1e-15);
  EXPECT_EQ(fractional_anisotropy(Eigen::Vector3d(1, 1, 1)), 0.0);      // isotropic
  EXPECT_NEAR(fractional_anisotropy(Eigen::Vector3d(1, 0, 0)), 1.0, 1e-15);  // a line
  EXPECT_EQ(fractional_anisotropy(Eigen::Vector3d::Zero()), 0.0);
  EXPECT_EQ(westin(Eigen::Vector3d::Zero()).linear, 0.0);
  EXPECT_TRUE(positive_definite(l));
  EXPECT_FALSE(positive_definite(Eigen::Vector3d(1, 1, -1e-9)));
}

}  // namespace
}  // namespace tessera::dti
