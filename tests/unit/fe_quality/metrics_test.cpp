// Element metrics on hand-computed shapes, and against VTK's Verdict on random elements.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <random>

#include "tessera/fe/quality/quality_metrics.hpp"
#include "vtk_oracle.hpp"

using namespace tessera::fe;
using glm::dvec3;

namespace {
const double s3 = std::sqrt(3.0);
constexpr double eps = 1e-12;

ElementQuality quad(dvec3 a, dvec3 b, dvec3 c, dvec3 d) { return quad_quality({a, b, c, d}); }
}  // namespace

TEST(QuadMetrics, UnitSquareIsIdeal) {
  const ElementQuality q = quad({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
  EXPECT_NEAR(q.distortion, 1, eps);
  EXPECT_NEAR(q.aspect, 1, eps);
  EXPECT_NEAR(q.edge_ratio, 1, eps);
  EXPECT_NEAR(q.min_angle_deg, 90, eps);
  EXPECT_NEAR(q.max_angle_deg, 90, eps);
  EXPECT_NEAR(q.warping_deg, 0, eps);
  EXPECT_NEAR(q.skew, 0, eps);
  EXPECT_NEAR(q.taper, 0, eps);
  EXPECT_NEAR(q.scaled_jacobian, 1, eps);
}

TEST(QuadMetrics, RectangleHasAspectHalfAndEdgeRatioTwo) {
  const ElementQuality q = quad({0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0});
  EXPECT_NEAR(q.aspect, 0.5, eps);
  EXPECT_NEAR(q.edge_ratio, 2, eps);
  EXPECT_NEAR(q.distortion, 1, eps);  // equal diagonals
  EXPECT_NEAR(q.min_angle_deg, 90, eps);
  EXPECT_NEAR(q.scaled_jacobian, 1, eps);
}

TEST(QuadMetrics, Rhombus60HasDiagonalRatioOneOverSqrt3AndSkewHalf) {
  const ElementQuality q = quad({0, 0, 0}, {1, 0, 0}, {1.5, s3 / 2, 0}, {0.5, s3 / 2, 0});
  EXPECT_NEAR(q.distortion, 1 / s3, eps);
  EXPECT_NEAR(q.aspect, 1, eps);
  EXPECT_NEAR(q.min_angle_deg, 60, 1e-10);
  EXPECT_NEAR(q.max_angle_deg, 120, 1e-10);
  EXPECT_NEAR(q.skew, 0.5, eps);             // |cos| between the principal axes
  EXPECT_NEAR(q.taper, 0, eps);              // a parallelogram has no taper
  EXPECT_NEAR(q.scaled_jacobian, s3 / 2, eps);  // sin 60
  EXPECT_NEAR(q.warping_deg, 0, eps);
}

TEST(QuadMetrics, TrapezoidTaperIsCrossDerivativeOverShorterAxis) {
  // X1 = (3,0), X2 = (0,2), cross derivative (-1,0): taper = 1/2, skew 0.
  const ElementQuality q = quad({0, 0, 0}, {2, 0, 0}, {1.5, 1, 0}, {0.5, 1, 0});
  EXPECT_NEAR(q.taper, 0.5, eps);
  EXPECT_NEAR(q.skew, 0, eps);
  EXPECT_NEAR(q.min_angle_deg, std::atan2(1, 0.5) * 180 / M_PI, 1e-10);
}

TEST(QuadMetrics, LiftedCornerWarpsMoreAlongTheOtherDiagonal) {
  // Square with corner 3 lifted by 1: split 1-3 has normals (1,0,1), (0,-1,1): 60 deg;
  // split 0-2 has (0,0,1), (1,-1,1): acos(1/sqrt 3) = 54.7356 deg.
  const std::array<dvec3, 4> p{dvec3{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 1}};
  const QuadWarpSplits w = quad_warp_splits(p);
  EXPECT_NEAR(w.split13_deg, 60, 1e-10);
  EXPECT_NEAR(w.split02_deg, std::acos(1 / s3) * 180 / M_PI, 1e-10);
  EXPECT_NEAR(quad_quality(p).warping_deg, 60, 1e-10);
}

TEST(QuadMetrics, TinyWarpIsResolvedAccurately) {
  // cos w = 1/(1+h^2) on split 1-3, i.e. tan w = h sqrt(2+h^2); acos of that cosine would be off
  // by ~3e-9 deg here, which is why the metric uses atan2.
  const double h = 1e-7;
  const ElementQuality q = quad({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, h});
  EXPECT_NEAR(q.warping_deg, std::atan(h * std::sqrt(2 + h * h)) * 180 / M_PI, 1e-15);
  EXPECT_GT(q.warping_deg, 0);
}

TEST(QuadMetrics, ReflexCornerGivesMaxAngleAbove180AndNegativeJacobian) {
  // Arrowhead: interior angle at corner 3 is 360 - 126.87 = 233.13 deg.
  const ElementQuality q = quad({0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {1.5, 0.5, 0});
  EXPECT_NEAR(q.max_angle_deg, 360 - std::acos(-0.6) * 180 / M_PI, 1e-10);
  EXPECT_LT(q.scaled_jacobian, 0);
  EXPECT_NEAR(q.min_angle_deg, std::acos(3 / (2 * std::sqrt(2.5))) * 180 / M_PI, 1e-10);
}

TEST(QuadMetrics, DegenerateQuadGivesFailingValuesNotNaN) {
  const dvec3 o{1, 2, 3};
  const ElementQuality q = quad(o, o, o, o);
  for (Metric m : all_metrics) EXPECT_FALSE(std::isnan(q.value(m))) << metric_name(m);
  EXPECT_EQ(q.aspect, 0);
  EXPECT_EQ(q.edge_ratio, DBL_MAX);
  EXPECT_EQ(q.distortion, 0);
  EXPECT_EQ(q.scaled_jacobian, 0);
  // Collapsed quad (corner 3 on corner 2) is measured as the triangle 0 1 2, as Verdict does.
  const ElementQuality c = quad({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 1, 0});
  EXPECT_NEAR(c.min_angle_deg, 45, 1e-10);
  EXPECT_NEAR(c.max_angle_deg, 90, 1e-10);
  EXPECT_EQ(c.aspect, 0);
}

TEST(QuadMetrics, NonFiniteCornerGivesNaNEverywhere) {
  const ElementQuality q = quad({0, 0, 0}, {1, 0, 0}, {1, INFINITY, 0}, {0, 1, 0});
  for (Metric m : all_metrics) EXPECT_TRUE(std::isnan(q.value(m))) << metric_name(m);
  const ElementQuality t = tria_quality({dvec3{0, 0, 0}, {NAN, 0, 0}, {0, 1, 0}});
  for (Metric m : all_metrics) EXPECT_TRUE(std::isnan(t.value(m))) << metric_name(m);
}

TEST(TriaMetrics, EquilateralIsIdealAndSkewTaperDoNotApply) {
  const ElementQuality q = tria_quality({dvec3{0, 0, 0}, {1, 0, 0}, {0.5, s3 / 2, 0}});
  EXPECT_NEAR(q.distortion, 1, eps);
  EXPECT_NEAR(q.aspect, 1, eps);
  EXPECT_NEAR(q.min_angle_deg, 60, 1e-10);
  EXPECT_NEAR(q.max_angle_deg, 60, 1e-10);
  EXPECT_NEAR(q.scaled_jacobian, 1, eps);
  EXPECT_EQ(q.warping_deg, 0);
  EXPECT_TRUE(std::isnan(q.skew));
  EXPECT_TRUE(std::isnan(q.taper));
}

TEST(TriaMetrics, RightIsoscelesMediansAndJacobian) {
  // Medians: to the hypotenuse sqrt(2)/2, to a leg sqrt(5)/2: ratio sqrt(2/5).
  const ElementQuality q = tria_quality({dvec3{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  EXPECT_NEAR(q.distortion, std::sqrt(0.4), eps);
  EXPECT_NEAR(q.aspect, 1 / std::sqrt(2.0), eps);
  EXPECT_NEAR(q.min_angle_deg, 45, 1e-10);
  EXPECT_NEAR(q.max_angle_deg, 90, 1e-10);
  EXPECT_NEAR(q.scaled_jacobian, 2 / s3 * std::sin(M_PI / 4), eps);
}

TEST(TriaMetrics, CollinearTriangleHasZeroDistortion) {
  const ElementQuality q = tria_quality({dvec3{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
  EXPECT_NEAR(q.distortion, 0, 1e-9);
  EXPECT_NEAR(q.scaled_jacobian, 0, eps);
}

TEST(MetricNames, RoundTrip) {
  for (Metric m : all_metrics) EXPECT_EQ(metric_from_name(metric_name(m)), m);
  EXPECT_FALSE(metric_from_name("warpage").has_value());
}

// Random convex, warped, skewed and non-convex elements at many scales against Verdict.
TEST(VtkOracle, RandomElementsMatchVerdict) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<std::array<dvec3, 4>> quads;
  std::vector<std::array<dvec3, 3>> trias;
  for (int i = 0; i < 3000; ++i) {
    const double scale = std::pow(10.0, 3 * u(rng));
    const double jitter = i % 3 == 0 ? 0.05 : i % 3 == 1 ? 0.3 : 0.7;
    const double lift = i % 4 == 0 ? 0.0 : 0.4 * std::abs(u(rng));
    const dvec3 off{1e3 * u(rng), 1e3 * u(rng), 1e3 * u(rng)};
    const double a = M_PI * u(rng);
    auto rot = [&](dvec3 p) {
      return off + scale * dvec3{std::cos(a) * p.x - std::sin(a) * p.z, p.y, std::sin(a) * p.x + std::cos(a) * p.z};
    };
    const dvec3 base[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    std::array<dvec3, 4> q;
    for (int k = 0; k < 4; ++k) q[k] = rot(base[k] + dvec3{jitter * u(rng), jitter * u(rng), lift * u(rng)});
    quads.push_back(q);
    trias.push_back({q[0], q[1], q[2]});
  }
  EXPECT_EQ(tessera::test::compare_with_vtk(quads, trias, "random"), 0);
}
