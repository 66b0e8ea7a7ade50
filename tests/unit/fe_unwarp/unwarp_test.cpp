// Warping removal: eq. 2.4/2.5 on one quad computed by hand, the invariants (corners and
// unselected nodes fixed, no quad above the limit unless reported, finite positions) on generated
// and real decks, bad input and cancel.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "fe_test_meshes.hpp"
#include "tessera/fe/features/features.hpp"
#include "tessera/fe/quality/quality.hpp"
#include "tessera/fe/unwarp/unwarp.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::fe;
using namespace tessera::test;

namespace {

/// Largest warping over the quads, as Verdict defines it (README): both splits, angle between the
/// triangle normals, computed here without the library.
double warp_deg(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  auto ang = [](glm::dvec3 u, glm::dvec3 v) {
    return std::acos(std::clamp(glm::dot(glm::normalize(u), glm::normalize(v)), -1.0, 1.0)) * 180 / std::numbers::pi;
  };
  return std::max(ang(glm::cross(b - a, c - a), glm::cross(d - c, a - c)), ang(glm::cross(c - b, d - b), glm::cross(a - d, b - d)));
}
double quad_warp(const FeModel& m, std::size_t s) {
  const auto c = m.shell_corners(s);
  return warp_deg(m.node_position(c[0]), m.node_position(c[1]), m.node_position(c[2]), m.node_position(c[3]));
}

FeModel applied(const FeModel& m, const UnwarpResult& r) {
  FeModel out = m;
  out.apply_node_moves(r.nodes, r.positions);
  return out;
}

/// After unwarping: every quad above the limit is listed with a reason, corners did not move,
/// every position is finite.
void expect_unwarped(const FeModel& before, const UnwarpResult& r, double limit) {
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_EQ(r.nodes.size(), r.positions.size());
  const FeModel after = applied(before, r);
  std::set<std::int32_t> listed;
  for (const auto& q : r.remaining) listed.insert(q.shell);
  for (std::size_t s = 0; s < after.shell_count(); ++s)
    if (after.shell_corner_count(s) == 4 && quad_warp(after, s) > limit + 1e-9) {
      EXPECT_TRUE(listed.count(std::int32_t(s))) << "shell " << s;
    }
  for (const auto& p : r.positions) EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
  const FeatureResult f = detect_features(before);
  for (auto c : f.corner_nodes) EXPECT_EQ(after.node_position(c), before.node_position(c)) << "corner " << c << " moved";
}

}  // namespace

TEST(Unwarp, OneQuadGoesToItsSmoothingPlane) {
  // One quad, corner 2 lifted. With corner_angle 180 no node is a corner, so all four move.
  FeModel m = folded_grid(1, 1, 5, 0, [](int i, int j) { return i == 1 && j == 1 ? 0.6 : 0.0; });
  const glm::dvec3 v[4] = {m.node_position(0), m.node_position(1), m.node_position(3), m.node_position(2)};  // shell order
  // Eq. 2.4 by hand: split 1-3 (triangles 123, 301) has the larger angle for a lifted corner 2?
  // Take whichever is larger, as the thesis says.
  const glm::dvec3 n02a = glm::normalize(glm::cross(v[1] - v[0], v[2] - v[0])), n02b = glm::normalize(glm::cross(v[3] - v[2], v[0] - v[2]));
  const glm::dvec3 n13a = glm::normalize(glm::cross(v[2] - v[1], v[3] - v[1])), n13b = glm::normalize(glm::cross(v[0] - v[3], v[1] - v[3]));
  const bool use02 = std::acos(glm::dot(n02a, n02b)) >= std::acos(glm::dot(n13a, n13b));
  const glm::dvec3 n = glm::normalize(use02 ? n02a + n02b : n13a + n13b);
  const glm::dvec3 p = (v[0] + v[1] + v[2] + v[3]) / 4.0;
  const UnwarpResult r = unwarp(m, {.warping_limit = 5, .corner_angle = 180});
  ASSERT_TRUE(r.status.ok());
  EXPECT_EQ(r.warped_before_count, 1);
  EXPECT_EQ(r.warped_after_count, 0);
  EXPECT_EQ(r.iteration_count, 1);
  ASSERT_EQ(r.nodes_moved_count, 4);
  const int shell_slot[4] = {0, 1, 3, 2};  // node index -> position in the shell
  for (std::size_t i = 0; i < 4; ++i) {
    const glm::dvec3 x = v[shell_slot[r.nodes[i]]];
    const glm::dvec3 expect = x + glm::dot(p - x, n) * n;  // eq. 2.5
    EXPECT_NEAR(glm::length(r.positions[i] - expect), 0.0, 1e-12) << "node " << r.nodes[i];
  }
  EXPECT_LT(quad_warp(applied(m, r), 0), 1e-5);  // acos near 1: ~1e-6 deg of rounding
}

TEST(Unwarp, LoneQuadWithFourCornersIsReportedPinned) {
  FeModel m = folded_grid(1, 1, 5, 0, [](int i, int j) { return i == 1 && j == 1 ? 0.6 : 0.0; });
  const UnwarpResult r = unwarp(m, {.warping_limit = 5});  // its four nodes turn by 90 deg: corners
  expect_unwarped(m, r, 5);
  EXPECT_EQ(r.nodes_moved_count, 0);
  ASSERT_EQ(r.remaining.size(), 1u);
  EXPECT_EQ(r.remaining[0].reason, UnwarpRemain::pinned);
  EXPECT_EQ(r.pinned_count, 1);
}

TEST(Unwarp, QuadAtACornerIsFlattenedAroundIt) {
  // 4x4 grid, node (4,4) is a boundary corner; lifting (3,3) warps the corner quad and its neighbours.
  FeModel m = folded_grid(4, 4, 9, 0, [](int i, int j) { return i == 3 && j == 3 ? 0.5 : 0.0; });
  const UnwarpResult r = unwarp(m, {.warping_limit = 5});
  expect_unwarped(m, r, 5);
  EXPECT_GT(r.warped_before_count, 0);
  EXPECT_EQ(r.warped_after_count, 0);
  EXPECT_GT(r.nodes_moved_count, 0);
}

TEST(Unwarp, LiftedNodesInABumpyGridAreFlattened) {
  // Bumps small enough to stay below the crease angle (so they are no features), above 3 deg warping.
  FeModel m = folded_grid(10, 8, 99, 0, [](int i, int j) { return (i * 7 + j * 3) % 5 == 0 ? 0.1 : 0.0; });
  ASSERT_EQ(detect_features(m).crease_edge_count, 0);
  const UnwarpResult r = unwarp(m, {.warping_limit = 3});
  expect_unwarped(m, r, 3);
  EXPECT_GT(r.warped_before_count, 10);
  EXPECT_EQ(r.warped_after_count, r.pinned_count) << "only pinned quads may remain";
  EXPECT_GT(r.max_displacement, 0);
  EXPECT_LE(r.max_surface_distance, r.max_displacement + 1e-12);
  EXPECT_LT(r.quality_after.criteria[int(Metric::warping)].max, r.quality_before.criteria[int(Metric::warping)].max);
}

TEST(Unwarp, OnlySelectedNodesMove) {
  FeModel m = folded_grid(6, 6, 99, 0, [](int i, int j) { return i == 3 && j == 3 ? 0.5 : 0.0; });
  std::vector<std::int32_t> only{3 * 7 + 3, 3 * 7 + 2};
  const UnwarpResult r = unwarp(m, {.warping_limit = 5, .only_nodes = only});
  ASSERT_TRUE(r.status.ok());
  EXPECT_GT(r.nodes_moved_count, 0);
  for (auto v : r.nodes) EXPECT_TRUE(v == only[0] || v == only[1]) << v;
  const std::int32_t bad[] = {-1};
  EXPECT_EQ(unwarp(m, {.only_nodes = bad}).status.code, StatusCode::invalid_input);
}

TEST(Unwarp, BadInputIsSkippedAndReportedNeverNaN) {
  FeModel m = folded_grid(6, 6, 99, 0, [](int i, int j) { return i == 2 && j == 2 ? NAN : i == 4 && j == 4 ? 0.1 : 0.0; });
  // A collapsed quad (two corners at one place) and a duplicate of a warped quad.
  const std::int32_t collapse[] = {1};
  const glm::dvec3 to[] = {m.node_position(0)};
  m.apply_node_moves(collapse, to);
  const auto c = m.shell_corners(3 * 6 + 3);
  m.add_shell({.corners = c, .part = 0});
  const UnwarpResult r = unwarp(m, {.warping_limit = 3});
  expect_unwarped(m, r, 3);
  EXPECT_EQ(r.duplicate_count, 1);
  EXPECT_GT(r.degenerate_count, 0);  // the four quads around the NaN node
  for (const auto& q : r.remaining) EXPECT_NE(q.reason, UnwarpRemain::no_progress) << "shell " << q.shell << " " << q.warping_deg;
  for (auto v : r.nodes) EXPECT_NE(v, 2 * 7 + 2);
}

TEST(Unwarp, CancelLeavesNothingToApply) {
  FeModel m = folded_grid(6, 6, 99, 0, [](int i, int j) { return i == 3 && j == 3 ? 0.5 : 0.0; });
  Progress p;
  p.cancel();
  const UnwarpResult r = unwarp(m, {.warping_limit = 5}, p);
  EXPECT_EQ(r.status.code, StatusCode::cancelled);
  EXPECT_TRUE(r.nodes.empty());
}

TEST(Unwarp, W1000BelowTenDegreesNeverRaisesFailingCounts) {
  const FeModel m = io::read_fe_model(test::shared_data("fe/pynastran__W1000BOstat.dat"));
  const UnwarpResult r = unwarp(m, {.warping_limit = 10});
  expect_unwarped(m, r, 10);
  EXPECT_GT(r.warped_before_count, 0);
  EXPECT_LT(r.warped_after_count, r.warped_before_count);
  for (const auto& q : r.remaining) EXPECT_NE(q.reason, UnwarpRemain::no_progress) << to_string(q.reason);
  for (int k = 0; k < metric_count; ++k)
    EXPECT_LE(r.quality_after.criteria[k].hard_failing_count, r.quality_before.criteria[k].hard_failing_count) << metric_name(Metric(k));
  // At the thesis hard limit (45 deg) W1000 (max 38 deg, README) needs nothing.
  const UnwarpResult none = unwarp(m);
  EXPECT_EQ(none.warped_before_count, 0);
  EXPECT_EQ(none.nodes_moved_count, 0);
}
