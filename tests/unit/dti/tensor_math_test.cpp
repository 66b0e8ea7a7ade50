// Eigensystem, FA, MD and Westin against their closed forms.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <random>

#include "dti_test_util.hpp"
#include "tessera/dti/fast_tensor.hpp"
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


// The tracker's closed-form e1 and invariant FA (fast_tensor.hpp) against the full
// eigensystem on random SPD tensors: random frames, eigenvalues 0.05e-3..3e-3 mm^2/s with l1 at
// least 1 % above l2 (e1 is defined), including near-prolate (r ~ 1) and near-oblate (the
// acos branch near the double root) shapes; cold and warm-started Newton.
TEST(TensorMath, FastPrincipalDirectionAndFaMatchTheEigensystem) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  double worst_angle = 0, worst_fa = 0, worst_warm = 0;
  int warm_starts = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Matrix3d r = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
    double l1 = 0.05e-3 + 2.95e-3 * u(rng), l2 = 0.05e-3 + (l1 - 0.05e-3) * u(rng), l3 = 0.05e-3 + (l2 - 0.05e-3) * u(rng);
    switch (i % 4) {
      case 1: l3 = l2 * (1 - 1e-3 * u(rng)); break;        // near prolate
      case 2: l2 = l1 / (1.01 + 0.02 * u(rng)); break;    // near oblate: l1 just above l2
      default: break;
    }
    l2 = std::min(l2, l1 / 1.01);
    l3 = std::min(l3, l2);
    const Eigen::Matrix3d t = test::tensor_from(Eigen::Vector3d(l1, l2, l3), r);
    const Sym6 s = to_sym6(t);
    const Eigensystem ref = eigensystem(t);
    const Eigen::Vector3d e1 = principal_direction_fast(s);
    ASSERT_NEAR(e1.norm(), 1.0, 1e-12) << i;
    const double angle = std::acos(std::min(1.0, std::abs(e1.dot(ref.vectors.col(0)))));
    worst_angle = std::max(worst_angle, angle);
    EXPECT_LT(angle, 1e-6) << i << " l = " << l1 << " " << l2 << " " << l3;
    const double fa = fa_fast(s), fa_ref = fractional_anisotropy(ref.values);
    worst_fa = std::max(worst_fa, std::abs(fa - fa_ref));
    EXPECT_NEAR(fa, fa_ref, 1e-9) << i;
    // Warm start from the deviator's l1 of a nearby tensor (as along a track), then from itself.
    const Sym6 near = to_sym6(test::tensor_from(Eigen::Vector3d(l1 * 1.01, l2, l3 * 0.99), r));
    double warm = 0;
    principal_direction_fast(near, &warm);
    warm_starts += warm > 0;
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector3d w = principal_direction_fast(s, &warm);
      const double a = std::acos(std::min(1.0, std::abs(w.dot(ref.vectors.col(0)))));
      worst_warm = std::max(worst_warm, a);
      EXPECT_LT(a, 1e-6) << i << " warm pass " << k;
    }
  }
  std::printf("fast e1: worst angle %.3g rad cold, %.3g rad warm; worst FA error %.3g; %d of 20000 warm starts\n",
              worst_angle, worst_warm, worst_fa, warm_starts);
  // Isotropic: no direction in closed form, the fallback still gives a unit vector; FA 0.
  const Sym6 iso = to_sym6(Eigen::Matrix3d::Identity() * 1e-3);
  EXPECT_NEAR(principal_direction_fast(iso).norm(), 1.0, 1e-12);
  EXPECT_NEAR(fa_fast(iso), 0.0, 1e-12);
  EXPECT_EQ(fa_fast(Sym6{0, 0, 0, 0, 0, 0}), 0.0);
}

}  // namespace
}  // namespace tessera::dti
