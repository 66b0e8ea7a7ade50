// ODE relaxation on procedural meshes whose right answer is known: a jittered flat grid relaxes
// back towards the regular grid, a jittered curved sheet stays on its original surface.
#include <gtest/gtest.h>

#include <cmath>

#include "relax_support.hpp"
#include "tessera/fe/quality/quality.hpp"
#include "tessera/fe/relax/relax.hpp"

using namespace tessera;
using namespace tessera::fe;

namespace {

double synthetic_flat(double, double) { return 0.0; }
double synthetic_bump(double x, double y) { return 2.0 * std::sin(x * 0.3) * std::cos(y * 0.25); }

double min_angle_worst(const FeModel& m) {
  const QualityResult q = compute_quality(m);
  double w = 180;
  for (double v : q.field[Metric::min_angle]) w = std::min(w, v);
  return w;
}

FeModel applied(const FeModel& m, const RelaxResult& r) {
  FeModel out = m;
  out.apply_node_moves(r.nodes, r.positions);
  return out;
}

}  // namespace

TEST(Relax, JitteredFlatGridGoesBackTowardsSquares) {
  const FeModel m = test::grid_model(12, 10, 0.3, flat);
  const FeatureResult f = test::boundary_features(m);
  const RelaxResult r = relax(m, f);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_TRUE(r.converged);
  EXPECT_GT(r.steps_accepted_count, 3);
  EXPECT_GT(r.nodes_moved_count, 50);
  const FeModel out = applied(m, r);
  // The regular grid is the equilibrium: interior nodes end near their integer positions.
  double worst_off = 0;
  for (std::size_t v = 0; v < out.node_count(); ++v) {
    const glm::dvec3 p = out.node_position(v);
    EXPECT_EQ(p.z, 0.0);
    worst_off = std::max(worst_off, glm::length(p - glm::round(p)));
  }
  EXPECT_LT(worst_off, 0.05);
  EXPECT_GT(min_angle_worst(out), min_angle_worst(m) + 10);
  EXPECT_NEAR(r.mean_edge_length, 1.0, 0.05);
}

TEST(Relax, NeverMovesCornersAndKeepsBoundaryOnItsLine) {
  const FeModel m = test::grid_model(8, 8, 0.35, synthetic_bump, 3);
  const FeatureResult f = test::boundary_features(m, 30.0);
  const RelaxResult r = relax(m, f);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const FeModel out = applied(m, r);
  const double size = (2 * m.bounds().radius());
  for (std::size_t v = 0; v < m.node_count(); ++v) {
    if (f.node_roles[v] == NodeRole::corner) { EXPECT_EQ(out.node_position(v), m.node_position(v)) << v; }
    if (f.node_roles[v] != NodeRole::boundary) continue;
    double d = 1e300;
    for (const auto& line : f.feature_lines) d = std::min(d, test::polyline_distance(out.node_position(v), line, m.node_positions()));
    EXPECT_LE(d, 1e-6 * size) << v;
  }
}

TEST(Relax, FreeNodesStayOnTheCurvedOriginalSurface) {
  const FeModel m = test::grid_model(10, 10, 0.35, synthetic_bump, 5);
  const FeatureResult f = test::boundary_features(m, 30.0);
  const RelaxResult r = relax(m, f);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_GT(r.nodes_moved_count, 40);
  std::vector<std::int32_t> all(m.shell_count());
  for (std::size_t s = 0; s < all.size(); ++s) all[s] = std::int32_t(s);
  double worst = 0;
  for (std::size_t k = 0; k < r.nodes.size(); ++k) worst = std::max(worst, test::surface_distance(r.positions[k], m, all));
  EXPECT_LE(worst, 1e-9 * (2 * m.bounds().radius()));
  EXPECT_LE(r.max_surface_distance, 1e-9 * (2 * m.bounds().radius()));
  EXPECT_GT(r.max_displacement, 0.05);
}

TEST(Relax, UnselectedNodesStayExactlyFixed) {
  const FeModel m = test::grid_model(10, 10, 0.3, synthetic_flat, 7);
  const FeatureResult f = test::boundary_features(m);
  std::vector<std::int32_t> only;
  for (std::size_t v = 0; v < m.node_count(); ++v)
    if (m.node_position(v).x < 5) only.push_back(std::int32_t(v));
  RelaxParams p;
  p.only_nodes = only;
  const RelaxResult r = relax(m, f, p);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_GT(r.nodes_moved_count, 10);
  for (std::int32_t v : r.nodes) EXPECT_LT(m.node_position(std::size_t(v)).x, 5) << v;
  EXPECT_GT(r.input.unselected_node_count, 30);
}

TEST(Relax, ResultDoesNotDependOnTheThreadCount) {
  const FeModel m = test::grid_model(70, 70, 0.3, synthetic_bump, 9);  // > 4096 movable nodes: several chunks
  const FeatureResult f = test::boundary_features(m, 30.0);
  RelaxParams p;
  p.max_time = 5;
  p.threads = 1;
  const RelaxResult one = relax(m, f, p);
  p.threads = 3;
  const RelaxResult three = relax(m, f, p);
  ASSERT_TRUE(one.status.ok()) << one.status.message;
  ASSERT_GT(one.nodes_moved_count, 1000);
  EXPECT_EQ(one.nodes, three.nodes);
  EXPECT_EQ(one.positions, three.positions);  // bit for bit
  EXPECT_EQ(one.steps_accepted_count, three.steps_accepted_count);
}

TEST(Relax, CancelGivesNoPositions) {
  const FeModel m = test::grid_model(10, 10, 0.3, flat);
  Progress progress;
  progress.cancel();
  const RelaxResult r = relax(m, test::boundary_features(m), {}, progress);
  EXPECT_EQ(r.status.code, StatusCode::cancelled);
  EXPECT_TRUE(r.nodes.empty());
  EXPECT_TRUE(r.positions.empty());
}
