// Quad remeshing through a distance volume (fe/remesh/remesh): exact quad counts on axis-aligned
// parts (an open box, a plate), a coarse cylinder, the box's creases kept, the boundary and the
// surface within the bars, the part replaced in the model; bad input refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include "tessera/core/progress.hpp"
#include "tessera/fe/features/features.hpp"
#include "tessera/fe/remesh/remesh.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "fe_test_meshes.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::fe;

namespace {

// A box [0, n]^3 of unit quads without its top (z = n) face, shifted off the voxel grid.
FeModel open_box(int n) {
  FeModel m;
  const int part = m.push_part({.id = 3, .name = "box"});
  test::LatticeNodes node(m, [](int x, int y, int z) { return glm::dvec3(0.13, 0.27, 0.31) + glm::dvec3(x, y, z); });
  int id = 1;
  auto quad = [&](std::array<std::int32_t, 4> q) { m.push_shell(id++, part, q, "CQUAD4"); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      quad({node(i, j, 0), node(i, j + 1, 0), node(i + 1, j + 1, 0), node(i + 1, j, 0)});
      quad({node(i, 0, j), node(i + 1, 0, j), node(i + 1, 0, j + 1), node(i, 0, j + 1)});
      quad({node(i, n, j), node(i, n, j + 1), node(i + 1, n, j + 1), node(i + 1, n, j)});
      quad({node(0, i, j), node(0, i, j + 1), node(0, i + 1, j + 1), node(0, i + 1, j)});
      quad({node(n, i, j), node(n, i + 1, j), node(n, i + 1, j + 1), node(n, i, j + 1)});
    }
  m.finish_read(nullptr);
  return m;
}

FeModel plate(int nx, int ny) { return test::plate_of_quads(nx, ny); }

// Part `pid` of the W1000 deck (../shared/data/fe), with its shells.
struct W1000Part {
  io::FeReadResult read;
  std::vector<std::int32_t> shells;
};
W1000Part w1000_part(std::int64_t pid) {
  W1000Part w{io::read_fe_file(test::shared_data("fe/pynastran__W1000BOstat.dat")), {}};
  w.shells = test::shells_of_part(w.read.model, pid);
  return w;
}

// A tube of radius r, length l, na x nl quads (coarse: 24 round).
FeModel tube(double r, double l, int na, int nl) {
  FeModel m;
  const int part = m.push_part({.id = 2, .name = "tube"});
  for (int k = 0; k <= nl; ++k)
    for (int i = 0; i < na; ++i) {
      const double a = 2 * M_PI * i / na;
      m.push_node(k * na + i + 1, {r * std::cos(a), r * std::sin(a), l * k / nl + 0.21});
    }
  int id = 1;
  for (int k = 0; k < nl; ++k)
    for (int i = 0; i < na; ++i) m.push_shell(id++, part, {k * na + i, k * na + (i + 1) % na, (k + 1) * na + (i + 1) % na, (k + 1) * na + i}, "CQUAD4");
  m.finish_read(nullptr);
  return m;
}

// A 6 x 6 plate of unit quads with an arm one element wide and 6 long: an L.
FeModel l_plate() {
  FeModel m;
  const int part = m.push_part({.id = 1, .name = "L"});
  for (int j = 0; j <= 6; ++j)
    for (int i = 0; i <= 12; ++i) m.push_node(j * 13 + i + 1, {double(i), double(j), 0.37});
  int id = 1;
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 12; ++i)
      if (i < 6 || j == 0) m.push_shell(id++, part, {j * 13 + i, j * 13 + i + 1, (j + 1) * 13 + i + 1, (j + 1) * 13 + i}, "CQUAD4");
  m.finish_read(nullptr);
  return m;
}

VolumeParams at(double h) {
  VolumeParams v;
  v.voxel_size = h;
  return v;
}

}  // namespace

TEST(Remesh, AnOpenBoxBecomesExactlyItsVoxelQuads) {
  const FeModel m = open_box(4);
  const RemeshResult r = remesh_part(m, {}, at(0.5));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  // Five 4 x 4 faces at half the element size: 5 x 8 x 8 quads, no triangle.
  EXPECT_EQ(r.quads, 320);
  EXPECT_EQ(r.trias, 0);
  EXPECT_GT(r.min_angle_deg, 85.0);
  EXPECT_LT(r.max_angle_deg, 95.0);
  EXPECT_LE(r.hausdorff_to_original, 0.5 * 0.5);
  EXPECT_LE(r.hausdorff_from_original, 0.5 * 0.5);
  EXPECT_LE(r.boundary_distance, 1e-9) << "the rim back on the box's open edge";
  EXPECT_EQ(r.feature_edges, 32) << "8 creases of 4 elements";
  EXPECT_LE(r.feature_distance, 1e-6) << "every crease point on a new crease (measure_remesh's own figure)";
  // Every crease of the box (4 round the bottom, 4 upright) within half a voxel of a crease of
  // the new mesh.
  FeModel fresh;
  const int part = fresh.push_part({.id = 1, .name = "new"});
  for (std::size_t v = 0; v < r.mesh.nodes.size(); ++v) fresh.push_node(std::int64_t(v + 1), r.mesh.nodes[v]);
  for (std::size_t f = 0; f < r.mesh.faces.size(); ++f) fresh.push_shell(std::int64_t(f + 1), part, r.mesh.faces[f], "CQUAD4");
  fresh.finish_read(nullptr);
  const FeatureResult old_f = detect_features(m), new_f = detect_features(fresh);
  ASSERT_GT(old_f.crease_edge_count, 0);
  EXPECT_EQ(new_f.corner_count, old_f.corner_count) << "the box's 8 corners";
  for (std::size_t e = 0; e < old_f.feature_edges.size(); ++e) {
    if (!(old_f.feature_edge_kinds[e] & feature_crease)) continue;
    const glm::dvec3 a = m.node_position(std::size_t(old_f.feature_edges[e][0])), b = m.node_position(std::size_t(old_f.feature_edges[e][1]));
    for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      const glm::dvec3 p = glm::mix(a, b, t);
      double best = 1e9;
      for (std::size_t g = 0; g < new_f.feature_edges.size(); ++g) {
        const glm::dvec3 u = fresh.node_position(std::size_t(new_f.feature_edges[g][0])), w = fresh.node_position(std::size_t(new_f.feature_edges[g][1]));
        const double s = std::clamp(glm::dot(p - u, w - u) / glm::dot(w - u, w - u), 0.0, 1.0);
        best = std::min(best, glm::length(p - (u + s * (w - u))));
      }
      EXPECT_LE(best, 0.25) << "crease point " << p.x << " " << p.y << " " << p.z;
    }
  }
}

TEST(Remesh, APlateKeepsItsRimAndCorners) {
  const FeModel m = plate(10, 6);
  const RemeshResult r = remesh_part(m, {}, at(0.5));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  // Voxels at 0.27 + 0.5 k, cube centres at 0.02 + 0.5 k: the mesh runs past the rim (to -0.48
  // and 10.02 in x, 6.02 in y); the columns and rows at 0.02, 10.02 and 6.02 are within half a
  // voxel of the rim and move onto it, those farther out go. 21 x 13 nodes, 20 x 12 quads, the
  // four corner nodes on the plate's corners.
  EXPECT_EQ(r.quads, 240);
  EXPECT_EQ(r.trias, 0);
  const double z = m.node_position(0).z;
  for (const glm::dvec3 corner : {glm::dvec3(0, 0, z), glm::dvec3(10, 0, z), glm::dvec3(10, 6, z), glm::dvec3(0, 6, z)})
    EXPECT_TRUE(std::any_of(r.mesh.nodes.begin(), r.mesh.nodes.end(), [&](const glm::dvec3& p) { return glm::length(p - corner) < 1e-6; }))
        << "a node on the corner " << corner.x << " " << corner.y;
  EXPECT_LE(r.boundary_distance, 1e-9);
  EXPECT_LE(r.hausdorff_from_original, 1e-6) << "the plate covered to its corners";
  EXPECT_LE(r.max_warping_deg, 1e-3);
  EXPECT_GE(r.min_angle_deg, 40.0);
}

TEST(Remesh, ACoarseCylinderGivesSquareQuadsOnItsSurface) {
  const FeModel m = tube(3.0, 8.0, 24, 8);
  const RemeshResult r = remesh_part(m, {}, at(0.5));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_GE(double(r.quads) / double(r.quads + r.trias), 0.98);
  EXPECT_GT(r.min_angle_deg, 60.0);
  EXPECT_LT(r.max_angle_deg, 120.0);
  EXPECT_LE(r.hausdorff_to_original, 0.5);
  EXPECT_LE(r.hausdorff_from_original, 0.5);
  EXPECT_LE(r.boundary_distance, 0.25) << "both open ends kept within half a voxel";
}

TEST(Remesh, ApplyReplacesThePartAndKeepsTheRest) {
  FeModel m = open_box(4);
  const int other = m.push_part({.id = 9, .name = "other"});
  (void)other;
  const std::vector<std::int32_t> shells = m.part_shells(0);
  const RemeshResult r = remesh_part(m, shells, at(0.5));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const std::int64_t max_node = m.max_node_id(), max_element = m.max_element_id();
  const AppliedRemesh a = apply_remesh(m, shells, 0, r);
  EXPECT_EQ(a.removed.size(), 80u);
  EXPECT_EQ(a.shells.size(), 320u);
  EXPECT_EQ(m.shell_count(), 320u);
  for (std::int32_t s : a.shells) {
    EXPECT_GT(m.shell_id(std::size_t(s)), max_element);
    EXPECT_EQ(m.shell_part(std::size_t(s)), 0);
  }
  for (std::int32_t v : a.nodes) EXPECT_GT(m.node_id(std::size_t(v)), max_node);
}

TEST(Remesh, BadInputIsRefusedWithAReason) {
  const FeModel m = plate(2, 2);
  VolumeParams tiny = at(1e-5);
  tiny.max_megabytes = 16;
  const RemeshResult big = remesh_part(m, {}, tiny);
  EXPECT_FALSE(big.status.ok());
  EXPECT_NE(big.status.message.find("MiB"), std::string::npos) << big.status.message;
  const RemeshResult coarse = remesh_part(m, {}, at(5.0));  // a plate smaller than a voxel
  EXPECT_FALSE(coarse.status.ok());
  EXPECT_FALSE(coarse.status.message.empty());
  FeModel empty;
  empty.finish_read(nullptr);
  EXPECT_FALSE(remesh_part(empty, {}, {}).status.ok());
  Progress cancel;
  cancel.cancel();
  EXPECT_EQ(remesh_part(open_box(4), {}, at(0.5), {}, cancel).status.code, StatusCode::cancelled);
}

TEST(Remesh, TheShark) {
  const FeModel m = io::read_fe_file(test::shared_data("fe/cgal__mech-holes-shark.off")).model;
  const RemeshResult r = remesh_part(m, {}, at(0.02));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const double quads = double(r.quads) / double(r.quads + r.trias);
  std::printf("shark at 0.02: %d quads, %d triangles (%.1f%%), angles %.1f .. %.1f, Hausdorff %.4f / %.4f, boundary %.4f, %.2f s\n", r.quads,
              r.trias, 100 * quads, r.min_angle_deg, r.max_angle_deg, r.hausdorff_to_original, r.hausdorff_from_original, r.boundary_distance,
              r.seconds);
  EXPECT_GE(quads, 0.98);
  EXPECT_LE(r.hausdorff_to_original, 1.0 * 0.02);
  EXPECT_LE(r.hausdorff_from_original, 1.0 * 0.02);
  // At this finer voxel one rim node stays 0.55 voxel off the rim and a few elements out of
  // 30..150 deg (docs/remesh.md, "Status"); at the median edge neither
  // (ShapeRepair.TheSharkAtItsMedianEdgeMeetsTheIssuesBars).
  EXPECT_LE(r.boundary_distance, 0.6 * 0.02);
  EXPECT_LE(r.out_of_range, 5);
}

TEST(Remesh, AStripNarrowerThanAVoxelIsNamedInAWarning) {
  // A 6 x 6 plate of unit quads with an arm one element wide and 6 long (an L), remeshed at a
  // voxel of 1.3: the plate stays, the arm has no room for a row of quads between its rims.
  const FeModel m = l_plate();
  const RemeshResult r = remesh_part(m, {}, at(1.3));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_GT(r.hausdorff_from_original, r.voxel_size) << "the arm is lost";
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("smaller voxel size"), std::string::npos) << r.warnings[0];
  // keep_strips keeps the arm: one row of elements from rim to rim.
  RemeshParams keep;
  keep.keep_strips = true;
  const RemeshResult kept = remesh_part(m, {}, at(1.3), keep);
  ASSERT_TRUE(kept.status.ok()) << kept.status.message;
  std::printf("L at 1.3, keep_strips: %d quads, %d triangles, %d strip elements, old->new %.3f voxel, %d out of range\n", kept.quads, kept.trias,
              kept.strip_elements, kept.hausdorff_from_original / kept.voxel_size, kept.out_of_range);
  EXPECT_GT(kept.strip_elements, 0);
  EXPECT_LE(kept.hausdorff_from_original, kept.voxel_size) << "the arm is kept";
  EXPECT_TRUE(kept.warnings.empty());
  // A part that is all strip (a flange one element wide) is remeshed as a strip rather than
  // lost, and says so; one far narrower than the voxel is refused, saying why. The plate at its
  // own element size gets no warning.
  const RemeshResult strip = remesh_part(plate(10, 1), {}, at(1.3));
  ASSERT_TRUE(strip.status.ok()) << strip.status.message;
  EXPECT_EQ(strip.strip_sheets, 1);
  EXPECT_GT(strip.quads, 0);
  EXPECT_LE(strip.hausdorff_from_original, strip.voxel_size);
  ASSERT_FALSE(strip.warnings.empty());
  EXPECT_NE(strip.warnings[0].find("remeshed as a strip"), std::string::npos) << strip.warnings[0];
  const RemeshResult sliver = remesh_part(plate(10, 1), {}, at(4.0));
  EXPECT_FALSE(sliver.status.ok());
  EXPECT_NE(sliver.status.message.find("thinner"), std::string::npos) << sliver.status.message;
  EXPECT_TRUE(remesh_part(plate(10, 6), {}, at(0.5)).warnings.empty());
}

TEST(Remesh, AStripLostAtTheMedianEdgeIsRemeshedAtHalfTheVoxel) {
  // The L of unit quads with an arm one element wide: at the median edge (1) the arm has no row
  // of quads between its rims. Without a voxel size the remesh is done again at 0.5, which
  // keeps the arm, and says so; refine_lost off, or a voxel given, keeps the voxel.
  const FeModel m = l_plate();
  RemeshParams once;
  once.refine_lost = false;
  const RemeshResult coarse = remesh_part(m, {}, {}, once);
  ASSERT_TRUE(coarse.status.ok()) << coarse.status.message;
  EXPECT_DOUBLE_EQ(coarse.voxel_size, 1.0);
  EXPECT_GT(coarse.hausdorff_from_original, coarse.voxel_size) << "the arm is lost at the median edge";
  const RemeshResult r = remesh_part(m, {});
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_DOUBLE_EQ(r.voxel_size, 0.5);
  EXPECT_DOUBLE_EQ(r.refined_from, 1.0);
  EXPECT_LE(r.hausdorff_from_original, r.voxel_size) << "the arm is kept";
  EXPECT_LE(r.boundary_distance, 0.5 * r.voxel_size);
  EXPECT_EQ(r.out_of_range, 0);
  EXPECT_GE(double(r.quads) / double(r.quads + r.trias), 0.98);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("half that voxel"), std::string::npos) << r.warnings[0];
  EXPECT_DOUBLE_EQ(remesh_part(m, {}, at(1.0)).voxel_size, 1.0) << "a voxel given is kept";
}

TEST(Remesh, W1000Part1KeepsItsTabAtHalfTheMedianEdge) {
  // W1000 part 1 (curved, two pieces, 920 quads): at its median edge (12.98) a tab about a voxel
  // wide is lost (old->new 3.3 voxels); at half of it the part is covered. Its one element out of
  // range has its 25 degree corner on a rim corner of the part that is 25 degrees itself.
  const W1000Part w = w1000_part(1);
  const FeModel& model = w.read.model;
  const std::vector<std::int32_t>& shells = w.shells;
  ASSERT_EQ(shells.size(), 920u);
  const RemeshResult r = remesh_part(model, shells);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  std::printf("W1000 part 1: voxel %.3f (from %.3f), %d quads, %d triangles, %d out of range (%d at sharp corners), old->new %.2f voxel, "
              "boundary %.2f voxel\n",
              r.voxel_size, r.refined_from, r.quads, r.trias, r.out_of_range, r.out_of_range_at_sharp_corners,
              r.hausdorff_from_original / r.voxel_size, r.boundary_distance / r.voxel_size);
  EXPECT_NEAR(r.refined_from, 12.98, 0.01);
  EXPECT_NEAR(r.voxel_size, 6.49, 0.01);
  EXPECT_LE(r.hausdorff_from_original, r.voxel_size);
  EXPECT_LE(r.hausdorff_to_original, r.voxel_size);
  EXPECT_GE(double(r.quads) / double(r.quads + r.trias), 0.98);
  EXPECT_EQ(r.out_of_range, r.out_of_range_at_sharp_corners) << "only where the part's own corner is sharper than 30 degrees";
  EXPECT_LE(r.out_of_range, 1);
  // Near (3208, -1066, -1228) a neck 0.9 voxel wide runs between a hole and the rim: the trim cut
  // the new mesh open across it (the rim 0.58 voxel off), and one quad bridges that slit.
  EXPECT_EQ(r.slits_bridged, 1);
  EXPECT_LE(r.boundary_distance, 0.5 * r.voxel_size);
}

TEST(Remesh, W1000Part3MeetsEveryBarOnAGridMovedByHalfAVoxel) {
  // W1000 part 3 (76 quads, curved): on the grid at the part's corner its median-edge remesh
  // keeps 3 triangles of 41 elements (92.7% quads). Where the voxels fall against the rim decides
  // which cubes the zero set cuts there: a grid moved by half a voxel, same voxel, meets every bar.
  const W1000Part w = w1000_part(3);
  const FeModel& model = w.read.model;
  const std::vector<std::int32_t>& shells = w.shells;
  ASSERT_EQ(shells.size(), 76u);
  RemeshParams first_grid;
  first_grid.grid_tries = 1;
  const RemeshResult unmoved = remesh_part(model, shells, {}, first_grid);
  ASSERT_TRUE(unmoved.status.ok()) << unmoved.status.message;
  EXPECT_LT(double(unmoved.quads) / double(unmoved.quads + unmoved.trias), 0.98);
  EXPECT_FALSE(unmoved.bars_missed.empty());
  EXPECT_EQ(unmoved.grids_tried, 1);

  const RemeshResult r = remesh_part(model, shells);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  std::printf("W1000 part 3: grid moved by (%g, %g, %g) voxel after %d grids: %d quads, %d triangles\n", r.grid_shift.x, r.grid_shift.y,
              r.grid_shift.z, r.grids_tried, r.quads, r.trias);
  EXPECT_DOUBLE_EQ(r.voxel_size, unmoved.voxel_size) << "the element size stays";
  EXPECT_NE(r.grid_shift, glm::dvec3(0.0));
  EXPECT_GE(r.grids_tried, 2);
  EXPECT_TRUE(r.bars_missed.empty()) << r.bars_missed.front();
  // The bars checked here on their own, not through bars_missed.
  EXPECT_GE(double(r.quads) / double(r.quads + r.trias), 0.98);
  EXPECT_EQ(r.out_of_range, r.out_of_range_at_sharp_corners);
  EXPECT_LE(std::max(r.hausdorff_to_original, r.hausdorff_from_original), r.voxel_size);
  EXPECT_LE(r.boundary_distance, 0.5 * r.voxel_size);
  EXPECT_LE(r.feature_distance, 0.5 * r.voxel_size);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings.back().find("grid moved by"), std::string::npos) << r.warnings.back();
  // The shift the result names gives the same mesh again.
  VolumeParams moved;
  moved.grid_shift = r.grid_shift;
  const RemeshResult again = remesh_part(model, shells, moved, first_grid);
  EXPECT_EQ(again.quads, r.quads);
  EXPECT_EQ(again.trias, r.trias);
  EXPECT_EQ(again.grid_shift, r.grid_shift);
}

TEST(Remesh, ISatPart34sStrutMeetsEveryBarAtHalfItsMedianEdge) {
  // ISat part 34 (88 elements): a column of box section on four pointed fins, its top about two
  // median-edge voxels (2.89) wide. At that voxel the box's corners and the fins' tips split
  // quads into triangles on every grid (97.9% quads); half the voxel gives them quads between
  // (refine_quads).
  const io::FeReadResult read = io::read_fe_file(test::shared_data("fe/pynastran__ISat_Dploy_Sm.dat"));
  const std::vector<std::int32_t> shells = test::shells_of_part(read.model, 34);
  ASSERT_EQ(shells.size(), 88u);
  const RemeshResult r = remesh_part(read.model, shells);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  std::printf("ISat part 34: voxel %.3f (from %.3f, %s), %d quads, %d triangles\n", r.voxel_size, r.refined_from, r.refined_because.c_str(),
              r.quads, r.trias);
  EXPECT_NEAR(r.refined_from, 2.893, 0.001);
  EXPECT_DOUBLE_EQ(r.voxel_size, r.refined_from / 2);
  EXPECT_EQ(r.refined_because, "quads under the bar");
  EXPECT_TRUE(r.bars_missed.empty()) << r.bars_missed.front();
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("remeshed at half that voxel"), std::string::npos) << r.warnings[0];

  RemeshParams median;
  median.refine_quads = false;
  const RemeshResult coarse = remesh_part(read.model, shells, {}, median);
  EXPECT_EQ(coarse.refined_from, 0);
  EXPECT_LT(double(coarse.quads) / double(coarse.quads + coarse.trias), 0.98) << "the median edge misses the quads bar";
}

TEST(Remesh, W1000Part15KeepsBothCreasesOfItsChamferAtItsMedianEdge) {
  // W1000 part 15 (676 elements) has a chamfer about 0.8 of its median-edge voxel (8.89) wide
  // near (2855, -1003, -1598): both its creases cross one row of cubes, whose nodes go to one of
  // them; the nodes beside, which no line crosses, go to the other (second-line nodes), so the
  // part meets every bar at its median edge. Before, one crease stayed 0.75 voxel off on every
  // grid and the part was remeshed at half the voxel (refine_creases: 2,456 quads).
  const W1000Part w = w1000_part(15);
  const FeModel& model = w.read.model;
  const std::vector<std::int32_t>& shells = w.shells;
  ASSERT_EQ(shells.size(), 676u);
  const RemeshResult r = remesh_part(model, shells);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  std::printf("W1000 part 15: voxel %.3f, %d quads, %d triangles, %d second-line nodes, creases %.2f voxel\n", r.voxel_size, r.quads,
              r.trias, r.second_line_nodes, r.feature_distance / r.voxel_size);
  EXPECT_NEAR(r.voxel_size, 8.89, 0.01);
  EXPECT_EQ(r.refined_from, 0);
  EXPECT_GT(r.second_line_nodes, 5);
  EXPECT_TRUE(r.bars_missed.empty()) << r.bars_missed.front();
  EXPECT_LE(r.feature_distance, 0.5 * r.voxel_size);
  EXPECT_LE(r.boundary_distance, 0.5 * r.voxel_size);
  EXPECT_LE(std::max(r.hausdorff_to_original, r.hausdorff_from_original), r.voxel_size);
  EXPECT_GE(double(r.quads) / double(r.quads + r.trias), 0.98);
  EXPECT_EQ(r.out_of_range, 0);

  // A voxel the user gives is kept.
  VolumeParams given;
  given.voxel_size = 6.0;
  RemeshParams one_grid;
  one_grid.grid_tries = 1;
  const RemeshResult kept = remesh_part(model, shells, given, one_grid);
  EXPECT_DOUBLE_EQ(kept.voxel_size, 6.0);
  EXPECT_EQ(kept.refined_from, 0);
}

TEST(Remesh, W1000Part12sDuplicateElementIsRemeshedAsOneSurface) {
  // W1000 part 12 holds one quad twice (the same four nodes, two element ids) near (3489, -1058,
  // -1227). Each edge of it is then used three times, a T-joint line, and the sheets remeshed a
  // bubble there: elements 3 units above and below the flat part, a 6-node hole the trim cut, the
  // rim 2.35 voxels off. The duplicate is left out; the part is one flat sheet again.
  const W1000Part w = w1000_part(12);
  const FeModel& model = w.read.model;
  const std::vector<std::int32_t>& shells = w.shells;
  ASSERT_EQ(shells.size(), 285u);
  std::set<std::array<std::int32_t, 4>> corner_sets;
  for (std::int32_t sh : shells) {
    std::array<std::int32_t, 4> c{-1, -1, -1, -1};
    for (int k = 0; k < model.shell_corner_count(std::size_t(sh)); ++k) c[std::size_t(k)] = model.shell_corners(std::size_t(sh))[k];
    std::sort(c.begin(), c.end());
    corner_sets.insert(c);
  }
  ASSERT_EQ(corner_sets.size(), 284u) << "one element is there twice";
  RemeshParams first_grid;
  first_grid.grid_tries = 1;
  const RemeshResult r = remesh_part(model, shells, {}, first_grid);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  std::printf("W1000 part 12: voxel %.3f, %d duplicates, %d T-joint edges, boundary %.2f voxel\n", r.voxel_size, r.duplicate_shells,
              r.t_joint_edges, r.boundary_distance / r.voxel_size);
  EXPECT_NEAR(r.voxel_size, 6.445, 0.01);
  EXPECT_EQ(r.duplicate_shells, 1);
  EXPECT_EQ(r.t_joint_edges, 0);
  EXPECT_EQ(r.holes_closed, 0);
  EXPECT_TRUE(r.bars_missed.empty()) << r.bars_missed.front();
  EXPECT_LE(r.boundary_distance, 0.5 * r.voxel_size) << "2.35 voxels with the bubble";
  EXPECT_LE(std::max(r.hausdorff_to_original, r.hausdorff_from_original), r.voxel_size);
  EXPECT_EQ(r.out_of_range, 0);
  bool said = false;
  for (const auto& w : r.warnings) said = said || w.find("(a duplicate)") != std::string::npos;
  EXPECT_TRUE(said);
  // The new mesh's boundary: one loop.
  std::map<std::pair<std::int32_t, std::int32_t>, int> uses;
  for (const auto& f : r.mesh.faces) {
    const int n = f[3] < 0 ? 3 : 4;
    for (int k = 0; k < n; ++k) ++uses[{std::min(f[k], f[(k + 1) % n]), std::max(f[k], f[(k + 1) % n])}];
  }
  std::map<std::int32_t, std::vector<std::int32_t>> next;
  for (const auto& [e, n] : uses)
    if (n == 1) next[e.first].push_back(e.second), next[e.second].push_back(e.first);
  std::set<std::int32_t> seen;
  int loops = 0;
  for (const auto& [v, unused] : next) {
    if (seen.count(v)) continue;
    ++loops;
    std::vector<std::int32_t> stack{v};
    while (!stack.empty()) {
      const std::int32_t x = stack.back();
      stack.pop_back();
      if (!seen.insert(x).second) continue;
      for (std::int32_t y : next[x]) stack.push_back(y);
    }
  }
  EXPECT_EQ(loops, 1);
}
