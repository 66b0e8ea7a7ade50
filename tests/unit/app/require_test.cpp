// Derived data is requested, not pushed: require_*() computes once per revision of what it comes
// from, and again only when that moves (an edit of the model, a change of parts or profile).
#include <gtest/gtest.h>

#include "tessera/app/mesh_document.hpp"
#include "tessera/app/mesh_edits.hpp"
#include "tessera/app/picking/mesh_picking.hpp"
#include "tessera/app/workbench.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;

TEST(Require, RecomputesOnlyWhenTheRevisionMoves) {
  Workbench wb;
  auto& d = dynamic_cast<MeshDocument&>(wb.open(test::shared_data("fe/pynastran__W1000BOstat.dat")));
  const auto base = d.cache_counts();  // opening frames the view: the geometry may be built already
  for (int i = 0; i < 3; ++i) {
    (void)d.require_quality();
    (void)d.require_topology();
    (void)d.require_geometry();
    (void)d.require_bvh();
    (void)d.bounds();
  }
  auto c = d.cache_counts();
  EXPECT_EQ(c.quality, base.quality + 1);
  EXPECT_EQ(c.topology, base.topology + 1);
  EXPECT_EQ(c.geometry, std::max<std::size_t>(base.geometry, 1));
  EXPECT_EQ(c.bvh, base.bvh + 1);
  const auto geometry = c.geometry;

  // Hiding a part changes what is drawn, not the quality or topology of the model.
  d.set_parts({.hidden = {d.model().part(0).id}, .isolated = {}});
  (void)d.require_quality();
  (void)d.require_topology();
  (void)d.require_geometry();
  c = d.cache_counts();
  EXPECT_EQ(c.quality, base.quality + 1);
  EXPECT_EQ(c.topology, base.topology + 1);
  EXPECT_EQ(c.geometry, geometry + 1);

  // An edit (a new model revision) makes everything stale; each is rebuilt when next asked for.
  std::size_t quad = 0;
  while (d.model().shell_corner_count(quad) != 4) ++quad;
  const double warp_before = d.require_quality().quality.field[fe::Metric::warping][quad];
  const auto c0 = d.model().shell_corners(quad);
  move_nodes(wb.undo, d, {c0[0]}, {d.model().node_position(std::size_t(c0[0])) + glm::dvec3(0, 0, 3)}, "lift");
  c = d.cache_counts();
  EXPECT_EQ(c.quality, base.quality + 1);  // nothing recomputed until requested
  EXPECT_NE(d.require_quality().quality.field[fe::Metric::warping][quad], warp_before);
  (void)d.require_topology();
  (void)d.require_bvh();
  c = d.cache_counts();
  EXPECT_EQ(c.quality, base.quality + 2);
  EXPECT_EQ(c.topology, base.topology + 2);
  EXPECT_EQ(c.bvh, base.bvh + 2);
}

TEST(Require, PickingSeesTheEditWithoutBeingTold) {
  Workbench wb;
  auto& d = dynamic_cast<MeshDocument&>(wb.open(test::shared_data("fe/pynastran__W1000BOstat.dat")));
  const auto c = d.model().shell_corners(0);
  glm::dvec3 cen(0.0);
  for (int k = 0; k < d.model().shell_corner_count(0); ++k) cen += d.model().node_position(std::size_t(c[k]));
  cen /= double(d.model().shell_corner_count(0));
  ASSERT_TRUE(pick(d, cen + glm::dvec3(0, 0, 1e4), glm::dvec3(0, 0, -1)));
  // Move every node of the model far away: the ray through the old place now misses.
  std::vector<std::int32_t> nodes;
  std::vector<glm::dvec3> to;
  for (std::size_t n = 0; n < d.model().node_count(); ++n) {
    nodes.push_back(std::int32_t(n));
    to.push_back(d.model().node_position(n) + glm::dvec3(1e5, 0, 0));
  }
  move_nodes(wb.undo, d, nodes, to, "away");
  EXPECT_FALSE(pick(d, cen + glm::dvec3(0, 0, 1e4), glm::dvec3(0, 0, -1)));
  wb.undo.undo();
  EXPECT_TRUE(pick(d, cen + glm::dvec3(0, 0, 1e4), glm::dvec3(0, 0, -1)));
}
