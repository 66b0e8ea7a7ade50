// Minimal-surface fill (fe/holes/fill_minimal): n - 2 triangles on the loop's own nodes; on a flat
// loop their area is the polygon's (Newell) area, which no overlapping or folded patch has; every
// loop edge is used once by the patch, against the element beside it; bad loops are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "tessera/fe/holes/fill_minimal.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "hole_meshes.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::fe;

namespace {

// Directed edges of the model's shells.
std::set<std::pair<std::int32_t, std::int32_t>> shell_edges(const FeModel& m) {
  std::set<std::pair<std::int32_t, std::int32_t>> e;
  for (std::size_t s = 0; s < m.shell_count(); ++s) {
    const auto c = m.shell_corners(s);
    const int n = m.shell_corner_count(s);
    for (int k = 0; k < n; ++k) e.insert({c[k], c[(k + 1) % n]});
  }
  return e;
}

// The patch closes the loop: each loop edge once in the patch. With `against_all`, each runs
// against its shell's (a consistently oriented neighbourhood); FE decks need not be, so
// otherwise most edges do.
void expect_closes(const FeModel& m, const BoundaryLoop& loop, const FillPatch& f, bool against_all) {
  const auto shells = shell_edges(m);
  std::map<std::pair<std::int32_t, std::int32_t>, int> uses;
  int runs_against = 0, runs_with = 0;
  for (const auto& t : f.triangles)
    for (int k = 0; k < 3; ++k) ++uses[{t[k], t[(k + 1) % 3]}];
  for (std::size_t k = 0; k < loop.nodes.size(); ++k) {
    const std::int32_t a = loop.nodes[k], b = loop.nodes[(k + 1) % loop.nodes.size()];
    const bool shell_ab = shells.count({a, b}) > 0;
    const std::pair<std::int32_t, std::int32_t> against = shell_ab ? std::pair{b, a} : std::pair{a, b};
    const int both = uses[std::pair{a, b}] + uses[std::pair{b, a}];
    EXPECT_EQ(both, 1) << "loop edge " << a << "-" << b;
    if (against_all) {
      EXPECT_EQ(uses[against], 1) << "loop edge " << a << "-" << b << " runs with its shell";
    }
    (uses[against] == 1 ? runs_against : runs_with)++;
  }
  EXPECT_GE(runs_against, runs_with) << "the patch follows the orientation of most elements around the hole";
}

using test_meshes::ring;

}  // namespace

TEST(FillMinimal, AHundredEdgeHoleFillsFlatWithoutOverlap) {
  const FeModel m = ring(100);
  const HoleResult h = detect_holes(m);
  ASSERT_EQ(h.hole_count, 1);
  const BoundaryLoop& loop = *std::find_if(h.loops.begin(), h.loops.end(), [](const auto& l) { return l.kind == LoopClass::hole; });
  const FillPatch f = fill_minimal(m, loop);
  ASSERT_TRUE(f.status.ok()) << f.status.message;
  EXPECT_EQ(f.triangles.size(), 98u);
  EXPECT_NEAR(f.area, loop.area, 1e-9 * loop.area);  // = the 100-gon's area: nothing overlaps
  EXPECT_NEAR(loop.area, 50 * std::sin(2 * M_PI / 100), 1e-12);
  EXPECT_GT(f.min_angle_deg, 0.5);
  expect_closes(m, loop, f, true);
}

TEST(FillMinimal, TheLighteningHolesOfW1000) {
  const FeModel m = io::read_fe_file(test::shared_data("fe/pynastran__W1000BOstat.dat")).model;
  const HoleResult h = detect_holes(m);
  int filled = 0;
  for (const auto& loop : h.loops) {
    if (loop.kind != LoopClass::hole) continue;
    const FillPatch f = fill_minimal(m, loop);
    ASSERT_TRUE(f.status.ok()) << f.status.message;
    EXPECT_EQ(f.triangles.size(), loop.nodes.size() - 2);
    if (loop.flatness < 1e-6) {
      EXPECT_NEAR(f.area, loop.area, 1e-6 * loop.area) << "from node " << m.node_id(std::size_t(loop.nodes[0]));
    }
    expect_closes(m, loop, f, false);
    ++filled;
  }
  EXPECT_EQ(filled, 18);
}

TEST(FillMinimal, RefusesOpenChainsLongLoopsAndFigureEights) {
  const FeModel m = ring(12);
  BoundaryLoop loop = detect_holes(m).loops.front();
  BoundaryLoop open = loop;
  open.closed = false;
  EXPECT_EQ(fill_minimal(m, open).status.code, StatusCode::invalid_input);
  EXPECT_EQ(fill_minimal(m, loop, {.edge_weight = 0.1, .max_nodes = 5}).status.code, StatusCode::invalid_input);
  BoundaryLoop eight = loop;
  eight.nodes.push_back(eight.nodes.front());
  const FillPatch f = fill_minimal(m, eight);
  EXPECT_EQ(f.status.code, StatusCode::invalid_input);
  EXPECT_NE(f.status.message.find("twice"), std::string::npos) << f.status.message;
  EXPECT_TRUE(f.triangles.empty());
}
