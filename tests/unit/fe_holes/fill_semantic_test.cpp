// A semantic hole across two independently meshed parts (thesis §2.4.3 + §2.4.4): two plates a
// gap apart, each with a notch at the edge facing the other, so that together the notches make
// one opening no topological loop bounds. Four picks at its corners give the loop (along both
// notches' boundary edges and across the gap twice); the front fills it flat, without crossing
// either plate, from nodes of both parts.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "tessera/fe/holes/fill_front.hpp"
#include "tessera/fe/holes/patch_check.hpp"
#include "tessera/fe/holes/semantic_hole.hpp"

using namespace tessera;
using namespace tessera::fe;

namespace {

// Plate of unit quads [x0, x0 + 10] x [0, 10] in z = 0, part `pid`, without the cells whose
// lower-left corner (i, j) satisfies `cut`.
template <class Cut>
void add_plate(FeModel& m, double x0, std::int64_t pid, std::int64_t first_id, Cut cut) {
  const int part = m.push_part({.id = pid, .name = "plate " + std::to_string(pid)});
  const int base = int(m.node_count());
  for (int j = 0; j <= 10; ++j)
    for (int i = 0; i <= 10; ++i) m.push_node(first_id + j * 11 + i, {x0 + i, double(j), 0.0});
  std::int64_t id = first_id;
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) {
      if (cut(i, j)) continue;
      const int a = base + j * 11 + i;
      m.push_shell(id++, part, {a, a + 1, a + 12, a + 11}, "CQUAD4");
    }
}

}  // namespace

TEST(FillSemantic, AnOpeningAcrossTwoPlatesMeshedApartFillsFromBothParts) {
  FeModel m;
  add_plate(m, 0.0, 1, 1, [](int i, int j) { return i >= 7 && j >= 4 && j < 7; });    // notch x 7..10, y 4..7
  add_plate(m, 10.1, 2, 1001, [](int i, int j) { return i < 3 && j >= 4 && j < 7; });  // notch x 10.1..13.1
  m.finish_read(nullptr);
  ASSERT_EQ(detect_holes(m).hole_count, 0) << "the notches are parts of the plates' rims";
  const std::vector<std::int32_t> picks{m.find_node(1 + 4 * 11 + 7), m.find_node(1001 + 4 * 11 + 3), m.find_node(1001 + 7 * 11 + 3),
                                        m.find_node(1 + 7 * 11 + 7)};
  const SemanticHoleResult s = semantic_hole(m, picks);
  ASSERT_TRUE(s.status.ok()) << s.status.message;
  EXPECT_EQ(s.gap_edges.size(), 2u);
  EXPECT_NEAR(s.loop.area, 6.1 * 3.0, 1e-9);
  const FillPatch f = fill_front(m, s.loop);
  ASSERT_TRUE(f.status.ok()) << f.status.message;
  EXPECT_NEAR(f.area, 6.1 * 3.0, 1e-9);  // flat, nothing overlapping: the opening's area
  std::set<std::int32_t> parts;
  for (const auto& t : f.triangles)
    for (std::int32_t v : t)
      if (v < f.first_new_node) parts.insert(m.node_id(std::size_t(v)) > 1000 ? 2 : 1);
  EXPECT_EQ(parts.size(), 2u) << "the patch joins nodes of both plates";
  // Every loop edge, gap edges included, once in the patch.
  std::map<std::pair<std::int32_t, std::int32_t>, int> uses;
  for (const auto& t : f.triangles)
    for (int k = 0; k < 3; ++k) ++uses[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}];
  for (std::size_t k = 0; k < s.loop.nodes.size(); ++k) {
    const std::int32_t a = s.loop.nodes[k], b = s.loop.nodes[(k + 1) % s.loop.nodes.size()];
    const int n = uses[std::pair{std::min(a, b), std::max(a, b)}];
    EXPECT_EQ(n, 1);
  }
  const HoleSurface surface(m);
  const PatchCheck pc = check_patch(surface.surface, *surface.bvh, f);
  EXPECT_EQ(pc.self_intersections + pc.model_intersections, 0);
  EXPECT_GE(f.in_target_share, 0.9);
}

TEST(FillSemantic, UnorderedPicksAreOrderedRoundTheirCentre) {
  FeModel m;
  add_plate(m, 0.0, 1, 1, [](int, int) { return false; });
  m.finish_read(nullptr);
  auto id = [&](int i, int j) { return m.find_node(1 + j * 11 + i); };
  // The corners of a rectangle, given sorted by index (as a selection set holds them).
  const std::vector<std::int32_t> picks{id(2, 2), id(8, 2), id(2, 7), id(8, 7), id(8, 7)};
  const std::vector<std::int32_t> ordered = order_picks_round(m, picks);
  ASSERT_EQ(ordered.size(), 4u);
  // Consecutive picks are neighbours on the rectangle: they share an x or a y.
  for (std::size_t k = 0; k < 4; ++k) {
    const glm::dvec3 a = m.node_position(std::size_t(ordered[k])), b = m.node_position(std::size_t(ordered[(k + 1) % 4]));
    EXPECT_TRUE(a.x == b.x || a.y == b.y) << k;
  }
  const SemanticHoleResult s = semantic_hole(m, ordered);
  ASSERT_TRUE(s.status.ok()) << s.status.message;
  EXPECT_NEAR(s.loop.perimeter, 22.0, 1e-9);
}
