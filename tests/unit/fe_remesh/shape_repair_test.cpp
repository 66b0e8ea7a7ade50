// The remesh's last step (fe/remesh/shape_repair): elements outside 30..150 degrees mended by node
// moves that keep free nodes on the part, boundary nodes on its boundary and corners fixed;
// boundary elements over a notch of the part removed; boundary edges cutting across a
// bulge given a node on the boundary (with the pairs split anew: the shark). Elements within the
// limits are left alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tessera/fe/quality/quality_metrics.hpp"
#include "tessera/fe/remesh/remesh.hpp"
#include "tessera/fe/remesh/quad_adjust.hpp"
#include "tessera/fe/remesh/shape_repair.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "fe_test_meshes.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::fe;

namespace {

// The plate's own quads as a face mesh (nodes and faces in the model's order).
QuadMesh mesh_of(const FeModel& m) {
  QuadMesh q;
  for (std::size_t v = 0; v < m.node_count(); ++v) q.nodes.push_back(m.node_position(v));
  for (std::size_t s = 0; s < m.shell_count(); ++s) {
    const auto c = m.shell_corners(s);
    q.faces.push_back({c[0], c[1], c[2], m.shell_corner_count(s) == 4 ? c[3] : -1});
  }
  return q;
}

int out_of_range(const QuadMesh& q) {
  int n = 0;
  for (const auto& f : q.faces) {
    const auto P = [&](int k) { return q.nodes[std::size_t(f[std::size_t(k)])]; };
    const ElementQuality e = f[3] < 0 ? tria_quality({P(0), P(1), P(2)}) : quad_quality({P(0), P(1), P(2), P(3)});
    n += e.min_angle_deg < 30 || e.max_angle_deg > 150;
  }
  return n;
}

}  // namespace

TEST(ShapeRepair, AnInteriorNodeMovesBackOnThePart) {
  const FeModel plate = test::plate_of_quads(6, 6);
  QuadMesh q = mesh_of(plate);
  const std::size_t v = 3 * 7 + 3;  // the middle node
  q.nodes[v] += glm::dvec3(0.75, 0.6, 0.0);
  const int bad = out_of_range(q);
  ASSERT_GE(bad, 2);
  const std::vector<glm::dvec3> before = q.nodes;
  const ShapeRepairResult r = repair_shapes(q, plate, {}, 1.0);
  EXPECT_EQ(r.out_of_range_before, bad);
  EXPECT_EQ(r.out_of_range_after, 0);
  EXPECT_EQ(out_of_range(q), 0);
  EXPECT_EQ(q.faces.size(), 36u) << "node moves only";
  for (const glm::dvec3& p : q.nodes) EXPECT_NEAR(p.z, 0.37, 1e-9) << "on the part";
  // The plate's rim and corners do not move; far from the bad elements nothing does.
  for (std::size_t w = 0; w < q.nodes.size(); ++w) {
    const int i = int(w % 7), j = int(w / 7);
    if (i == 0 || i == 6 || j == 0 || j == 6 || std::max(std::abs(i - 3), std::abs(j - 3)) > 2) {
      EXPECT_EQ(q.nodes[w], before[w]) << "node " << w;
    }
  }
}

TEST(ShapeRepair, BoundaryNodesSlideAlongTheBoundary) {
  // A strip of six quads, both long sides rims: one quad sheared past 150 degrees by moving its
  // nodes along the rims.
  const FeModel strip = test::plate_of_quads(6, 1);
  QuadMesh q = mesh_of(strip);  // nodes 0..6 at y = 0, 7..13 at y = 1
  q.nodes[3].x = 3.95, q.nodes[10].x = 2.05;
  ASSERT_GT(out_of_range(q), 0);
  const ShapeRepairResult r = repair_shapes(q, strip, {}, 1.0);
  EXPECT_EQ(r.out_of_range_after, 0);
  EXPECT_EQ(out_of_range(q), 0);
  EXPECT_DOUBLE_EQ(q.nodes[3].y, 0.0) << "still on its rim";
  EXPECT_DOUBLE_EQ(q.nodes[10].y, 1.0) << "still on its rim";
  for (const glm::dvec3& p : q.nodes) EXPECT_NEAR(p.z, 0.37, 1e-9);
  for (int c : {0, 6, 7, 13}) EXPECT_EQ(q.nodes[std::size_t(c)], strip.node_position(std::size_t(c))) << "corner " << c;
}

TEST(ShapeRepair, AnElementOverANotchOfThePartGoes) {
  // The part: a 6 x 4 plate with a notch of one element in its rim; the mesh covers the notch.
  const FeModel full = test::plate_of_quads(6, 4);
  FeModel notched;
  notched.push_part({.id = 1, .name = "notched"});
  for (std::size_t v = 0; v < full.node_count(); ++v) notched.push_node(std::int64_t(v + 1), full.node_position(v));
  for (std::size_t s = 0; s < full.shell_count(); ++s)
    if (s != 3) {  // the element at x 3..4 on the rim y = 0
      const auto c = full.shell_corners(s);
      notched.push_shell(std::int64_t(s + 1), 0, {c[0], c[1], c[2], c[3]}, "CQUAD4");
    }
  notched.finish_read(nullptr);
  QuadMesh q = mesh_of(full);
  const ShapeRepairResult r = repair_shapes(q, notched, {}, 1.0);
  EXPECT_EQ(r.overhangs_removed, 1);
  EXPECT_EQ(q.faces.size(), 23u);
  EXPECT_EQ(out_of_range(q), 0);
  const RemeshFigures f = measure_remesh(q, notched, {});
  EXPECT_LT(f.boundary_distance, 1e-9) << "the new rim is the notched one";
}

TEST(ShapeRepair, TwoTrianglesBecomeAQuadOnceANodeMoves) {
  // A 4 x 4 plate with quad (1,1)-(2,2) two triangles, their far corner (2,2) pulled in to
  // (1.6,1.6): every element is within 30..150 degrees, the two triangles as one quad are not
  // (157 degrees at that corner), so the pairing refuses them.
  const FeModel plate = test::plate_of_quads(4, 4);
  QuadMesh q = mesh_of(plate);
  const std::int32_t a = 6, b = 7, c = 12, d = 11;  // the quad's corners (1,1) (2,1) (2,2) (1,2)
  ASSERT_EQ(q.faces[5], (std::array<std::int32_t, 4>{a, b, c, d}));
  q.faces[5] = {a, b, c, -1};
  q.faces.push_back({a, c, d, -1});
  q.nodes[std::size_t(c)] = {1.6, 1.6, 0.37};
  ASSERT_EQ(out_of_range(q), 0);
  QuadMesh paired = q;
  ASSERT_EQ(pair_triangles(paired), 0) << "the quad as it lies is out of range";

  const ShapeRepairResult r = repair_shapes(q, plate, {}, 1.0);
  EXPECT_EQ(r.triangles_merged, 1);
  EXPECT_EQ(q.faces.size(), 16u);
  EXPECT_TRUE(std::all_of(q.faces.begin(), q.faces.end(), [](const auto& f) { return f[3] >= 0; })) << "quads only";
  EXPECT_EQ(out_of_range(q), 0);
  for (const glm::dvec3& p : q.nodes) EXPECT_NEAR(p.z, 0.37, 1e-9) << "on the part";
  EXPECT_GT(glm::length(q.nodes[std::size_t(c)] - glm::dvec3(1.6, 1.6, 0.37)), 0.1) << "the corner moved out";
  // Rim nodes may slide along the rim, corners stay.
  for (std::size_t w = 0; w < q.nodes.size(); ++w) {
    const int i = int(w % 5), j = int(w / 5);
    if (i == 0 || i == 4) EXPECT_EQ(q.nodes[w].x, double(i)) << "rim node " << w;
    if (j == 0 || j == 4) EXPECT_EQ(q.nodes[w].y, double(j)) << "rim node " << w;
    if ((i == 0 || i == 4) && (j == 0 || j == 4)) EXPECT_EQ(q.nodes[w], plate.node_position(w)) << "corner " << w;
  }
}

TEST(ShapeRepair, TwoTrianglesAcrossACreaseStayTwo) {
  // The same pair with the plate folded by 60 degrees along their shared edge's line x = y: a
  // quad there would fold across the crease.
  FeModel plate = test::plate_of_quads(4, 4);
  QuadMesh q = mesh_of(plate);
  const auto fold = [](glm::dvec3 p) {
    if (p.y > p.x) {  // the half above the line turns about it
      const glm::dvec3 axis = glm::normalize(glm::dvec3(1, 1, 0));
      const glm::dvec3 o(0, 0, 0.37), r = p - o;
      const glm::dvec3 along = glm::dot(r, axis) * axis, across = r - along;
      const double t = glm::radians(60.0);
      p = o + along + std::cos(t) * across + std::sin(t) * glm::length(across) * glm::dvec3(0, 0, 1);
    }
    return p;
  };
  FeModel folded;
  folded.push_part({.id = 1, .name = "folded"});
  for (std::size_t v = 0; v < plate.node_count(); ++v) folded.push_node(std::int64_t(v + 1), fold(plate.node_position(v)));
  for (std::size_t s = 0; s < plate.shell_count(); ++s) {
    const auto k = plate.shell_corners(s);
    // The quads the line crosses are two triangles along it, in the part and in the mesh.
    if (s % 5 == 0) {
      folded.push_shell(std::int64_t(2 * s + 1), 0, {k[0], k[1], k[2]}, "CTRIA3");
      folded.push_shell(std::int64_t(2 * s + 2), 0, {k[0], k[2], k[3]}, "CTRIA3");
    } else {
      folded.push_shell(std::int64_t(2 * s + 1), 0, {k[0], k[1], k[2], k[3]}, "CQUAD4");
    }
  }
  folded.finish_read(nullptr);
  q = mesh_of(folded);
  const std::size_t before = q.faces.size();
  const ShapeRepairResult r = repair_shapes(q, folded, {}, 1.0);
  EXPECT_EQ(r.triangles_merged, 0);
  EXPECT_EQ(q.faces.size(), before);
}

TEST(ShapeRepair, ElementsWithinTheLimitsStayAsTheyAre) {
  const FeModel plate = test::plate_of_quads(5, 5);
  QuadMesh q = mesh_of(plate);
  q.nodes[8] += glm::dvec3(0.2, -0.15, 0.0);  // within 30..150 still
  const QuadMesh before = q;
  const ShapeRepairResult r = repair_shapes(q, plate, {}, 1.0);
  EXPECT_EQ(r.out_of_range_before, 0);
  EXPECT_EQ(r.nodes_moved, 0);
  EXPECT_EQ(q.nodes, before.nodes);
  EXPECT_EQ(q.faces, before.faces);
}

TEST(ShapeRepair, TheSharkAtItsMedianEdgeMeetsTheIssuesBars) {
  const FeModel m = io::read_fe_file(test::shared_data("fe/cgal__mech-holes-shark.off")).model;
  const RemeshResult r = remesh_part(m, {});
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const double h = r.voxel_size, quads = double(r.quads) / double(r.quads + r.trias);
  std::printf("shark at its median edge %.4f: %d quads, %d triangles (%.1f%%), %d out of range before the repair, %d after, "
              "angles %.1f .. %.1f, Hausdorff %.2f / %.2f voxel, boundary %.2f voxel\n",
              h, r.quads, r.trias, 100 * quads, r.shape_repair.out_of_range_before, r.out_of_range, r.min_angle_deg, r.max_angle_deg,
              r.hausdorff_to_original / h, r.hausdorff_from_original / h, r.boundary_distance / h);
  EXPECT_GE(quads, 0.98);
  EXPECT_EQ(r.out_of_range, 0);
  EXPECT_GE(r.min_angle_deg, 30.0);
  EXPECT_LE(r.max_angle_deg, 150.0);
  EXPECT_LE(r.boundary_distance, 0.5 * h);
  EXPECT_LE(r.hausdorff_to_original, 1.0 * h);
  EXPECT_LE(r.hausdorff_from_original, 1.0 * h);
  EXPECT_GT(r.shape_repair.out_of_range_before, 0) << "the relaxation alone leaves some: the repair is tested here";
  // Its creases are kept (a knot of the triangulation near (0.06, 0.03, -0.1) among them). The
  // edges at slivers where the model was cut (x = 0.5, y = 0.5: 3..10 deg, folded back or
  // standing across the surface) are none, and without that rule they are missed by 0.85 voxel.
  EXPECT_GT(r.feature_edges, 10);
  EXPECT_LE(r.feature_distance, 0.5 * h);
  EXPECT_GT(r.sliver_creases, 10);
  EXPECT_TRUE(bars_missed(r, h).empty()) << bars_missed(r, h).front();
  const RemeshFigures every_triangle = measure_remesh(r.mesh, m, {}, Progress::none(), 30.0, 0.0);
  EXPECT_GT(every_triangle.feature_distance, 0.5 * h);
  EXPECT_EQ(every_triangle.sliver_creases, 0);
}

TEST(RemeshFigures, ElementsOnThePartsOwnSharpCornersAndDegenerateOnesAreCounted) {
  // The part: one triangle of 20, 80 and 80 degrees. Measured against itself its one element is
  // out of range, on the part's own corner of 20 degrees: no mesh keeping the rim does better.
  FeModel wedge;
  wedge.push_part({.id = 1, .name = "wedge"});
  const double h = std::tan(glm::radians(80.0)) * 0.5;
  wedge.push_node(1, {0, 0, 0}), wedge.push_node(2, {1, 0, 0}), wedge.push_node(3, {0.5, h, 0});
  wedge.push_shell(1, 0, {0, 1, 2, -1}, "CTRIA3");
  wedge.finish_read(nullptr);
  QuadMesh tri;
  tri.nodes = {{0, 0, 0}, {1, 0, 0}, {0.5, h, 0}};
  tri.faces = {{0, 1, 2, -1}};
  const RemeshFigures f = measure_remesh(tri, wedge, {});
  EXPECT_EQ(f.out_of_range, 1);
  EXPECT_EQ(f.out_of_range_at_sharp_corners, 1);
  EXPECT_EQ(f.degenerate, 0);
  // A quad of a plate with a corner of about 179 degrees: out of range and degenerate, on no
  // sharp corner of the plate.
  const FeModel plate = test::plate_of_quads(2, 1);
  QuadMesh flat;
  flat.nodes = {{0, 0, 0}, {1, 0, 0}, {2, 0.01, 0}, {0, 1, 0}};
  flat.faces = {{0, 1, 2, 3}};
  const RemeshFigures g = measure_remesh(flat, plate, {});
  EXPECT_EQ(g.out_of_range, 1);
  EXPECT_EQ(g.out_of_range_at_sharp_corners, 0);
  EXPECT_EQ(g.degenerate, 1);
}

TEST(RemeshFigures, BarsMissedNameEachBarWithItsFigure) {
  // A remesh within every bar at voxel 2, then each bar missed alone just past its limit.
  RemeshFigures f;
  f.quads = 98, f.trias = 2;
  f.hausdorff_to_original = f.hausdorff_from_original = 2.0;
  f.boundary_distance = 1.0, f.feature_edges = 5, f.feature_distance = 1.0;
  f.out_of_range = f.out_of_range_at_sharp_corners = 2;
  EXPECT_TRUE(bars_missed(f, 2.0).empty());
  const auto one = [&](auto change, const char* says) {
    RemeshFigures g = f;
    change(g);
    const std::vector<std::string> m = bars_missed(g, 2.0);
    ASSERT_EQ(m.size(), 1u) << says;
    EXPECT_NE(m[0].find(says), std::string::npos) << m[0];
  };
  one([](RemeshFigures& g) { g.trias = 3; }, "quads 97.0% < 98%");
  one([](RemeshFigures& g) { g.out_of_range = 3; }, "1 element outside 30..150 deg");
  one([](RemeshFigures& g) { g.hausdorff_to_original = 2.02; }, "new->old 1.01");
  one([](RemeshFigures& g) { g.hausdorff_from_original = 2.02; }, "old->new 1.01");
  one([](RemeshFigures& g) { g.boundary_distance = 1.1; }, "boundary 0.55");
  one([](RemeshFigures& g) { g.feature_distance = 1.1; }, "creases 0.55");
  RemeshFigures no_creases = f;
  no_creases.feature_edges = 0, no_creases.feature_distance = 9;  // a part without creases has no crease bar
  EXPECT_TRUE(bars_missed(no_creases, 2.0).empty());
  EXPECT_EQ(bars_missed(RemeshFigures{}, 2.0), std::vector<std::string>{"no elements"});
}
