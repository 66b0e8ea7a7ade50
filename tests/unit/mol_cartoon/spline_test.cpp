// The cartoon's B-spline (thesis §1.2.1, §3.3.2) on backbones whose curve is known analytically.
#include <gtest/gtest.h>

#include <cmath>

#include "cartoon_fixtures.hpp"
#include "tessera/mol/cartoon/bspline.hpp"

using namespace tessera;

TEST(CartoonSpline, WeightsPartitionUnity) {
  for (float s : {0.0f, 0.25f, 0.5f, 1.0f}) {
    auto w = mol::bspline_weights(s);
    auto d = mol::bspline_derivative_weights(s);
    EXPECT_NEAR(w[0] + w[1] + w[2] + w[3], 1.0f, 1e-6f);
    EXPECT_NEAR(d[0] + d[1] + d[2] + d[3], 0.0f, 1e-6f);
  }
  auto w0 = mol::bspline_weights(0.0f);  // the knot: (c[i-1] + 4 c[i] + c[i+1]) / 6
  EXPECT_NEAR(w0[0], 1.0f / 6, 1e-6f);
  EXPECT_NEAR(w0[1], 4.0f / 6, 1e-6f);
  EXPECT_NEAR(w0[2], 1.0f / 6, 1e-6f);
  EXPECT_NEAR(w0[3], 0.0f, 1e-6f);
}

// Evenly spaced Cα on a line: a cubic B-spline reproduces linear data, so either choice of control
// points gives the line itself, sample k of section i at (i + k / S) * 3.8 Å.
TEST(CartoonSpline, StraightBackbone_OnTheLineEvenlySpaced) {
  const auto nodes = test::straight_points(7);
  for (bool interpolate : {false, true}) {
    auto c = mol::bspline_control_points(nodes, interpolate);
    ASSERT_EQ(c.size(), nodes.size() + 2);
    std::vector<glm::vec3> p, d;
    mol::sample_bspline(c, 12, p, &d);
    ASSERT_EQ(p.size(), 6u * 12 + 1);
    for (std::size_t j = 0; j < p.size(); ++j) {
      EXPECT_NEAR(p[j].x, 3.8f * float(j) / 12.0f, 1e-4f) << j;
      EXPECT_NEAR(p[j].y, 0.0f, 1e-5f);
      EXPECT_NEAR(p[j].z, 0.0f, 1e-5f);
      EXPECT_NEAR(d[j].x, 3.8f, 1e-4f) << j;  // Å per section, constant
    }
  }
}

// The α-helix. As the thesis has it (Cα are the control points) the curve approximates: at residue
// i it lies at (c[i-1] + 4 c[i] + c[i+1]) / 6, on the helix's axis side at radius
// 2.3 (4 + 2 cos 100°) / 6 = 1.40 Å with the same rise. Interpolating, it passes through every Cα.
TEST(CartoonSpline, HelicalBackbone_ApproximatesAsTheThesisInterpolatesOnRequest) {
  const int n = 16, s = 12;
  std::vector<glm::vec3> nodes;
  for (int i = 0; i < n; ++i) nodes.push_back(test::helix_point(float(i)));
  std::vector<glm::vec3> p;
  mol::sample_bspline(mol::bspline_control_points(nodes, false), s, p);
  ASSERT_EQ(p.size(), std::size_t((n - 1) * s + 1));
  const float r = 2.3f * (4.0f + 2.0f * std::cos(100.0f * std::numbers::pi_v<float> / 180.0f)) / 6.0f;
  EXPECT_NEAR(r, 1.40f, 0.01f);
  for (int i = 1; i + 1 < n; ++i) {
    const glm::vec3 q = p[std::size_t(i * s)], ca = nodes[std::size_t(i)];
    EXPECT_NEAR(std::hypot(q.x, q.y), r, 1e-3f) << i;
    EXPECT_NEAR(q.z, 1.5f * float(i), 1e-3f) << i;
    EXPECT_NEAR(std::atan2(q.y, q.x), std::atan2(ca.y, ca.x), 1e-3f) << i;  // same phase as its Cα
  }
  EXPECT_NEAR(glm::length(p.front() - nodes.front()), 0.0f, 1e-5f);  // the ends are pinned
  EXPECT_NEAR(glm::length(p.back() - nodes.back()), 0.0f, 1e-5f);

  mol::sample_bspline(mol::bspline_control_points(nodes, true), s, p);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(glm::length(p[std::size_t(i * s)] - nodes[std::size_t(i)]), 0.0f, 1e-4f) << i;
  // Half a residue on, the interpolating spline of a periodic sequence lies at radius
  // 2.3 * 6 / (4 + 2 cos ω) * (2 cos 1.5ω + 46 cos 0.5ω) / 48 = 2.19 Å (ω = 100°), in phase and at
  // the helix's height: 0.11 Å inside the analytic helix (away from the ends).
  for (int i = 3; i + 4 < n; ++i) {
    const glm::vec3 q = p[std::size_t(i * s + s / 2)], h = test::helix_point(float(i) + 0.5f);
    EXPECT_NEAR(std::hypot(q.x, q.y), 2.19f, 0.02f) << i;
    EXPECT_NEAR(q.z, h.z, 1e-3f) << i;
    EXPECT_LT(glm::length(q - h), 0.13f) << i;
  }
}

TEST(CartoonSpline, TwoNodes_AStraightSection) {
  std::vector<glm::vec3> nodes{{0, 0, 0}, {3.8f, 0, 0}};
  std::vector<glm::vec3> p;
  mol::sample_bspline(mol::bspline_control_points(nodes, true), 4, p);
  ASSERT_EQ(p.size(), 5u);
  for (int k = 0; k <= 4; ++k) EXPECT_NEAR(p[std::size_t(k)].x, 0.95f * float(k), 1e-5f);
  mol::sample_bspline(mol::bspline_control_points(std::vector<glm::vec3>{{1, 2, 3}}, false), 4, p);
  EXPECT_TRUE(p.empty());  // one node is no curve
}
