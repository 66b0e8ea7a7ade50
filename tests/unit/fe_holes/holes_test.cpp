// Hole detection and classification (fe/holes): procedural meshes with known holes and outer
// boundaries, and the loop counts of the shared decks pinned (docs/holes.md lists each loop).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <set>

#include "tessera/fe/holes/holes.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::fe;

namespace {

// nx x ny unit quads on the surface `at(i, j)`, without the cells in `skip` ((i, j) pairs).
// wrap_i closes the grid around in i (a tube).
FeModel grid(int nx, int ny, std::function<glm::dvec3(int, int)> at, std::set<std::pair<int, int>> skip = {}, bool wrap_i = false) {
  FeModel m;
  const int part = m.push_part({.id = 1, .name = "grid"});
  const int cols = wrap_i ? nx : nx + 1;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i < cols; ++i) m.push_node(j * cols + i + 1, at(i, j));
  auto id = [&](int i, int j) { return std::int32_t(j * cols + (wrap_i ? i % nx : i)); };
  int sid = 1;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      if (!skip.count({i, j})) m.push_shell(sid++, part, {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)}, "CQUAD4");
  m.finish_read(nullptr);
  return m;
}

FeModel plate(std::set<std::pair<int, int>> holes) {
  return grid(12, 10, [](int i, int j) { return glm::dvec3(i, j, 0); }, std::move(holes));
}

int count(const HoleResult& r, LoopClass c) {
  int n = 0;
  for (const auto& l : r.loops) n += l.kind == c;
  return n;
}

HoleResult deck(const char* name) {
  const FeModel m = io::read_fe_file(test::shared_data(std::string("fe/") + name)).model;
  HoleResult r = detect_holes(m);
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  return r;
}

}  // namespace

TEST(Holes, APlateWithThreeCutOutsHasThreeHolesAndOneRim) {
  const HoleResult r = detect_holes(plate({{2, 2}, {6, 5}, {9, 7}}));
  ASSERT_TRUE(r.status.ok());
  ASSERT_EQ(r.loops.size(), 4u);
  EXPECT_EQ(r.hole_count, 3);
  EXPECT_EQ(r.outer_boundary_count, 1);
  for (const auto& l : r.loops) {
    EXPECT_TRUE(l.closed);
    EXPECT_TRUE(l.flat);
    EXPECT_NEAR(std::abs(l.normal.z), 1.0, 1e-12);
    if (l.kind == LoopClass::hole) {
      EXPECT_NEAR(l.perimeter, 4.0, 1e-12);
      EXPECT_NEAR(l.diameter, std::sqrt(2.0), 1e-12);
      EXPECT_NEAR(l.area, 1.0, 1e-12);
      EXPECT_NEAR(l.outward, 1.0, 1e-12);  // every element along a cut-out lies outside it
    } else {
      EXPECT_NEAR(l.perimeter, 44.0, 1e-12);
      EXPECT_NEAR(l.area, 120.0, 1e-9);
      EXPECT_NEAR(l.outward, -1.0, 1e-12);
    }
  }
}

TEST(Holes, ATubeOpenAtBothEndsHasTwoOuterBoundariesAndNoHole) {
  constexpr int n = 24;
  const double r0 = 4.0;
  const FeModel tube = grid(n, 8, [&](int i, int j) {
    const double a = 2 * M_PI * i / n;
    return glm::dvec3(r0 * std::cos(a), r0 * std::sin(a), j);
  }, {}, true);
  const HoleResult r = detect_holes(tube);
  ASSERT_TRUE(r.status.ok());
  ASSERT_EQ(r.loops.size(), 2u);
  EXPECT_EQ(r.hole_count, 0);
  EXPECT_EQ(r.outer_boundary_count, 2);
  for (const auto& l : r.loops) EXPECT_NEAR(l.outward, 0.0, 1e-9) << l.reason;  // the tube runs across its ends
}

TEST(Holes, AnOpeningInAClosedBoxIsAHole) {
  // A box of 6 faces of 4 x 4 quads sharing their edge nodes, one cell of the top left out.
  FeModel m;
  const int part = m.push_part({.id = 1, .name = "box"});
  std::map<std::array<int, 3>, std::int32_t> nodes;
  auto node = [&](int x, int y, int z) {
    auto [it, fresh] = nodes.try_emplace({x, y, z}, 0);
    if (fresh) it->second = m.push_node(std::int64_t(nodes.size()), glm::dvec3(x, y, z));
    return it->second;
  };
  int sid = 1;
  for (int axis = 0; axis < 3; ++axis)
    for (int side : {0, 4})
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) {
          if (axis == 2 && side == 4 && a == 1 && b == 2) continue;  // the opening
          auto p = [&](int u, int v) {
            std::array<int, 3> q{};
            q[std::size_t(axis)] = side, q[std::size_t((axis + 1) % 3)] = u, q[std::size_t((axis + 2) % 3)] = v;
            return node(q[0], q[1], q[2]);
          };
          m.push_shell(sid++, part, {p(a, b), p(a + 1, b), p(a + 1, b + 1), p(a, b + 1)}, "CQUAD4");
        }
  m.finish_read(nullptr);
  const HoleResult r = detect_holes(m);
  ASSERT_TRUE(r.status.ok());
  ASSERT_EQ(r.loops.size(), 1u);
  EXPECT_EQ(r.loops[0].kind, LoopClass::hole) << r.loops[0].reason;
  EXPECT_NEAR(r.loops[0].perimeter, 4.0, 1e-12);
}

TEST(Holes, FiltersBySizeRegionAndPerimeter) {
  const FeModel m = plate({{2, 2}, {9, 7}});
  HoleParams p;
  p.cell_size = 2.0;  // the cut-outs are sqrt 2 across
  HoleResult r = detect_holes(m, p);
  EXPECT_EQ(count(r, LoopClass::too_small), 2);
  EXPECT_EQ(r.hole_count, 0);
  EXPECT_EQ(r.ignored_count, 2);
  p = {};
  p.max_perimeter = 3.0;
  r = detect_holes(m, p);
  EXPECT_EQ(count(r, LoopClass::too_large), 2);
  p = {};
  p.region = std::array<double, 6>{0, 0, -1, 5, 5, 1};  // around the first cut-out only
  r = detect_holes(m, p);
  EXPECT_EQ(r.hole_count, 1);
  EXPECT_EQ(count(r, LoopClass::outside_region), 1);
  EXPECT_EQ(r.outer_boundary_count, 1);  // the rim is never filtered
}

TEST(Holes, CutOutsTouchingAtANodeAreReportedWithoutCrashing) {
  // Two cells meeting at one corner: a pinch node with four boundary edges.
  const HoleResult r = detect_holes(plate({{3, 3}, {4, 4}}));
  ASSERT_TRUE(r.status.ok());
  EXPECT_EQ(r.outer_boundary_count, 1);
  int hole_edges = 0;
  for (const auto& l : r.loops)
    if (l.kind != LoopClass::outer_boundary) hole_edges += int(l.closed ? l.nodes.size() : l.nodes.size() - 1);
  EXPECT_EQ(hole_edges, 8);  // every boundary edge of the two cut-outs is in some walk
  for (const auto& l : r.loops) EXPECT_TRUE(std::isfinite(l.outward) && std::isfinite(l.area)) << l.reason;
}

TEST(Holes, DegenerateLoopsGiveFiniteFigures) {
  // A strip one cell wide: its loop runs out and back, its vector area is nearly that of the strip.
  const FeModel strip = grid(8, 1, [](int i, int j) { return glm::dvec3(i, j, 0); });
  const HoleResult r = detect_holes(strip);
  ASSERT_TRUE(r.status.ok());
  ASSERT_EQ(r.loops.size(), 1u);
  EXPECT_EQ(r.loops[0].kind, LoopClass::outer_boundary);
  EXPECT_TRUE(std::isfinite(r.loops[0].normal.z));
}

// The decks: no false holes where every loop is an outer boundary, the shark's 4, and the counts
// of the multi-part decks that docs/holes.md lists loop by loop.
TEST(HolesDecks, CountsOnTheSharedDecks) {
  struct Want {
    const char* deck;
    int holes, outer, open_chains;
  };
  for (const Want& w : {Want{"pynastran__a101x.dat", 0, 1, 0}, Want{"pydyna__beer_can_mesh.k", 0, 3, 0},
                        Want{"cgal__mech-holes-shark.off", 4, 0, 0}, Want{"pynastran__wingbox_stitched_together-000.bdf", 0, 10, 12},
                        Want{"pynastran__ISat_Dploy_Sm.dat", 23, 19, 51}, Want{"pynastran__W1000BOstat.dat", 18, 9, 17}}) {
    const HoleResult r = deck(w.deck);
    EXPECT_EQ(r.hole_count, w.holes) << w.deck;
    EXPECT_EQ(r.outer_boundary_count, w.outer) << w.deck;
    EXPECT_EQ(r.open_chain_count, w.open_chains) << w.deck;
  }
}

// The same deck as a triangle soup (every quad split, parts gone; STL also welds the 160
// coincident nodes W1000 carries): still 18 holes and 9 outer boundaries, no hole invented at a
// part border or a T-joint.
TEST(HolesDecks, ATriangleSoupOfAMultiPartDeckInventsNoHoles) {
  const FeModel m = io::read_fe_file(test::shared_data("fe/pynastran__W1000BOstat.dat")).model;
  for (const char* ext : {".stl", ".off"}) {
    const auto soup = test::out_dir("holes") / (std::string("w1000") + ext);
    io::write_fe_model(m, soup);
    const FeModel t = io::read_fe_file(soup).model;
    const HoleResult r = detect_holes(t);
    ASSERT_TRUE(r.status.ok()) << ext;
    EXPECT_EQ(r.hole_count, 18) << ext;
    EXPECT_EQ(r.outer_boundary_count, 9) << ext;
  }
}

// topology.hpp: a walk never passes a node twice (a pinch node ends one walk and starts another).
TEST(HolesDecks, NoLoopPassesANodeTwice) {
  for (const char* deck : {"pynastran__a101x.dat", "pydyna__beer_can_mesh.k", "cgal__mech-holes-shark.off",
                           "pynastran__wingbox_stitched_together-000.bdf", "pynastran__ISat_Dploy_Sm.dat", "pynastran__W1000BOstat.dat"}) {
    const FeModel m = io::read_fe_file(test::shared_data(std::string("fe/") + deck)).model;
    const HoleResult h = detect_holes(m);
    for (std::size_t l = 0; l < h.loops.size(); ++l) {
      std::vector<std::int32_t> n = h.loops[l].nodes;
      std::sort(n.begin(), n.end());
      EXPECT_EQ(std::adjacent_find(n.begin(), n.end()), n.end()) << deck << " loop " << l + 1 << " (" << to_string(h.loops[l].kind) << ")";
    }
  }
}
