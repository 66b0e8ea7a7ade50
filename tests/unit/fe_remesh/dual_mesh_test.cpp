// The dual quad mesh of a distance volume (fe/remesh/dual_mesh): exact quad counts on
// axis-aligned surfaces, nodes on the surface, normals towards positive distance, the boundary put
// back onto the part's rim, nodes snapped to feature lines; rhombus removal (quad_adjust).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "tessera/fe/quality/quality_metrics.hpp"
#include "tessera/fe/remesh/dual_mesh.hpp"
#include "tessera/fe/remesh/quad_adjust.hpp"

using namespace tessera;
using namespace tessera::fe;

namespace {

// Voxels of an nx x ny x nz grid (unit spacing from the origin) holding f(position), every one valid.
template <class F>
DistanceVolume analytic(glm::ivec3 dims, F f) {
  DistanceVolume v(glm::dvec3(0.0), 1.0, dims);
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x) v.set({x, y, z}, float(f(glm::dvec3(x, y, z))));
  return v;
}

glm::dvec3 face_normal(const QuadMesh& m, const std::array<std::int32_t, 4>& f) {
  const glm::dvec3 a = m.nodes[std::size_t(f[0])], b = m.nodes[std::size_t(f[1])], c = m.nodes[std::size_t(f[2])];
  return glm::cross(b - a, c - a);
}

}  // namespace

TEST(DualMesh, APlaneGivesOneQuadPerInnerGridEdgeItCuts) {
  const DistanceVolume v = analytic({10, 12, 4}, [](const glm::dvec3& p) { return p.z - 1.3; });
  const DualMeshResult r = extract_dual_mesh(v);
  // The plane cuts the z-edges from k = 1 to 2; the four cubes round such an edge exist for
  // 1 <= i <= 8, 1 <= j <= 10.
  EXPECT_EQ(r.mesh.faces.size(), 8u * 10u);
  EXPECT_EQ(r.mesh.nodes.size(), 9u * 11u);
  for (const auto& p : r.mesh.nodes) EXPECT_NEAR(p.z, 1.3, 1e-6);
  for (const auto& f : r.mesh.faces) {
    EXPECT_GE(f[3], 0);
    EXPECT_GT(face_normal(r.mesh, f).z, 0) << "normals towards positive distance";
  }
  EXPECT_EQ(boundary_edges(r.mesh).size(), std::size_t(2 * (8 + 10)));
}

TEST(DualMesh, TheMeshOvershootsTheRimAndIsTrimmedOnIt) {
  // A plate z = 1.3 over x in [0, 6.2]: voxels x = 7, 8 beyond the rim (the tangent plane's
  // distance, as rim_extension gives them), x = 9 invalid.
  DistanceVolume v(glm::dvec3(0.0), 1.0, {10, 8, 4});
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x <= 8; ++x) v.set({x, y, z}, float(z - 1.3), x >= 7);
  // The part's rim: x = 6.2, and where the test grid ends (the mesh's own ends at 0.5 and 6.5 in y, 0.5 in x).
  v.boundary_segments.push_back({glm::dvec3(6.2, -1, 1.3), glm::dvec3(6.2, 9, 1.3)});
  v.boundary_segments.push_back({glm::dvec3(0.5, -1, 1.3), glm::dvec3(0.5, 9, 1.3)});
  v.boundary_segments.push_back({glm::dvec3(-1, 0.5, 1.3), glm::dvec3(9, 0.5, 1.3)});
  v.boundary_segments.push_back({glm::dvec3(-1, 6.5, 1.3), glm::dvec3(9, 6.5, 1.3)});
  const DualMeshResult r = extract_dual_mesh(v);
  // Before the trim the nodes run to x = 7.5 (the last cube with all corners valid). The column
  // at 6.5 is within half a voxel of the rim and moves onto it; the one at 7.5 is beyond, so its
  // row of quads (no node left inside) goes.
  EXPECT_EQ(r.mesh.faces.size(), 6u * 6u);
  double max_x = 0;  // away from the corners (without feature corners given, those stay on the y rims)
  for (const auto& p : r.mesh.nodes)
    if (p.y > 0.6 && p.y < 6.4) max_x = std::max(max_x, p.x);
  EXPECT_NEAR(max_x, 6.2, 1e-6) << "the boundary on the part's rim";
  EXPECT_EQ(r.boundary_nodes, 4 * 7 - 4 + 0);  // every boundary node is on the rim (moved or already there)
  EXPECT_EQ(r.rim_skipped, 6);  // the row beyond the rim
  EXPECT_NEAR(r.max_boundary_move, 0.3, 1e-6);
  for (const auto& f : r.mesh.faces) {
    ASSERT_GE(f[3], 0);
    EXPECT_GT(face_normal(r.mesh, f).z, 0) << "no element turned over";
  }
}

TEST(DualMesh, AnOrientationSeamGivesNoQuads) {
  // Two sheets at z = 1.3 oriented against each other, meeting at x = 4.5: the signed distance
  // jumps from +d to -d across x = 4.5 away from the sheets, which is no crossing of a surface.
  const DistanceVolume v = analytic({10, 6, 6}, [](const glm::dvec3& p) { return (p.x < 4.5 ? 1.0 : -1.0) * (p.z - 1.3); });
  const DualMeshResult r = extract_dual_mesh(v);
  for (const auto& p : r.mesh.nodes) EXPECT_NEAR(p.z, 1.3, 0.51) << "no wall at the seam";
  EXPECT_GE(r.mesh.faces.size(), 2u * 3u * 4u);  // each sheet's quads stay
}

TEST(DualMesh, NodesInFeatureCellsMoveOntoTheLine) {
  // A crease: z = |x - 4.5| - ... a V along x = 4.5 (distance approximated by the vertical offset).
  DistanceVolume v = analytic({10, 6, 8}, [](const glm::dvec3& p) { return (p.z - 3.2) - 0.5 * std::abs(p.x - 4.5); });
  v.feature_segments.push_back({glm::dvec3(4.5, -1, 3.2), glm::dvec3(4.5, 7, 3.2)});
  for (int y = 0; y < 6; ++y)
    for (int z = 2; z <= 3; ++z) v.mark_feature({4, y, z}, 0);
  const DualMeshResult r = extract_dual_mesh(v);
  EXPECT_GT(r.feature_nodes, 0);
  int on_line = 0;
  for (const auto& p : r.mesh.nodes) on_line += std::abs(p.x - 4.5) < 1e-9 && std::abs(p.z - 3.2) < 1e-9;
  EXPECT_EQ(on_line, r.feature_nodes);
}

TEST(DualMesh, ALineAlongACellFaceTakesOneRowOfNodes) {
  // A crease along x = 4 (a voxel plane): the cells on both sides are marked. Only the nearer
  // node of each pair across the line moves onto it; the other stays, so no element collapses.
  DistanceVolume v = analytic({9, 6, 8}, [](const glm::dvec3& p) { return (p.z - 3.3) - 0.25 * std::abs(p.x - 4.0); });
  v.feature_segments.push_back({glm::dvec3(4.0, -1, 3.3), glm::dvec3(4.0, 7, 3.3)});
  for (int y = 0; y < 6; ++y)
    for (int z = 2; z <= 3; ++z)
      for (int x = 3; x <= 4; ++x) v.mark_feature({x, y, z}, 0);
  const DualMeshResult r = extract_dual_mesh(v);
  EXPECT_EQ(r.feature_nodes, 5) << "one node per row of cubes along the line (y = 0.5 .. 4.5)";
  for (std::size_t a = 0; a < r.mesh.nodes.size(); ++a)
    for (std::size_t b = a + 1; b < r.mesh.nodes.size(); ++b) EXPECT_GT(glm::length(r.mesh.nodes[a] - r.mesh.nodes[b]), 0.4);
  for (const auto& f : r.mesh.faces) EXPECT_GT(glm::length(face_normal(r.mesh, f)), 0.1) << "no collapsed element";
}

TEST(DualMesh, TwoLinesThroughOneRowOfCubesEachGetARowOfNodes) {
  // A plate at z = 3.3 with two lines along y at x = 4.1 and 4.95 (a chamfer 0.85 voxel wide),
  // both through the cubes x = 4: their node goes to the nearer line (4.1), and the nodes of the
  // next column (x = 5.5), which no line crosses, to the other. Without that the line at 4.95 has
  // no node within half a voxel.
  DistanceVolume v = analytic({9, 6, 8}, [](const glm::dvec3& p) { return p.z - 3.3; });
  v.feature_segments.push_back({glm::dvec3(4.1, -1, 3.3), glm::dvec3(4.1, 7, 3.3)});
  v.feature_segments.push_back({glm::dvec3(4.95, -1, 3.3), glm::dvec3(4.95, 7, 3.3)});
  for (int y = 0; y < 6; ++y) v.mark_feature({4, y, 3}, 0), v.mark_feature({4, y, 3}, 1);
  const DualMeshResult r = extract_dual_mesh(v);
  EXPECT_EQ(r.second_line_nodes, 5) << "one per row of cubes (y = 0.5 .. 4.5)";
  EXPECT_EQ(r.feature_nodes, 10);
  int first = 0, second = 0;
  for (const auto& p : r.mesh.nodes) first += std::abs(p.x - 4.1) < 1e-9, second += std::abs(p.x - 4.95) < 1e-9;
  EXPECT_EQ(first, 5);
  EXPECT_EQ(second, 5);
  for (const auto& f : r.mesh.faces) EXPECT_GT(face_normal(r.mesh, f).z, 0.1) << "no element collapsed or turned over";
}

TEST(QuadAdjust, ARegularGridKeepsEveryQuad) {
  QuadMesh m;
  for (int j = 0; j <= 5; ++j)
    for (int i = 0; i <= 5; ++i) m.nodes.push_back({double(i), double(j), 0.0});
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) m.faces.push_back({j * 6 + i, j * 6 + i + 1, (j + 1) * 6 + i + 1, (j + 1) * 6 + i});
  std::vector<char> rim;
  const std::vector<int> degree = node_degrees(m, &rim);
  EXPECT_EQ(degree[std::size_t(2 * 6 + 2)], 4);
  EXPECT_TRUE(rim[0]);
  EXPECT_FALSE(rim[std::size_t(2 * 6 + 2)]);
  EXPECT_EQ(remove_rhombi(m), 0);
  EXPECT_EQ(m.faces.size(), 25u);
}

// Thesis Fig. 2.8: a 4 x 4 grid whose centre node is split in two (a, c) with a rhombus a, S, c, N
// between them: a and c have degree 3, N and S degree 5. Removal contracts a-c: 16 quads, every
// inner node of degree 4 again, the merged node at the old centre.
TEST(QuadAdjust, ARhombusInAGridCollapsesToFourQuadsOfOneOrientation) {
  QuadMesh m;
  auto id = [](int i, int j) { return std::int32_t(j * 5 + i); };
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i) m.nodes.push_back({double(i), double(j), 0.0});
  const std::int32_t a = id(2, 2);  // the centre becomes a, moved left; c is new, right of it
  m.nodes[std::size_t(a)] = {1.6, 2.0, 0.0};
  const std::int32_t c = std::int32_t(m.nodes.size());
  m.nodes.push_back({2.4, 2.0, 0.0});
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i)
      if (!((i == 1 || i == 2) && (j == 1 || j == 2))) m.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  const std::int32_t N = id(2, 3), S = id(2, 1), W = id(1, 2), E = id(3, 2), NW = id(1, 3), NE = id(3, 3), SW = id(1, 1), SE = id(3, 1);
  m.faces.push_back({SW, S, a, W});
  m.faces.push_back({S, SE, E, c});
  m.faces.push_back({c, E, NE, N});
  m.faces.push_back({W, a, N, NW});
  m.faces.push_back({a, S, c, N});  // the rhombus
  std::vector<char> rim;
  std::vector<int> degree = node_degrees(m, &rim);
  ASSERT_EQ(degree[std::size_t(a)], 3);
  ASSERT_EQ(degree[std::size_t(c)], 3);
  ASSERT_EQ(degree[std::size_t(N)], 5);
  EXPECT_EQ(remove_rhombi(m), 1);
  EXPECT_EQ(m.faces.size(), 16u);
  degree = node_degrees(m, &rim);
  for (std::size_t v = 0; v < m.nodes.size(); ++v) {
    if (rim[v]) continue;
    EXPECT_EQ(degree[v], 4) << "node at " << m.nodes[v].x << " " << m.nodes[v].y;
  }
  bool centre = false;
  for (const auto& p : m.nodes) centre = centre || glm::length(p - glm::dvec3(2, 2, 0)) < 1e-12;
  EXPECT_TRUE(centre) << "the contracted diagonal's midpoint";
  EXPECT_EQ(m.nodes.size(), 25u);
}

TEST(QuadAdjust, TrianglePairsBecomeQuadsOnlyOfFeShape) {
  QuadMesh m;
  m.nodes = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0.05, 0}, {2, -0.05, 0}};
  m.faces = {{0, 1, 2, -1}, {0, 2, 3, -1}};  // a unit square along its diagonal
  EXPECT_EQ(pair_triangles(m), 1);
  ASSERT_EQ(m.faces.size(), 1u);
  EXPECT_GE(m.faces[0][3], 0);
  const glm::dvec3 n = face_normal(m, m.faces[0]);
  EXPECT_GT(n.z, 0) << "the quad keeps the triangles' orientation";
  std::set<std::int32_t> corners(m.faces[0].begin(), m.faces[0].end());
  EXPECT_EQ(corners, (std::set<std::int32_t>{0, 1, 2, 3}));
  // A pair whose quad would have a corner near 180 degrees stays two triangles.
  QuadMesh flat;
  flat.nodes = {{0, 0, 0}, {1, 0.02, 0}, {2, 0, 0}, {1, 1, 0}};
  flat.faces = {{0, 1, 3, -1}, {1, 2, 3, -1}};
  EXPECT_EQ(pair_triangles(flat), 0);
  EXPECT_EQ(flat.faces.size(), 2u);
}

namespace {

// What pair_triangles_through_quads must keep of a flat mesh in z = 0: its area (signed, so
// orientation too), its boundary, every edge in at most two faces.
struct FlatFigures {
  double area = 0;
  std::set<std::pair<std::int32_t, std::int32_t>> boundary;
};
FlatFigures flat_figures(const QuadMesh& m) {
  FlatFigures out;
  std::map<std::pair<std::int32_t, std::int32_t>, int> uses;
  for (const auto& f : m.faces) {
    const int n = f[3] < 0 ? 3 : 4;
    for (int k = 0; k < n; ++k) {
      const glm::dvec3 a = m.nodes[std::size_t(f[std::size_t(k)])], b = m.nodes[std::size_t(f[std::size_t((k + 1) % n)])];
      out.area += 0.5 * (a.x * b.y - b.x * a.y);
      ++uses[{std::min(f[std::size_t(k)], f[std::size_t((k + 1) % n)]), std::max(f[std::size_t(k)], f[std::size_t((k + 1) % n)])}];
    }
  }
  for (const auto& [e, n] : uses) {
    EXPECT_LE(n, 2) << "edge " << e.first << "-" << e.second << " in " << n << " faces";
    if (n == 1) out.boundary.insert(e);
  }
  return out;
}

// Every face a quad of FE shape turning as +z.
void expect_quads_of_fe_shape(const QuadMesh& m) {
  for (const auto& f : m.faces) {
    ASSERT_GE(f[3], 0) << "a triangle is left";
    const ElementQuality q = quad_quality({m.nodes[std::size_t(f[0])], m.nodes[std::size_t(f[1])], m.nodes[std::size_t(f[2])], m.nodes[std::size_t(f[3])]});
    EXPECT_GE(q.min_angle_deg, 30);
    EXPECT_LE(q.max_angle_deg, 150);
    EXPECT_LE(q.warping_deg, 20);
    for (int k = 0; k < 4; ++k) {
      const glm::dvec3 p = m.nodes[std::size_t(f[std::size_t(k)])];
      const glm::dvec3 c = glm::cross(p - m.nodes[std::size_t(f[std::size_t((k + 3) % 4)])], m.nodes[std::size_t(f[std::size_t((k + 1) % 4)])] - p);
      EXPECT_GT(c.z, 0) << "every corner turns as the old elements";
    }
  }
}

}  // namespace

// A rim row (the rim along y = 0) round rim node m: triangle, the inner quad at m, triangle. Their
// hexagon splits at m into two quads, each with one rim edge; no node moves.
TEST(QuadAdjust, TwoRimTrianglesAndTheQuadBetweenBecomeTwoQuads) {
  QuadMesh m;
  m.nodes = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0},   // a0 a1 m a3 a4 on the rim
             {0, 1, 0}, {1.3, 1, 0}, {2, 1.3, 0}, {2.7, 1, 0}, {4, 1, 0}};  // x0 x y z z4
  m.faces = {{0, 1, 6, 5}, {1, 2, 6, -1}, {2, 8, 7, 6}, {2, 3, 8, -1}, {3, 4, 9, 8}};
  const FlatFigures before = flat_figures(m);
  const std::vector<glm::dvec3> nodes = m.nodes;
  EXPECT_EQ(pair_triangles(m), 0) << "the triangles share no edge";
  EXPECT_EQ(pair_triangles_through_quads(m), 1);
  EXPECT_EQ(m.faces.size(), 4u);
  expect_quads_of_fe_shape(m);
  const FlatFigures after = flat_figures(m);
  EXPECT_NEAR(after.area, before.area, 1e-12);
  EXPECT_EQ(after.boundary, before.boundary);
  EXPECT_EQ(m.nodes, nodes) << "every node on the boundary stays";
  // Along a straight rim, triangle, rim quad, triangle: any split puts two rim edges (a 180-degree
  // corner) into one quad, so they stay.
  QuadMesh row;
  row.nodes = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {0.5, 1, 0}, {2.5, 1, 0}};
  row.faces = {{0, 1, 4, -1}, {1, 2, 5, 4}, {2, 3, 5, -1}};
  const auto faces = row.faces;
  EXPECT_EQ(pair_triangles_through_quads(row), 0);
  EXPECT_EQ(row.faces, faces);
}

// The staircase a rim crossing the grid diagonally leaves (the beer can's bottom): triangle T1,
// rim quad R, the inner quad Q below it, triangle T2 (a unit grid inside, the rim from (0, 3) down
// to (2, -1)). Their octagon has straight runs at inner nodes (0, 1), (0, 2) and (1, 0): it splits
// into three quads, one rim edge each, once those nodes move off the runs (their other elements
// checked as well).
TEST(QuadAdjust, RimTrianglesTwoQuadsApartMeetThroughTheStaircase) {
  QuadMesh m;
  m.nodes = {{0, 3, 0}, {0.78, 1.92, 0}, {1.25, 1.2, 0}, {1.95, 0, 0}, {2, -1, 0},  // 0-4 the rim
             {1, 0, 0}, {0, 0, 0}, {0, 1, 0}, {0, 2, 0},                              // 5-8 p5 p6 p7 p8
             {-1, -1, 0}, {0, -1, 0}, {1, -1, 0}, {-1, 0, 0}, {-1, 1, 0}, {-1, 2, 0}, {-1, 3, 0}};  // 9-15
  m.faces = {{8, 1, 0, -1},  {7, 2, 1, 8},    {6, 5, 2, 7},    {5, 3, 2, -1},               // T1 R Q T2
             {12, 6, 7, 13}, {13, 7, 8, 14},  {14, 8, 0, 15},                               // the column left
             {9, 10, 6, 12}, {10, 11, 5, 6},  {11, 4, 3, 5}};                               // the row below
  const FlatFigures before = flat_figures(m);
  const std::vector<glm::dvec3> nodes = m.nodes;
  EXPECT_EQ(pair_triangles_through_quads(m), 1);
  EXPECT_EQ(m.faces.size(), 9u);
  expect_quads_of_fe_shape(m);
  const FlatFigures after = flat_figures(m);
  EXPECT_NEAR(after.area, before.area, 1e-12);
  EXPECT_EQ(after.boundary, before.boundary);
  for (std::size_t v = 0; v < nodes.size(); ++v) {
    if (v < 5 || v > 8) {
      EXPECT_EQ(m.nodes[v], nodes[v]) << "boundary node " << v << " stays";
    }
    EXPECT_EQ(m.nodes[v].z, 0) << "nodes move in the mesh's plane";
  }
  EXPECT_NE(m.nodes[8], nodes[8]) << "the straight run at (0, 2) bends (out of the quad now flat there)";
}

TEST(QuadAdjust, AnEdgeOfAlmostNoLengthInABadQuadIsCollapsed) {
  // Quad 0 has nodes 0 and 3 0.01 apart (both snapped onto one corner): corners of 0.6, 179.4
  // and two good ones. It becomes the triangle without that edge, as does quad 1, which shares
  // the edge; the tiny square 2, of good shape, stays a quad.
  QuadMesh mesh;
  mesh.nodes = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0, 0.01, 0}, {-1, 0.5, 0}, {-1, -0.5, 0},
                {5, 5, 0}, {5.01, 5, 0}, {5.01, 5.01, 0}, {5, 5.01, 0}};
  mesh.faces = {{0, 1, 2, 3}, {5, 0, 3, 4}, {6, 7, 8, 9}};
  EXPECT_EQ(collapse_short_edges(mesh, 0.1), 1);
  ASSERT_EQ(mesh.faces.size(), 3u);
  EXPECT_EQ(mesh.faces[0][3], -1) << "the bad quad is a triangle";
  EXPECT_EQ(mesh.faces[1][3], -1) << "its neighbour shared the edge";
  EXPECT_GE(mesh.faces[2][3], 0) << "a small quad of good shape stays";
  EXPECT_EQ(mesh.nodes.size(), 9u);
  const ElementQuality q = tria_quality({mesh.nodes[std::size_t(mesh.faces[0][0])], mesh.nodes[std::size_t(mesh.faces[0][1])],
                                         mesh.nodes[std::size_t(mesh.faces[0][2])]});
  EXPECT_GT(q.min_angle_deg, 50);
  EXPECT_EQ(collapse_short_edges(mesh, 0.1), 0) << "nothing left to collapse";
}

TEST(QuadAdjust, AQuadFoldedFlatOntoALineLosesItsDiagonal) {
  // Quad 0, 1, 2, 3 has its opposite corners 1 and 3 0.004 apart, all four nearly on the line
  // y = 0 (corners of 0 and 180 degrees, as the stitch left one at ISat part 2's T-joint corner).
  // Its diagonal collapses and it goes; the quads above and below keep four corners each, now
  // sharing the edges 0-1 and 1-2.
  QuadMesh mesh;
  mesh.nodes = {{-1, 0, 0}, {0, 0.002, 0}, {1, 0, 0}, {0, -0.002, 0}, {-1, 1, 0}, {1, 1, 0}, {-1, -1, 0}, {1, -1, 0}};
  mesh.faces = {{0, 3, 2, 1}, {0, 1, 5, 4}, {1, 2, 5, -1}, {0, 6, 7, 3}, {3, 7, 2, -1}};
  EXPECT_EQ(collapse_short_edges(mesh, 0.1), 1);
  ASSERT_EQ(mesh.faces.size(), 4u);
  EXPECT_EQ(mesh.nodes.size(), 7u);
  std::map<std::pair<int, int>, int> directed;
  for (const auto& f : mesh.faces)
    for (int k = 0; k < corner_count(f); ++k) ++directed[{f[k], f[(k + 1) % corner_count(f)]}];
  for (const auto& [e, n] : directed) EXPECT_EQ(n, 1) << "edge " << e.first << "-" << e.second << " twice in one direction";
  for (const auto& f : mesh.faces) EXPECT_GT(std::abs(face_normal(mesh, f).z), 0.1) << "no flat element left";
}

// The boundary edges of a mesh of quads only, each edge used once in each direction at most
// (faces oriented alike); -1 where an element is no quad.
int quad_rim_edges(const QuadMesh& mesh) {
  std::map<std::pair<std::int32_t, std::int32_t>, int> directed;
  for (const auto& f : mesh.faces) {
    if (f[3] < 0) return ADD_FAILURE() << "an element is no quad", -1;
    for (int k = 0; k < 4; ++k) ++directed[{f[std::size_t(k)], f[std::size_t((k + 1) % 4)]}];
  }
  int boundary = 0;
  for (const auto& [e, n] : directed) {
    EXPECT_EQ(n, 1) << "an edge twice in one direction: faces turned over";
    if (!directed.count({e.second, e.first})) ++boundary;
  }
  return boundary;
}

TEST(QuadAdjust, ATriangleAlonePairsWithTheRimThroughTheQuadsBetween) {
  // Triangle 0 1 2 and the quads 1 3 4 2, 3 5 6 4 beyond it: seven boundary edges, odd, so no
  // pairing of triangles alone gives all quads. The strip from the triangle's edge 1-2 to the rim
  // edge 5-6 splits down the middle: three quads become five, the triangle a quad, and the rim
  // gets a node. Every edge is used once or twice, in opposite directions where twice.
  QuadMesh mesh;
  mesh.nodes = {{0, 0.5, 0}, {1, 0, 0}, {1, 1, 0}, {2, 0, 0}, {2, 1, 0}, {3, 0, 0}, {3, 1, 0}};
  mesh.faces = {{0, 1, 2, -1}, {1, 3, 4, 2}, {3, 5, 6, 4}};
  EXPECT_FALSE(pair_triangle_with_rim(mesh, 1)) << "face 1 is no triangle";
  ASSERT_TRUE(pair_triangle_with_rim(mesh, 0));
  EXPECT_EQ(mesh.faces.size(), 5u);
  EXPECT_EQ(mesh.nodes.size(), 10u);
  EXPECT_EQ(quad_rim_edges(mesh), 8);
  // The rim node lies in the middle of the old rim edge 5-6; the triangle's new node on its old
  // edge 1-2 (a straight corner, for the shape repair to move).
  EXPECT_NEAR(glm::length(mesh.nodes.back() - glm::dvec3(3, 0.5, 0)), 0, 1e-12);
  EXPECT_NEAR(glm::length(mesh.nodes[7] - glm::dvec3(1, 0.5, 0)), 0, 1e-12);
  EXPECT_EQ(pair_triangles_with_rim(mesh), 0) << "no triangle left";
}

TEST(QuadAdjust, AStripToTheRimSplitsAFlangeOneElementHighOnTheWay) {
  // The triangle 0 1 2 and quads 1 3 4 2, 3 5 6 4 as above, with a flange one element high
  // standing on edge 3-4 (a T-joint line: three elements share it), its top 7-8 a rim. The strip
  // goes on across the line in the quad of the sheet's plane; the flange is split too, from the
  // node on its foot to one in the middle of its top.
  QuadMesh mesh;
  mesh.nodes = {{0, 0.5, 0}, {1, 0, 0}, {1, 1, 0}, {2, 0, 0}, {2, 1, 0}, {3, 0, 0}, {3, 1, 0}, {2, 0, 1}, {2, 1, 1}};
  mesh.faces = {{0, 1, 2, -1}, {1, 3, 4, 2}, {3, 5, 6, 4}, {4, 3, 7, 8}};
  ASSERT_TRUE(pair_triangle_with_rim(mesh, 0));
  EXPECT_EQ(mesh.faces.size(), 7u) << "the triangle a quad, two strip quads and the flange each two";
  for (const auto& f : mesh.faces) EXPECT_GE(f[3], 0) << "every element a quad";
  EXPECT_EQ(mesh.nodes.size(), 13u);
  // The node on the line is a corner of both strip halves on each side and both flange halves.
  const auto at = [&](const glm::dvec3& p) {
    for (std::size_t v = 0; v < mesh.nodes.size(); ++v)
      if (glm::length(mesh.nodes[v] - p) < 1e-12) return std::int32_t(v);
    return std::int32_t(-1);
  };
  const std::int32_t foot = at({2, 0.5, 0}), top = at({2, 0.5, 1});
  ASSERT_GE(foot, 0);
  ASSERT_GE(top, 0) << "the flange's top has a node in its middle";
  int at_foot = 0, at_top = 0;
  for (const auto& f : mesh.faces) {
    at_foot += std::count(f.begin(), f.end(), foot);
    at_top += std::count(f.begin(), f.end(), top);
  }
  EXPECT_EQ(at_foot, 6);
  EXPECT_EQ(at_top, 2);
  EXPECT_EQ(pair_triangles_with_rim(mesh), 0) << "no triangle left";
}

TEST(QuadAdjust, AStripBetweenTwoTrianglesMakesBothQuads) {
  // Triangles 0 1 2 and 3 5 4 with the quad 1 3 4 2 between: the strip from the first ends at
  // the second, which takes the node on edge 3-4; no rim node is added.
  QuadMesh mesh;
  mesh.nodes = {{0, 0.5, 0}, {1, 0, 0}, {1, 1, 0}, {2, 0, 0}, {2, 1, 0}, {3, 0.5, 0}};
  mesh.faces = {{0, 1, 2, -1}, {1, 3, 4, 2}, {3, 5, 4, -1}};
  ASSERT_TRUE(pair_triangle_with_rim(mesh, 0));
  EXPECT_EQ(mesh.faces.size(), 4u);
  EXPECT_EQ(mesh.nodes.size(), 8u);
  EXPECT_EQ(quad_rim_edges(mesh), 6) << "the rim as it was";
}

TEST(QuadAdjust, ASmallHoleInsideIsClosedByQuadsAndTheRimLoopIsLeft) {
  // A 4 x 4 plate of unit quads without the two quads (1..3, 1..2): a hole of 6 nodes inside, the
  // rim a loop of 16. The hole closes by two quads of the same orientation as the plate, every
  // edge inside then used twice in opposite directions; the rim, longer than 8 nodes, stays.
  QuadMesh mesh;
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i) mesh.nodes.push_back({double(i), double(j), 0});
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i)
      if (!(j == 1 && (i == 1 || i == 2))) mesh.faces.push_back({j * 5 + i, j * 5 + i + 1, (j + 1) * 5 + i + 1, (j + 1) * 5 + i});
  ASSERT_EQ(mesh.faces.size(), 14u);
  QuadMesh refused = mesh;
  EXPECT_EQ(close_small_holes(refused, 8, [](std::span<const glm::dvec3>) { return false; }), 0) << "the part's own hole stays";
  EXPECT_EQ(refused.faces.size(), 14u);
  std::size_t asked = 0;
  EXPECT_EQ(close_small_holes(mesh, 8, [&](std::span<const glm::dvec3> loop) { return asked = loop.size(), true; }), 1);
  EXPECT_EQ(asked, 6u) << "only the loop of up to 8 nodes is asked about";
  ASSERT_EQ(mesh.faces.size(), 16u);
  EXPECT_GE(mesh.faces[14][3], 0);
  EXPECT_GE(mesh.faces[15][3], 0);
  std::map<std::pair<int, int>, int> directed;
  for (const auto& f : mesh.faces)
    for (int k = 0; k < 4; ++k) ++directed[{f[k], f[(k + 1) % 4]}];
  int rim = 0;
  for (const auto& [e, n] : directed) {
    EXPECT_EQ(n, 1) << "edge " << e.first << "-" << e.second << " twice in one direction";
    if (!directed.count({e.second, e.first})) ++rim;
  }
  EXPECT_EQ(rim, 16) << "only the plate's rim is left open";
  for (std::size_t f = 14; f < 16; ++f) {
    const auto& q = mesh.faces[f];
    const ElementQuality e = quad_quality({mesh.nodes[std::size_t(q[0])], mesh.nodes[std::size_t(q[1])], mesh.nodes[std::size_t(q[2])], mesh.nodes[std::size_t(q[3])]});
    EXPECT_NEAR(e.min_angle_deg, 90, 1e-9) << "the two unit squares, not a fan across the hole";
  }
}

TEST(QuadAdjust, ASlitCutThroughThePartIsBridgedByQuadsOfTheMeshsOrientation) {
  // A plate of 5 x 3 unit quads (normal +z) without the two upper quads of its middle column: a
  // slit one wide and two deep, open at the top. Where the part lies there (the predicate), two
  // quads bridge it, one a pass, and the plate is whole; where not, it stays open.
  QuadMesh mesh;
  for (int y = 0; y <= 3; ++y)
    for (int x = 0; x <= 5; ++x) mesh.nodes.push_back({x, y, 0});
  const auto n = [](int x, int y) { return std::int32_t(6 * y + x); };
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x)
      if (x != 2 || y == 0) mesh.faces.push_back({n(x, y), n(x + 1, y), n(x + 1, y + 1), n(x, y + 1)});
  QuadMesh refused = mesh;
  const auto never = [](const glm::dvec3&, const glm::dvec3&, const glm::dvec3&, const glm::dvec3&) { return false; };
  EXPECT_EQ(bridge_rim_slits(refused, 1.25, never), 0);
  EXPECT_EQ(refused.faces.size(), 13u);
  int asked = 0;
  const auto inside_the_plate = [&](const glm::dvec3& b, const glm::dvec3& a, const glm::dvec3& d, const glm::dvec3& c) {
    ++asked;
    const glm::dvec3 mid = 0.25 * (a + b + c + d);
    return mid.x > 2 && mid.x < 3 && mid.y > 1 && mid.y < 3;
  };
  EXPECT_EQ(bridge_rim_slits(mesh, 1.25, inside_the_plate), 2);
  EXPECT_GT(asked, 0);
  ASSERT_EQ(mesh.faces.size(), 15u);
  std::map<std::pair<int, int>, int> directed, undirected;
  for (const auto& f : mesh.faces)
    for (int k = 0; k < 4; ++k) ++directed[{f[k], f[(k + 1) % 4]}], ++undirected[{std::min(f[k], f[(k + 1) % 4]), std::max(f[k], f[(k + 1) % 4])}];
  for (const auto& [e, c] : directed) EXPECT_EQ(c, 1) << "edge " << e.first << "-" << e.second << " twice in one direction";
  int rim = 0;
  for (const auto& [e, c] : undirected) rim += c == 1;
  EXPECT_EQ(rim, 16) << "the whole plate's rim, 2 x (5 + 3)";
}

TEST(QuadAdjust, ANotchAtTheRimIsFilledByATriangleOfTheMeshsOrientation) {
  // Three quads round node b = (0.5, 1): the rim runs a -> b -> c (a = (0, 0), c = (1, 0)), so b
  // is a notch one unit into the part. The triangle b, a, c fills it, every inner edge then used
  // twice in opposite directions; a predicate saying no leaves it.
  QuadMesh mesh;
  mesh.nodes = {{-1, 0, 0}, {0, 0, 0}, {0.5, 1, 0}, {-1, 1, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0.5, 2, 0}};
  mesh.faces = {{0, 1, 2, 3}, {2, 4, 5, 6}, {3, 2, 6, 7}};
  QuadMesh refused = mesh;
  EXPECT_EQ(fill_rim_notches(refused, [](const glm::dvec3&, const glm::dvec3&, const glm::dvec3&) { return false; }), 0);
  EXPECT_EQ(refused.faces.size(), 3u);
  glm::dvec3 asked_b(0.0);
  EXPECT_EQ(fill_rim_notches(mesh, [&](const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
              if (b.y > 0.5 && a.y == 0 && c.y == 0) asked_b = b;
              return b.y > 0.5 && a.y == 0 && c.y == 0;
            }),
            1);
  EXPECT_EQ(asked_b, glm::dvec3(0.5, 1, 0));
  ASSERT_EQ(mesh.faces.size(), 4u);
  EXPECT_EQ(mesh.faces[3], (std::array<std::int32_t, 4>{2, 1, 4, -1}));
  std::map<std::pair<int, int>, int> directed;
  for (const auto& f : mesh.faces)
    for (int k = 0; k < corner_count(f); ++k) ++directed[{f[k], f[(k + 1) % corner_count(f)]}];
  for (const auto& [e, n] : directed) EXPECT_EQ(n, 1) << "edge " << e.first << "-" << e.second << " twice in one direction";
  EXPECT_TRUE(directed.count({1, 2}) && directed.count({2, 1})) << "a-b now inside";
  EXPECT_TRUE(directed.count({2, 4}) && directed.count({4, 2})) << "b-c now inside";
}

