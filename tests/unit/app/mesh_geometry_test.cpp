// fe::extract_geometry on a tiny procedural mesh (PMP style): two unit quads in z = 0 sharing an
// edge, one triangle of another part standing up. Counts, unique edges, normals and the part
// filter are checked against what the mesh is by construction.
#include <gtest/gtest.h>

#include "tessera/fe/mesh/geometry.hpp"

using namespace tessera;

namespace {

fe::FeModel strip() {
  fe::FeModel m;
  m.add_part({.id = 10});
  m.add_part({.id = 20});
  for (glm::dvec3 p : {glm::dvec3(0, 0, 0), {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}, {2, 0, 1}}) m.add_node(p);
  m.add_shell({.corners = {0, 1, 4, 3}, .part = 0});
  m.add_shell({.corners = {1, 2, 5, 4}, .part = 0});
  m.add_shell({.corners = {2, 5, 6, -1}, .part = 1});
  return m;
}

}  // namespace

TEST(MeshGeometry, TriangulatesShownShellsAndListsEachEdgeOnce) {
  const fe::FeModel m = strip();
  const fe::MeshGeometry g = fe::extract_geometry(m, {.origin = {1, 0, 0}});
  ASSERT_TRUE(g.status.ok());
  EXPECT_EQ(g.triangles.size(), 3u * 5u);  // 2 + 2 + 1
  EXPECT_EQ(g.triangle_shells, (std::vector<std::int32_t>{0, 0, 1, 1, 2}));
  EXPECT_EQ(g.edges.size(), 7u + 2u);  // 7 quad edges (one shared) + the triangle's 2 new ones
  EXPECT_TRUE(g.has_edge(4, 1));        // the shared edge, either order
  EXPECT_FALSE(g.has_edge(0, 4));       // the quad diagonal is not an element edge
  EXPECT_EQ(g.positions[0], glm::vec3(-1, 0, 0));  // relative to the origin
  for (int n : {0, 3}) EXPECT_NEAR(glm::length(g.normals[std::size_t(n)] - glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::length(g.normals[2]), 1.0f, 1e-6f);
}

TEST(MeshGeometry, HiddenPartsAreLeftOut) {
  const fe::FeModel m = strip();
  const auto shown = fe::shown_shells(m, std::vector<std::int64_t>{20}, {});
  EXPECT_EQ(shown, (std::vector<std::uint8_t>{1, 1, 0}));
  const auto g = fe::extract_geometry(m, {.shown_shells = shown});
  EXPECT_EQ(g.triangles.size(), 12u);
  EXPECT_EQ(g.edges.size(), 7u);
  EXPECT_FALSE(g.has_edge(5, 6));
  EXPECT_EQ(g.normals[6], glm::vec3(0, 0, 1));  // a node of no shown shell
  const auto isolated = fe::shown_shells(m, {}, std::vector<std::int64_t>{20});
  EXPECT_EQ(isolated, (std::vector<std::uint8_t>{0, 0, 1}));
}
