// Parts with T-joints (fe/remesh/sheets): split into sheets at the edges of three or more
// elements, each sheet remeshed alone with the T-joint line kept, the sheets joined again along it
// without hanging nodes; quads folded along a feature line on their diagonal split in two, and
// quads with a straight corner split into two triangles from it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "tessera/fe/remesh/quad_adjust.hpp"
#include "tessera/fe/remesh/remesh.hpp"
#include "tessera/fe/remesh/sheets.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "fe_test_meshes.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::fe;

namespace {

// A wall of 8 x 6 unit quads in z = 0 and a bracket of 4 x 3 standing on it along y = 3
// (x in [2, 6], z in [0, 3]), sharing the wall's nodes on that line; turned by `turn` radians
// about z and shifted off the voxel grid.
FeModel wall_with_bracket(double turn) {
  FeModel m;
  const int part = m.push_part({.id = 7, .name = "wall+bracket"});
  const double c = std::cos(turn), s = std::sin(turn);
  test::LatticeNodes node(m, [c, s](int x, int y, int z) { return glm::dvec3(0.13 + c * x - s * y, 0.29 + s * x + c * y, 0.31 + z); });
  int id = 1;
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 8; ++i) m.push_shell(id++, part, {node(i, j, 0), node(i + 1, j, 0), node(i + 1, j + 1, 0), node(i, j + 1, 0)}, "CQUAD4");
  for (int k = 0; k < 3; ++k)
    for (int i = 2; i < 6; ++i) m.push_shell(id++, part, {node(i, 3, k), node(i + 1, 3, k), node(i + 1, 3, k + 1), node(i, 3, k + 1)}, "CQUAD4");
  m.finish_read(nullptr);
  return m;
}

std::map<std::pair<std::int32_t, std::int32_t>, int> edge_uses_of(const QuadMesh& mesh) {
  std::map<std::pair<std::int32_t, std::int32_t>, int> uses;
  for (const auto& f : mesh.faces) {
    const int n = f[3] < 0 ? 3 : 4;
    for (int k = 0; k < n; ++k) ++uses[{std::min(f[k], f[(k + 1) % n]), std::max(f[k], f[(k + 1) % n])}];
  }
  return uses;
}

double distance_to_segment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const double t = std::clamp(glm::dot(p - a, b - a) / glm::dot(b - a, b - a), 0.0, 1.0);
  return glm::length(a + t * (b - a) - p);
}

}  // namespace

TEST(Sheets, ATJointSplitsIntoTheWallAndTheBracket) {
  const FeModel m = wall_with_bracket(0);
  const SheetSplit split = split_sheets(m, std::vector<std::int32_t>{});
  EXPECT_TRUE(split.sheets.empty()) << "no shells, no sheets";
  std::vector<std::int32_t> all(m.shell_count());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = std::int32_t(i);
  const SheetSplit s = split_sheets(m, all);
  ASSERT_EQ(s.sheets.size(), 2u);
  EXPECT_EQ(s.sheets[0].size(), 48u) << "the wall runs on through the line";
  EXPECT_EQ(s.sheets[1].size(), 12u) << "the bracket ends on it";
  EXPECT_EQ(s.t_joint_lines.size(), 4u);
}

TEST(Sheets, AnXJointPairsTheStraightElements) {
  // Two 4 x 4 plates crossing along x = 2 (one in z = 0, one in y = 2): each stays one sheet.
  FeModel m;
  const int part = m.push_part({.id = 1, .name = "X"});
  test::LatticeNodes node(m, [](int x, int y, int z) { return glm::dvec3(x, y, z); });
  int id = 1;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      m.push_shell(id++, part, {node(i, j, 0), node(i + 1, j, 0), node(i + 1, j + 1, 0), node(i, j + 1, 0)}, "CQUAD4");
      m.push_shell(id++, part, {node(i, 2, j - 2), node(i + 1, 2, j - 2), node(i + 1, 2, j - 1), node(i, 2, j - 1)}, "CQUAD4");
    }
  m.finish_read(nullptr);
  std::vector<std::int32_t> all(m.shell_count());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = std::int32_t(i);
  const SheetSplit s = split_sheets(m, all);
  ASSERT_EQ(s.sheets.size(), 2u);
  EXPECT_EQ(s.sheets[0].size(), 16u);
  EXPECT_EQ(s.sheets[1].size(), 16u);
  for (std::int32_t sh : s.sheets[0]) EXPECT_EQ(sh % 2, 0) << "the z = 0 plate's elements together";
}

TEST(Sheets, StitchingPutsTheWallsNodesIntoTheBracketsEdges) {
  // Sheet 0: a strip of 4 unit quads along the line y = 0 (nodes at x = 0..4) on both sides;
  // sheet 1: two quads 2 wide standing on it (nodes at x = 0, 2, 4 on the line).
  QuadMesh mesh;
  for (int x = 0; x <= 4; ++x) mesh.nodes.push_back({x, -1, 0}), mesh.nodes.push_back({x, 0, 0}), mesh.nodes.push_back({x, 1, 0});
  std::vector<int> sheet;
  for (int x = 0; x < 4; ++x) {
    const int b = 3 * x;
    mesh.faces.push_back({b, b + 3, b + 4, b + 1}), sheet.push_back(0);
    mesh.faces.push_back({b + 1, b + 4, b + 5, b + 2}), sheet.push_back(0);
  }
  const auto base = std::int32_t(mesh.nodes.size());
  for (int x = 0; x <= 4; x += 2) mesh.nodes.push_back({x + 0.01, 0.0, 0.0}), mesh.nodes.push_back({x, 0.0, 2.0});
  for (int k = 0; k < 2; ++k) mesh.faces.push_back({base + 2 * k, base + 2 * k + 2, base + 2 * k + 3, base + 2 * k + 1}), sheet.push_back(1);
  const std::vector<std::array<glm::dvec3, 2>> line{{glm::dvec3(0, 0, 0), glm::dvec3(4, 0, 0)}};
  const StitchResult r = stitch_sheets(mesh, sheet, line, 1.0);
  EXPECT_EQ(r.merged, 3) << "the bracket's three nodes on the line";
  EXPECT_EQ(r.inserted, 2) << "the wall's nodes at x = 1 and 3 go into the bracket's edges";
  EXPECT_EQ(r.dropped, 0);
  // Each bracket quad with a node put in has its top edge on the rim: a node there, above it,
  // makes it two quads 1 x 2 instead of a quad and a triangle.
  EXPECT_EQ(r.rim_splits, 2);
  EXPECT_EQ(mesh.nodes.size(), 20u) << "the merged nodes are gone, two on the bracket's rim are new: 15 + 6 - 3 + 2";
  EXPECT_EQ(mesh.faces.size(), 12u);
  for (const auto& f : mesh.faces) EXPECT_GE(f[3], 0) << "all quads";
  for (const double x : {1.0, 3.0})
    EXPECT_TRUE(std::any_of(mesh.nodes.begin(), mesh.nodes.end(), [&](const glm::dvec3& p) { return glm::length(p - glm::dvec3(x, 0, 2)) < 1e-9; }))
        << "a rim node above x = " << x;
  // Conforming: every edge on the line is used by the two wall elements and one of the bracket.
  int on_line = 0;
  for (const auto& [e, n] : edge_uses_of(mesh)) {
    const glm::dvec3 a = mesh.nodes[std::size_t(e.first)], b = mesh.nodes[std::size_t(e.second)];
    if (std::abs(a.y) > 1e-9 || std::abs(b.y) > 1e-9 || std::abs(a.z) > 1e-9 || std::abs(b.z) > 1e-9) continue;
    ++on_line;
    EXPECT_EQ(n, 3) << "edge x " << a.x << " .. " << b.x;
  }
  EXPECT_EQ(on_line, 4);
}

TEST(Sheets, AFloorQuadAcrossAWallsFootIsSplitAlongIt) {
  // Sheet 0, a floor in z = 0 left of the line x = 1: two quads whose shared edge (0.5, 1)-(1.5, 1)
  // runs across the line, their corners (1, 0) and (1, 2) on it. Sheet 1, a wall standing on
  // the line from y = 0 to 2, its foot node (1, 1) in no floor edge along the line: the node goes
  // into the crossing edge, and each floor quad is split along the line, so the wall's foot is
  // two edges of the floor (as at ISat part 2's corner of three T-joint lines).
  QuadMesh mesh;
  mesh.nodes = {{1, 0, 0}, {1.5, 1, 0}, {0.5, 1, 0}, {0, 0.2, 0}, {1, 2, 0}, {0, 1.8, 0}};
  std::vector<int> sheet;
  mesh.faces = {{0, 1, 2, 3}, {1, 4, 5, 2}};
  sheet = {0, 0};
  const auto base = std::int32_t(mesh.nodes.size());
  for (int y = 0; y <= 2; ++y) mesh.nodes.push_back({1, double(y), 0}), mesh.nodes.push_back({1, double(y), 1});
  for (int k = 0; k < 2; ++k) mesh.faces.push_back({base + 2 * k, base + 2 * k + 2, base + 2 * k + 3, base + 2 * k + 1}), sheet.push_back(1);
  const std::vector<std::array<glm::dvec3, 2>> line{{glm::dvec3(1, 0, 0), glm::dvec3(1, 2, 0)}};
  const StitchResult r = stitch_sheets(mesh, sheet, line, 1.0);
  EXPECT_EQ(r.merged, 2) << "the wall's and the floor's nodes at y = 0 and 2";
  EXPECT_EQ(r.crossed, 2) << "both floor quads split along the line";
  EXPECT_EQ(mesh.faces.size(), 6u) << "the floor's quads each a quad and a triangle, the wall's two quads";
  // Conforming: each edge of the line is used by a floor quad on its left, a floor triangle on
  // its right and a wall quad.
  int on_line = 0;
  for (const auto& [e, n] : edge_uses_of(mesh)) {
    const glm::dvec3 a = mesh.nodes[std::size_t(e.first)], b = mesh.nodes[std::size_t(e.second)];
    if (std::abs(a.x - 1) > 1e-9 || std::abs(b.x - 1) > 1e-9 || std::abs(a.z) > 1e-9 || std::abs(b.z) > 1e-9) continue;
    ++on_line;
    EXPECT_EQ(n, 3) << "edge y " << a.y << " .. " << b.y;
  }
  EXPECT_EQ(on_line, 2);
  for (const auto& f : mesh.faces) {
    const int n = f[3] < 0 ? 3 : 4;
    for (int k = 0; k < n; ++k) {
      const glm::dvec3 p = mesh.nodes[std::size_t(f[std::size_t(k)])], prev = mesh.nodes[std::size_t(f[std::size_t((k + n - 1) % n)])],
                       next = mesh.nodes[std::size_t(f[std::size_t((k + 1) % n)])];
      const double angle = glm::degrees(std::acos(glm::dot(glm::normalize(prev - p), glm::normalize(next - p))));
      EXPECT_GT(angle, 20.0) << "no sliver";
      EXPECT_LT(angle, 170.0) << "no straight corner";
    }
  }
}

TEST(Sheets, AQuadFoldedAlongAFeatureDiagonalIsSplitThere) {
  QuadMesh mesh;
  mesh.nodes = {{0, 0, 0}, {1, 0, 1}, {1, 1, 0}, {0, 1, 1}, {2, 0, 0}, {2, 1, 0}};
  mesh.faces = {{0, 1, 2, 3}, {1, 4, 5, 2}};
  // The line runs along the first quad's diagonal 0-2; the second quad only touches it at node 2.
  const std::vector<std::array<glm::dvec3, 2>> line{{glm::dvec3(-1, -1, 0), glm::dvec3(2, 2, 0)}};
  EXPECT_EQ(split_on_feature_diagonals(mesh, line, 0.01), 1);
  ASSERT_EQ(mesh.faces.size(), 3u);
  EXPECT_EQ(mesh.faces[0], (std::array<std::int32_t, 4>{0, 1, 2, -1}));
  EXPECT_EQ(mesh.faces[2], (std::array<std::int32_t, 4>{2, 3, 0, -1}));
  EXPECT_EQ(mesh.faces[1], (std::array<std::int32_t, 4>{1, 4, 5, 2})) << "untouched";
  EXPECT_EQ(split_on_feature_diagonals(mesh, {}, 0.01), 0);
}

class BracketOnAWall : public ::testing::TestWithParam<double> {};

TEST_P(BracketOnAWall, IsRemeshedAsTwoSheetsJoinedAlongTheLine) {
  const double turn = GetParam();
  const FeModel m = wall_with_bracket(turn);
  const double h = 0.5;
  const RemeshResult r = remesh_part(m, {}, VolumeParams{.voxel_size = h});
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  std::printf("turn %.2f: %d quads, %d triangles, %d merged, %d inserted, %d diagonals split, boundary %.3f\n", turn, r.quads, r.trias,
              r.stitched_nodes, r.stitch_insertions, r.feature_diagonals_split, r.boundary_distance);
  EXPECT_EQ(r.sheets, 2);
  EXPECT_EQ(r.sheets_kept, 0);
  EXPECT_EQ(r.t_joint_edges, 4);
  EXPECT_EQ(r.out_of_range, 0) << "angles " << r.min_angle_deg << " .. " << r.max_angle_deg;
  EXPECT_GE(double(r.quads) / double(r.quads + r.trias), 0.95);
  EXPECT_LE(r.boundary_distance, 0.5 * h);
  EXPECT_LE(r.hausdorff_to_original, 1.0 * h);
  EXPECT_LE(r.hausdorff_from_original, 1.0 * h);
  EXPECT_LE(r.feature_distance, 0.5 * h) << "the T-joint line is kept";
  // The line (x in [2, 6] at y = 3, z = 0 before the turn) is an edge line of three elements
  // along its whole length, and no boundary edge of the new mesh lies on it (no gap, no
  // hanging node).
  const double c = std::cos(turn), s = std::sin(turn);
  const auto at = [&](double x, double y, double z) { return glm::dvec3(0.13 + c * x - s * y, 0.29 + s * x + c * y, 0.31 + z); };
  const glm::dvec3 a = at(2, 3, 0), b = at(6, 3, 0);
  double joint = 0;
  for (const auto& [e, n] : edge_uses_of(r.mesh)) {
    const glm::dvec3 p = r.mesh.nodes[std::size_t(e.first)], q = r.mesh.nodes[std::size_t(e.second)];
    const bool along = distance_to_segment(p, a, b) < 1e-6 && distance_to_segment(q, a, b) < 1e-6;
    if (n == 1) {
      EXPECT_FALSE(along) << "a boundary edge on the T-joint line at " << p.x << " " << p.y;
    }
    if (n == 3 && along) joint += glm::length(q - p);
    EXPECT_LE(n, 3);
  }
  EXPECT_NEAR(joint, 4.0, 1e-6) << "the whole line is joined";
}

// Along the grid, and across it (the wall's nodes snapped onto the line in a staircase).
INSTANTIATE_TEST_SUITE_P(Turns, BracketOnAWall, ::testing::Values(0.0, 0.3, 0.5, 0.6, 0.785));

TEST(Sheets, ISatPart7WallsAndBracketsMeetTheBars) {
  // Four walls with 16 brackets on 80 T-joint edges (docs/remesh.md, "T-joints"): the brackets,
  // strips about a voxel wide, are kept as they were and joined to the remeshed walls.
  const io::FeReadResult read = io::read_fe_file(test::shared_data("fe/pynastran__ISat_Dploy_Sm.dat"));
  const std::vector<std::int32_t> shells = test::shells_of_part(read.model, 7);
  ASSERT_EQ(shells.size(), 776u);
  const RemeshResult r = remesh_part(read.model, shells);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  std::printf("ISat part 7: %d sheets (%d kept), %d quads, %d triangles, angles %.1f .. %.1f, boundary %.3f voxel, %d merged, %d inserted\n",
              r.sheets, r.sheets_kept, r.quads, r.trias, r.min_angle_deg, r.max_angle_deg, r.boundary_distance / r.voxel_size, r.stitched_nodes,
              r.stitch_insertions);
  EXPECT_EQ(r.sheets, 20);
  EXPECT_EQ(r.t_joint_edges, 80);
  EXPECT_EQ(r.out_of_range, 0);
  EXPECT_LE(r.boundary_distance, 0.5 * r.voxel_size);
  EXPECT_LE(r.hausdorff_to_original, 1.0 * r.voxel_size);
  EXPECT_LE(r.hausdorff_from_original, 1.0 * r.voxel_size);
  EXPECT_LE(r.feature_distance, 0.5 * r.voxel_size);
  EXPECT_GE(double(r.quads) / double(r.quads + r.trias), 0.98);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("kept as they were"), std::string::npos) << r.warnings[0];
}

TEST(Sheets, ISatPart38sBracketsAreJoinedByQuadsAndTheDishMeetsEveryBar) {
  // The antenna dish with three brackets standing on it (28 T-joint edges), kept as they were:
  // a dish node put into a bracket edge on the line makes that quad two, with a node on the
  // bracket's top (the rim) as far along, not a quad and a triangle (95.9% quads before).
  const io::FeReadResult read = io::read_fe_file(test::shared_data("fe/pynastran__ISat_Dploy_Sm.dat"));
  const std::vector<std::int32_t> shells = test::shells_of_part(read.model, 38);
  ASSERT_EQ(shells.size(), 94u);
  const RemeshResult r = remesh_part(read.model, shells);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  std::printf("ISat part 38: %d sheets (%d kept), %d quads, %d triangles, %d rim splits, angles %.1f .. %.1f, boundary %.2f voxel\n", r.sheets,
              r.sheets_kept, r.quads, r.trias, r.stitch_rim_splits, r.min_angle_deg, r.max_angle_deg, r.boundary_distance / r.voxel_size);
  EXPECT_EQ(r.sheets_kept, 3);
  EXPECT_GE(r.stitch_rim_splits, 3);
  EXPECT_GE(double(r.quads) / double(r.quads + r.trias), 0.98);
  const std::vector<std::string> missed = bars_missed(r, r.voxel_size);
  EXPECT_TRUE(missed.empty()) << missed.front();
}

TEST(Sheets, ISatPart46sRibbedDishesMeetEveryBar) {
  // Two dishes with flanges one element high standing on them (eight sheets between T-joint
  // lines, six kept as they were). Two mendings leave 3 triangles of 237 (9 before):
  // - where the grid meets the round rims, two triangles side by side or a quad apart would
  //   make quads with a corner of 165..170 degrees: the shape repair splits their polygon into
  //   quads where moving the nodes round it (rim nodes along the rim) mends that corner;
  // - a triangle alone between flanges pairs through a strip that crosses them (each flange
  //   element split foot to top), to the rim or to another triangle.
  const io::FeReadResult read = io::read_fe_file(test::shared_data("fe/pynastran__ISat_Dploy_Sm.dat"));
  const std::vector<std::int32_t> shells = test::shells_of_part(read.model, 46);
  ASSERT_EQ(shells.size(), 188u);
  const RemeshResult r = remesh_part(read.model, shells);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  std::printf("ISat part 46: %d quads, %d triangles, %d pairs merged, %d paired by strips, angles %.1f .. %.1f, boundary %.2f voxel\n", r.quads,
              r.trias, r.shape_repair.triangles_merged, r.triangles_paired_with_rim, r.min_angle_deg, r.max_angle_deg,
              r.boundary_distance / r.voxel_size);
  EXPECT_GE(r.shape_repair.triangles_merged, 1);
  EXPECT_GE(r.triangles_paired_with_rim, 2);
  EXPECT_LE(r.trias, 3);
  const std::vector<std::string> missed = bars_missed(r, r.voxel_size);
  EXPECT_TRUE(missed.empty()) << missed.front();
}

TEST(Sheets, WingboxStringersOneElementWideAreRemeshedAsStrips) {
  // Wingbox part 4: eight separate stringer flanges, each 2 x 32 elements of 3 mm at a 3 mm
  // median edge, so no row of quads fits between the rims. Each is remeshed as a strip (rim to
  // rim), which covers it, rather than the part being refused.
  const io::FeReadResult read = io::read_fe_file(test::shared_data("fe/pynastran__wingbox_stitched_together-000.bdf"));
  const std::vector<std::int32_t> shells = test::shells_of_part(read.model, 4);
  ASSERT_EQ(shells.size(), 512u);
  const RemeshResult r = remesh_part(read.model, shells);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.sheets, 8);
  EXPECT_EQ(r.strip_sheets, 8);
  EXPECT_EQ(r.trias, 0);
  EXPECT_GT(r.quads, 0);
  EXPECT_EQ(r.out_of_range, 0);
  EXPECT_LE(r.hausdorff_from_original, 0.5 * r.voxel_size);
  EXPECT_LE(r.boundary_distance, 0.5 * r.voxel_size);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("remeshed as strips"), std::string::npos) << r.warnings[0];
}

// A hairpin strip, y in [0, rows]: the upper side runs from the tip (10, 0) to (0, 0.5), a flat
// nose down to (0, -0.5), the lower side back to the tip, which both sides share: a wedge of
// under 6 degrees, its elements' normals 174 degrees apart there.
static FeModel hairpin(int rows) {
  FeModel m;
  const int part = m.push_part({.id = 1, .name = "hairpin"});
  std::vector<glm::dvec2> section;  // (x, z), the tip first and not repeated
  for (int k = 0; k <= 10; ++k) section.push_back({10.0 - k, 0.05 * k});
  for (int k = 0; k < 10; ++k) section.push_back({double(k), -0.5 + 0.05 * k});
  const int n = int(section.size());
  for (int j = 0; j <= rows; ++j)
    for (int k = 0; k < n; ++k) m.push_node(j * n + k + 1, {section[std::size_t(k)].x, double(j), section[std::size_t(k)].y});
  int id = 1;
  for (int j = 0; j < rows; ++j)
    for (int k = 0; k < n; ++k) m.push_shell(id++, part, {j * n + k, j * n + (k + 1) % n, (j + 1) * n + (k + 1) % n, (j + 1) * n + k}, "CQUAD4");
  m.finish_read(nullptr);
  return m;
}

TEST(Sheets, AFoldIsCutIntoItsTwoSidesWhichPartHalfWayRound) {
  const FeModel m = hairpin(4);
  std::vector<std::int32_t> all(m.shell_count());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = std::int32_t(i);
  const SheetSplit one = split_sheets(m, all);
  ASSERT_EQ(one.sheets.size(), 1u);
  const SheetSplit cut = split_at_folds(m, one, 150);
  EXPECT_EQ(cut.folds, 4) << "the tip's four edges";
  ASSERT_EQ(cut.sheets.size(), 2u);
  EXPECT_EQ(cut.sheets[0].size() + cut.sheets[1].size(), all.size());
  // Each sheet one side: all its element middles above z = 0, or all below (the nose, at z = 0
  // and equally far from the tip both ways, goes to one of them).
  for (const auto& sheet : cut.sheets) {
    int above = 0, below = 0;
    for (std::int32_t sh : sheet) {
      glm::dvec3 c(0.0);
      for (int k = 0; k < 4; ++k) c += m.node_position(std::size_t(m.shell_corners(std::size_t(sh))[k])) / 4.0;
      above += c.z > 1e-9, below += c.z < -1e-9;
    }
    EXPECT_TRUE(above == 0 || below == 0) << above << " above and " << below << " below";
    EXPECT_EQ(above + below, 40) << "ten elements a row, four rows, and maybe the nose";
  }
  // The lines to join along: the fold (4 edges) and where the sides meet at the nose (4).
  EXPECT_EQ(cut.t_joint_lines.size(), 8u);
  int at_tip = 0;
  for (const auto& l : cut.t_joint_lines) at_tip += l[0].x == 10 && l[1].x == 10;
  EXPECT_EQ(at_tip, 4);
  // A part without a fold stays as it was.
  const FeModel wall = wall_with_bracket(0);
  std::vector<std::int32_t> wall_all(wall.shell_count());
  for (std::size_t i = 0; i < wall_all.size(); ++i) wall_all[i] = std::int32_t(i);
  const SheetSplit t = split_sheets(wall, wall_all), same = split_at_folds(wall, t, 150);
  EXPECT_EQ(same.folds, 0);
  EXPECT_EQ(same.sheets, t.sheets);
  EXPECT_EQ(same.t_joint_lines.size(), t.t_joint_lines.size());
}

TEST(Sheets, AHairpinRemeshedAsItsTwoSidesIsAllQuadsOnTheOriginal) {
  // As one volume the hairpin's sides lie within a voxel (0.5) of each other along their whole
  // length, and the remesh loses nearly all of it; as its two sides (split_folds) it is quads
  // only, on the original within a twentieth of a voxel, the tip kept.
  const FeModel m = hairpin(8);
  RemeshParams together;
  together.split_folds = false;
  together.grid_tries = 1;
  const RemeshResult lost = remesh_part(m, {}, VolumeParams{.voxel_size = 0.5}, together);
  if (lost.status.ok()) EXPECT_GT(lost.hausdorff_from_original, 0.5) << "more than a voxel lost";
  const RemeshResult r = remesh_part(m, {}, VolumeParams{.voxel_size = 0.5});
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.fold_edges, 8);
  EXPECT_EQ(r.sheets, 2);
  EXPECT_EQ(r.trias, 0);
  EXPECT_GT(r.quads, 600) << "about 20 x 16 a side and the nose";
  EXPECT_EQ(r.out_of_range, 0);
  EXPECT_LE(std::max(r.hausdorff_to_original, r.hausdorff_from_original), 0.025);
  EXPECT_LE(r.boundary_distance, 0.025);
  EXPECT_TRUE(r.bars_missed.empty()) << r.bars_missed.front();
  bool tip = false;
  for (const glm::dvec3& p : r.mesh.nodes) tip = tip || (std::abs(p.x - 10) < 1e-6 && std::abs(p.z) < 1e-6);
  EXPECT_TRUE(tip) << "nodes on the tip line";
}

TEST(Sheets, TheWingboxSkinKeepsItsTrailingEdgeWhenItsSidesAreRemeshedApart) {
  // Wingbox part 2, the airfoil skin: its trailing edge at x = 160 is a wedge of 15.5 degrees
  // (32 edges), so near the tip its two sides are closer than the 3 mm voxel and the volume loses
  // the last 6 mm. Remeshed as its two sides, joined along the fold and half way round the nose,
  // it keeps every bar.
  const io::FeReadResult read = io::read_fe_file(test::shared_data("fe/pynastran__wingbox_stitched_together-000.bdf"));
  const std::vector<std::int32_t> shells = test::shells_of_part(read.model, 2);
  ASSERT_EQ(shells.size(), 1632u);
  RemeshParams together;
  together.split_folds = false;
  together.grid_tries = 1;
  const RemeshResult lost = remesh_part(read.model, shells, {}, together);
  ASSERT_TRUE(lost.status.ok()) << lost.status.message;
  EXPECT_GT(lost.hausdorff_from_original, 1.5 * lost.voxel_size) << "the tip lost";
  EXPECT_EQ(lost.fold_edges, 0);

  RemeshParams one_grid;
  one_grid.grid_tries = 1;
  const RemeshResult r = remesh_part(read.model, shells, {}, one_grid);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  std::printf("wingbox part 2: %d fold edges, %d sheets, %d quads, %d triangles, %d notches filled, old->new %.2f voxel\n", r.fold_edges,
              r.sheets, r.quads, r.trias, r.notches_filled, r.hausdorff_from_original / r.voxel_size);
  EXPECT_EQ(r.fold_edges, 32);
  EXPECT_EQ(r.sheets, 2);
  EXPECT_TRUE(r.bars_missed.empty()) << r.bars_missed.front();
  EXPECT_LE(std::max(r.hausdorff_to_original, r.hausdorff_from_original), 0.5 * r.voxel_size);
  EXPECT_LE(r.boundary_distance, 0.5 * r.voxel_size);
  EXPECT_LE(r.feature_distance, 0.5 * r.voxel_size) << "the trailing edge is a feature line of the new mesh";
  EXPECT_GE(double(r.quads) / double(r.quads + r.trias), 0.98);
  EXPECT_EQ(r.out_of_range, 0);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings.front().find("folds back onto itself at 32 edges"), std::string::npos) << r.warnings.front();
  // Joined: no boundary edge along the trailing edge or the nose.
  const auto uses = edge_uses_of(r.mesh);
  for (const auto& [e, k] : uses)
    if (k == 1) {
      const glm::dvec3 a = r.mesh.nodes[std::size_t(e.first)], b = r.mesh.nodes[std::size_t(e.second)];
      EXPECT_FALSE(std::abs(a.x - 160) < 0.1 && std::abs(b.x - 160) < 0.1) << "a boundary edge on the trailing edge";
    }
}

TEST(Sheets, APartWhoseSheetsAreAllThinnerThanAVoxelIsRefused) {
  // At a voxel larger than the wall and the bracket, neither gives a surface: no remesh at all,
  // the reason given (as for a part of one sheet), rather than the old elements back.
  const RemeshResult r = remesh_part(wall_with_bracket(0), {}, VolumeParams{.voxel_size = 12});
  EXPECT_FALSE(r.status.ok());
  EXPECT_NE(r.status.message.find("thinner"), std::string::npos) << r.status.message;
  EXPECT_TRUE(r.mesh.faces.empty());
}

TEST(Sheets, AQuadWithAStraightCornerIsTwoTrianglesFromIt) {
  // Corner 1 of the first quad is straight (three corners in a row): two right triangles from it.
  // The square beside it is left alone; so is a straight corner whose triangles would be slivers.
  QuadMesh mesh;
  mesh.nodes = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 1, 0}, {3, 0, 0}, {3, 1, 0}, {2, 1, 0}};
  mesh.faces = {{0, 1, 2, 3}, {2, 4, 5, 6}};
  EXPECT_EQ(split_flat_quads(mesh), 1);
  ASSERT_EQ(mesh.faces.size(), 3u);
  EXPECT_EQ(mesh.faces[0], (std::array<std::int32_t, 4>{1, 2, 3, -1}));
  EXPECT_EQ(mesh.faces[2], (std::array<std::int32_t, 4>{3, 0, 1, -1}));
  EXPECT_EQ(mesh.faces[1], (std::array<std::int32_t, 4>{2, 4, 5, 6}));
  QuadMesh thin;
  thin.nodes = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 0.1, 0}};
  thin.faces = {{0, 1, 2, 3}};
  EXPECT_EQ(split_flat_quads(thin), 0) << "its triangles would have 6 degree corners";
}
