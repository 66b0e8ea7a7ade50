// Hierarchical relaxation (thesis §2.3.2) from a picked node.
#include <gtest/gtest.h>

#include <cmath>

#include "relax_support.hpp"
#include "tessera/fe/quality/quality.hpp"
#include "tessera/fe/relax/relax_local.hpp"

using namespace tessera;
using namespace tessera::fe;

namespace {

double local_flat(double, double) { return 0.0; }
double local_bump(double x, double y) { return 2.0 * std::sin(x * 0.3) * std::cos(y * 0.25); }

// A regular 20 x 20 grid with one node pushed far off its place.
FeModel dented_grid() {
  FeModel m = test::grid_model(20, 20, 0.0, flat);
  const std::int32_t v = 10 * 21 + 10;
  m.apply_node_moves(std::vector<std::int32_t>{v}, std::vector<glm::dvec3>{{10.45, 10.4, 0}});
  return m;
}

}  // namespace

TEST(RelaxLocal, PulledNodeGoesBackAndFarNodesAreNotTouched) {
  const FeModel m = dented_grid();
  RelaxLocalParams p;
  p.start_node = 10 * 21 + 10;
  const RelaxLocalResult r = relax_local(m, test::boundary_features(m), p);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  FeModel out = m;
  out.apply_node_moves(r.nodes, r.positions);
  EXPECT_LT(glm::length(out.node_position(std::size_t(p.start_node)) - glm::dvec3(10, 10, 0)), 0.1);
  // Rings stop once two rings in a row settle: nodes 5+ rings out never move.
  for (std::int32_t v : r.nodes) {
    const glm::dvec3 q = m.node_position(std::size_t(v));
    EXPECT_LE(std::max(std::abs(q.x - 10), std::abs(q.y - 10)), 6.0) << v;
  }
  EXPECT_GE(r.ring_count, 2);
  EXPECT_LT(r.ring_count, 10);
  EXPECT_GE(r.iteration_count, 1);
  EXPECT_LT(r.node_update_count, 200);  // the rings of radius < 10 hold fewer nodes
}

TEST(RelaxLocal, LaterSweepsVisitOnlyNodesThatMoved) {
  const FeModel m = test::grid_model(30, 30, 0.3, local_flat, 13);
  RelaxLocalParams p;
  p.start_node = 15 * 31 + 15;
  p.threshold = 1e-3;
  const RelaxLocalResult r = relax_local(m, test::boundary_features(m), p);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_GE(r.iteration_count, 3);
  const int ring_nodes = 29 * 29;  // an upper bound on the first sweep: the interior nodes
  EXPECT_LT(r.node_update_count, ring_nodes * r.iteration_count);
  FeModel out = m;
  out.apply_node_moves(r.nodes, r.positions);
  double before = 0, after = 0;  // mean smallest angle
  for (double v : compute_quality(m).field[Metric::min_angle]) before += v;
  for (double v : compute_quality(out).field[Metric::min_angle]) after += v;
  EXPECT_GT(after, before + 2.0 * double(m.shell_count()));
}

TEST(RelaxLocal, KeepsNodesOnTheSurfaceAndTheBoundary) {
  const FeModel m = test::grid_model(12, 12, 0.35, local_bump, 11);
  const FeatureResult f = test::boundary_features(m, 30.0);
  RelaxLocalParams p;
  p.start_node = 6 * 13 + 6;
  p.threshold = 1e-4;
  const RelaxLocalResult r = relax_local(m, f, p);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_GT(r.nodes_moved_count, 20);
  std::vector<std::int32_t> all(m.shell_count());
  for (std::size_t s = 0; s < all.size(); ++s) all[s] = std::int32_t(s);
  const double size = 2 * m.bounds().radius();
  for (std::size_t k = 0; k < r.nodes.size(); ++k) {
    const std::int32_t v = r.nodes[k];
    ASSERT_NE(f.node_roles[v], NodeRole::corner);
    EXPECT_LE(test::surface_distance(r.positions[k], m, all), 1e-9 * size);
    if (f.node_roles[v] == NodeRole::boundary) {
      double d = 1e300;
      for (const auto& line : f.feature_lines) d = std::min(d, test::polyline_distance(r.positions[k], line, m.node_positions()));
      EXPECT_LE(d, 1e-6 * size);
    }
  }
}

TEST(RelaxLocal, UnselectedNodesStayAndCancelGivesNothing) {
  const FeModel m = dented_grid();
  const FeatureResult f = test::boundary_features(m);
  std::vector<std::int32_t> only{10 * 21 + 10, 10 * 21 + 11, 11 * 21 + 10};
  RelaxLocalParams p;
  p.start_node = 10 * 21 + 10;
  p.only_nodes = only;
  const RelaxLocalResult r = relax_local(m, f, p);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_GE(r.nodes_moved_count, 1);
  for (std::int32_t v : r.nodes) EXPECT_TRUE(std::find(only.begin(), only.end(), v) != only.end()) << v;
  Progress progress;
  progress.cancel();
  const RelaxLocalResult c = relax_local(m, f, p, progress);
  EXPECT_EQ(c.status.code, StatusCode::cancelled);
  EXPECT_TRUE(c.positions.empty());
}
