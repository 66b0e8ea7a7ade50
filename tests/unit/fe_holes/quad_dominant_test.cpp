// Quad-dominant patches (fe/holes/quad_dominant): triangle pairs merged into quads within the
// thesis profile's quad targets, the surface unchanged (area, closure, no crossing), feature and
// split edges kept, and the quads written as CQUAD4 shells that close the hole.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "tessera/fe/holes/fill_front.hpp"
#include "tessera/fe/holes/fill_holes.hpp"
#include "tessera/fe/holes/patch_check.hpp"
#include "tessera/fe/holes/quad_dominant.hpp"
#include "tessera/fe/quality/quality_metrics.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "hole_meshes.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::fe;

namespace {

const BoundaryLoop& quad_hole(const HoleResult& h) {
  return *std::find_if(h.loops.begin(), h.loops.end(), [](const auto& l) { return l.kind == LoopClass::hole; });
}

// Every directed element edge of the patch: a loop edge once, an inner edge once each way.
void expect_closed_and_consistent(const BoundaryLoop& loop, const FillPatch& f) {
  std::map<std::pair<std::int32_t, std::int32_t>, int> uses;
  auto add = [&](const auto& c) {
    for (std::size_t k = 0; k < c.size(); ++k) ++uses[{c[k], c[(k + 1) % c.size()]}];
  };
  for (const auto& t : f.triangles) add(t);
  for (const auto& q : f.quads) add(q);
  std::set<std::pair<std::int32_t, std::int32_t>> rim;
  for (std::size_t k = 0; k < loop.nodes.size(); ++k) {
    const std::int32_t a = loop.nodes[k], b = loop.nodes[(k + 1) % loop.nodes.size()];
    rim.insert({std::min(a, b), std::max(a, b)});
    EXPECT_EQ((uses[{a, b}] + uses[{b, a}]), 1);
  }
  for (const auto& [e, n] : uses) {
    if (rim.count({std::min(e.first, e.second), std::max(e.first, e.second)})) continue;
    EXPECT_EQ(n, 1);
    EXPECT_EQ((uses[{e.second, e.first}]), 1) << "a crack or a fold at an inner edge";
  }
}

int crossings(const FeModel& m, const FillPatch& f) {
  const HoleSurface s(m);
  const PatchCheck pc = check_patch(s.surface, *s.bvh, f);
  return pc.self_intersections + pc.model_intersections;
}

}  // namespace

TEST(QuadDominant, ASquareHoleBecomesMostlyQuadsInTarget) {
  const FeModel m = test_meshes::plate_with_hole(12, 3, 9);
  const BoundaryLoop loop = quad_hole(detect_holes(m));
  FillPatch f = fill_front(m, loop);
  ASSERT_TRUE(f.status.ok()) << f.status.message;
  const std::size_t triangles = f.triangles.size();
  const int made = pair_into_quads(m, f);
  EXPECT_EQ(std::size_t(made), f.quads.size());
  EXPECT_EQ(f.triangles.size() + 2 * f.quads.size(), triangles) << "each quad is two of the triangles";
  EXPECT_GE(2.0 * double(f.quads.size()), 0.6 * double(triangles)) << "most of the patch in quads";
  EXPECT_NEAR(f.area, 36.0, 1e-9);
  for (const auto& q : f.quads) {
    std::array<glm::dvec3, 4> p;
    for (int k = 0; k < 4; ++k) p[std::size_t(k)] = patch_position(m, f, q[std::size_t(k)]);
    const ElementQuality e = quad_quality(p);
    EXPECT_GE(e.min_angle_deg, 40.0);
    EXPECT_LE(e.max_angle_deg, 140.0);
    EXPECT_GE(e.aspect, 0.5);
    EXPECT_LE(e.warping_deg, 15.0);
  }
  expect_closed_and_consistent(loop, f);
  EXPECT_EQ(crossings(m, f), 0);
  EXPECT_GE(f.in_target_share, 0.95);
}

TEST(QuadDominant, TheContinuedFeatureLineStaysAnEdge) {
  const FeModel m = test_meshes::folded_plate_with_hole(10);
  const BoundaryLoop loop = quad_hole(detect_holes(m));
  FillPatch f = fill_front(m, loop);
  ASSERT_TRUE(f.status.ok()) << f.status.message;
  ASSERT_EQ(f.feature_edges.size(), 4u);
  pair_into_quads(m, f);
  EXPECT_GT(f.quads.size(), 0u);
  std::set<std::pair<std::int32_t, std::int32_t>> edges;
  auto add = [&](const auto& c) {
    for (std::size_t k = 0; k < c.size(); ++k) edges.insert({std::min(c[k], c[(k + 1) % c.size()]), std::max(c[k], c[(k + 1) % c.size()])});
  };
  for (const auto& t : f.triangles) add(t);
  for (const auto& q : f.quads) add(q);
  for (const auto& e : f.feature_edges) EXPECT_TRUE(edges.count({std::min(e[0], e[1]), std::max(e[0], e[1])})) << "feature edge merged away";
  expect_closed_and_consistent(loop, f);
  EXPECT_NEAR(f.area, 24.0, 1e-9);
}

TEST(QuadDominant, FillHolesWritesQuadsThatCloseW1000) {
  FeModel m = io::read_fe_file(test::shared_data("fe/pynastran__W1000BOstat.dat")).model;
  std::vector<BoundaryLoop> holes;
  for (const auto& l : detect_holes(m).loops)
    if (l.kind == LoopClass::hole) holes.push_back(l);
  const FillResult r = fill_holes(m, holes, {.elements = PatchElements::quad_dominant});
  EXPECT_EQ(r.filled, 16);
  EXPECT_GT(r.quads, r.triangles) << "quad-dominant";
  EXPECT_GE(r.in_target_share, 0.95);
  const AppliedFill applied = apply_fill(m, r, holes, {.elements = PatchElements::quad_dominant});
  int quads = 0;
  for (std::int32_t s : applied.shells) quads += m.shell_corner_count(std::size_t(s)) == 4;
  EXPECT_EQ(quads, r.quads);
  EXPECT_EQ(count_crossing_shell_triangles(m, applied.shells), 0);
  EXPECT_EQ(detect_holes(m).hole_count, 2) << "the two refused openings only";
}
