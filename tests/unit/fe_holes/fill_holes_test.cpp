// fill_holes + apply_fill on procedural meshes with known holes: a plate with n round holes ends
// with none (every loop a hole: no boundary loop but the plate's rim remains), a tube open at
// both ends has two outer boundaries and nothing to fill, the new shells go to one new part or
// to the part beside each hole, and cancelling changes nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "tessera/fe/holes/fill_holes.hpp"
#include "tessera/fe/holes/hole_surface.hpp"
#include "tessera/fe/holes/patch_check.hpp"

using namespace tessera;
using namespace tessera::fe;

namespace {

// A plate [0, 10n] x [0, 10] of triangles (a fan-free structured mesh on a polar-ish grid is
// more than needed: a grid of unit quads with the quads inside circles of radius 2.6 about
// (5 + 10k, 5) left out, so each hole's rim is a staircase loop).
FeModel plate_with_round_holes(int n) {
  FeModel m;
  const int part = m.push_part({.id = 7, .name = "plate", .property = "PSHELL", .thickness = 1.5});
  const int nx = 10 * n, ny = 10;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.push_node(j * (nx + 1) + i + 1, {double(i), double(j), 0.0});
  int id = 1;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double cx = 10.0 * (i / 10) + 5, dx = i + 0.5 - cx, dy = j + 0.5 - 5;
      if (dx * dx + dy * dy < 2.6 * 2.6) continue;
      const int a = j * (nx + 1) + i;
      m.push_shell(id++, part, {a, a + 1, a + nx + 2, a + nx + 1}, "CQUAD4");
    }
  m.finish_read(nullptr);
  return m;
}

// A tube of radius 5, length 20, 24 x 10 quads, open at both ends.
FeModel open_tube() {
  FeModel m;
  const int part = m.push_part({.id = 1, .name = "tube"});
  const int na = 24, nz = 10;
  for (int k = 0; k <= nz; ++k)
    for (int i = 0; i < na; ++i) {
      const double a = 2 * M_PI * i / na;
      m.push_node(k * na + i + 1, {5 * std::cos(a), 5 * std::sin(a), 2.0 * k});
    }
  int id = 1;
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < na; ++i) m.push_shell(id++, part, {k * na + i, k * na + (i + 1) % na, (k + 1) * na + (i + 1) % na, (k + 1) * na + i}, "CQUAD4");
  m.finish_read(nullptr);
  return m;
}

std::vector<BoundaryLoop> holes_of(const HoleResult& h) {
  std::vector<BoundaryLoop> out;
  for (const auto& l : h.loops)
    if (l.kind == LoopClass::hole) out.push_back(l);
  return out;
}

}  // namespace

TEST(FillHoles, APlateWithFiveRoundHolesEndsWithNone) {
  FeModel m = plate_with_round_holes(5);
  const HoleResult before = detect_holes(m);
  ASSERT_EQ(before.hole_count, 5);
  EXPECT_EQ(before.outer_boundary_count, 1);
  const auto holes = holes_of(before);
  const FillResult r = fill_holes(m, holes);
  ASSERT_TRUE(r.status.ok());
  EXPECT_EQ(r.filled, 5);
  EXPECT_GE(r.in_target_share, 0.9);  // staircase rims: right-angled corners every few edges
  const std::size_t shells = m.shell_count(), parts = m.part_count();
  const AppliedFill a = apply_fill(m, r, holes);
  EXPECT_EQ(m.shell_count(), shells + std::size_t(r.triangles));
  ASSERT_EQ(m.part_count(), parts + 1);
  EXPECT_EQ(m.part(std::size_t(a.part)).thickness, 1.5);  // the property of the part beside the holes
  for (std::int32_t s : a.shells) EXPECT_EQ(m.shell_part(std::size_t(s)), a.part);
  const HoleResult after = detect_holes(m);
  EXPECT_EQ(after.hole_count, 0);
  EXPECT_EQ(after.outer_boundary_count, 1);  // the plate's rim
  // Nothing crosses: the new shells against the whole filled plate.
  const HoleSurface s(m);
  std::vector<std::uint32_t> which;
  std::uint32_t t = 0;
  for (std::size_t e = 0; e < m.shell_count(); ++e) {
    const int n = m.shell_corner_count(e) == 4 ? 2 : 1;
    if (m.shell_origin(e) < 0)
      for (int k = 0; k < n; ++k) which.push_back(t + std::uint32_t(k));
    t += std::uint32_t(n);
  }
  EXPECT_EQ(which.size(), std::size_t(r.triangles));
  EXPECT_EQ(count_crossing_triangles(s.surface, *s.bvh, which), 0);
}

TEST(FillHoles, ConnectedPatchesGoToThePartBesideTheHole) {
  FeModel m = plate_with_round_holes(2);
  const auto holes = holes_of(detect_holes(m));
  FillParams p;
  p.placement = PatchPlacement::connected;
  const FillResult r = fill_holes(m, holes, p);
  const std::size_t parts = m.part_count();
  const AppliedFill a = apply_fill(m, r, holes, p);
  EXPECT_EQ(a.part, -1);
  EXPECT_EQ(m.part_count(), parts);
  for (std::int32_t s : a.shells) EXPECT_EQ(m.shell_part(std::size_t(s)), 0);
}

TEST(FillHoles, ATubeOpenAtBothEndsHasNothingToFill) {
  FeModel m = open_tube();
  const HoleResult h = detect_holes(m);
  EXPECT_EQ(h.outer_boundary_count, 2);
  EXPECT_EQ(h.hole_count, 0);
  const auto holes = holes_of(h);
  const FillResult r = fill_holes(m, holes);
  EXPECT_EQ(r.filled, 0);
  const AppliedFill a = apply_fill(m, r, holes);
  EXPECT_TRUE(a.shells.empty());
  EXPECT_EQ(a.part, -1);
  // Asked for explicitly, the ends fill like any loop.
  std::vector<BoundaryLoop> ends;
  for (const auto& l : h.loops) ends.push_back(l);
  const FillResult forced = fill_holes(m, ends);
  EXPECT_EQ(forced.filled, 2);
}

TEST(FillHoles, CancelLeavesTheModelUnchanged) {
  FeModel m = plate_with_round_holes(3);
  const auto holes = holes_of(detect_holes(m));
  Progress cancel;
  cancel.cancel();
  const std::size_t shells = m.shell_count(), nodes = m.node_count();
  const FillResult r = fill_holes(m, holes, {}, {}, {}, cancel);
  EXPECT_EQ(r.status.code, StatusCode::cancelled);
  EXPECT_EQ(m.shell_count(), shells);
  EXPECT_EQ(m.node_count(), nodes);
}

TEST(FillHoles, MinimalMethodAddsNoNode) {
  const FeModel m = plate_with_round_holes(2);
  const auto holes = holes_of(detect_holes(m));
  FillParams p;
  p.method = FillMethod::minimal;
  const FillResult r = fill_holes(m, holes, p);
  EXPECT_EQ(r.filled, 2);
  EXPECT_EQ(r.new_nodes, 0);
  for (const auto& h : r.holes) EXPECT_STREQ(h.patch.method, "minimal");
}
