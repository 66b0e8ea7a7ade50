// Welding coincident nodes before hole detection: a plate meshed as two parts with their own
// nodes along the seam has a loop round each part and a hole cut across the seam shows as two
// notches of those rims; welded, the seam is inner edges, one rim and one hole remain, and the
// written deck keeps every other card.
#include <gtest/gtest.h>

#include "tessera/fe/holes/holes.hpp"
#include "tessera/fe/holes/weld.hpp"

using namespace tessera;
using namespace tessera::fe;

namespace {

// Two 5 x 6 plates of unit quads side by side at x = 0..5 and 5..10, each with its own nodes
// (the seam nodes twice, `offset` apart in y), the cells 4..6 x 2..4 left out.
FeModel seamed_plate(double offset) {
  FeModel m;
  for (int p = 0; p < 2; ++p) {
    const int part = m.push_part({.id = p + 1, .name = "half"});
    const int base = int(m.node_count());
    for (int j = 0; j <= 6; ++j)
      for (int i = 0; i <= 5; ++i) m.push_node(p * 1000 + j * 6 + i + 1, {5.0 * p + i, j + (p && i == 0 ? offset : 0.0), 0.0});
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 5; ++i) {
        const int gi = 5 * p + i;
        if (gi >= 4 && gi < 6 && j >= 2 && j < 4) continue;
        const int a = base + j * 6 + i;
        m.push_shell(p * 1000 + j * 5 + i + 1, part, {a, a + 1, a + 7, a + 6}, "CQUAD4");
      }
  }
  m.finish_read(nullptr);
  return m;
}

}  // namespace

TEST(Weld, TheSeamOfTwoPartsClosesAndTheHoleAcrossItAppears) {
  FeModel m = seamed_plate(0.0);
  const HoleResult before = detect_holes(m);
  EXPECT_EQ(before.hole_count, 0);
  EXPECT_EQ(before.loops.size(), 2u);  // each half's rim, the notch in it
  WeldResult w = find_welds(m, {.tolerance = 1e-6});
  ASSERT_TRUE(w.status.ok());
  EXPECT_EQ(w.merged.size(), 7u);  // the seam's 7 nodes of the second part
  for (const auto& [node, kept] : w.merged) EXPECT_LT(kept, node);
  apply_weld(m, w);
  EXPECT_EQ(w.shells_kept, 0);
  EXPECT_GT(w.shells_changed, 0);
  const HoleResult after = detect_holes(m);
  EXPECT_EQ(after.hole_count, 1);
  EXPECT_EQ(after.outer_boundary_count, 1);
  for (std::size_t s = 0; s < m.shell_count(); ++s)
    if (m.shell_modified(s)) {
      EXPECT_GE(m.shell_id(s), 1000);  // only the second part's seam elements changed
    }
}

TEST(Weld, NodesFartherThanTheToleranceStayApart) {
  const FeModel m = seamed_plate(1e-3);
  EXPECT_TRUE(find_welds(m, {.tolerance = 1e-4}).merged.empty());
  EXPECT_EQ(find_welds(m, {.tolerance = 2e-3}).merged.size(), 7u);
  EXPECT_TRUE(find_welds(m, {.tolerance = 0}).merged.empty());
}

TEST(Weld, AnElementShorterThanTheToleranceIsKeptNotCollapsed) {
  FeModel m;
  const int part = m.push_part({.id = 1});
  m.push_node(1, {0, 0, 0});
  m.push_node(2, {1e-5, 0, 0});
  m.push_node(3, {0, 1, 0});
  m.push_shell(1, part, {0, 1, 2, -1}, "CTRIA3");
  m.finish_read(nullptr);
  WeldResult w = find_welds(m, {.tolerance = 1e-4});
  ASSERT_EQ(w.merged.size(), 1u);
  apply_weld(m, w);
  EXPECT_EQ(w.shells_kept, 1);
  EXPECT_EQ(m.shell_corners(0)[1], 1);
}
