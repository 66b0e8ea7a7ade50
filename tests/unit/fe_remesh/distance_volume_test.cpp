// The signed distance volume of a part (fe/remesh, thesis §2.2.2) against closed-form distances:
// a flat plate (every voxel of the grid against the analytic foot point, sign, cut-off and
// boundary test, with shells given either orientation), an open tube, a fold whose crease marks
// the cells it crosses, the narrow band's memory, bad input, and the shark deck against brute force.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include "fe_test_meshes.hpp"
#include "tessera/fe/features/features.hpp"
#include "tessera/fe/remesh/distance_volume.hpp"
#include "tessera/core/triangle_bvh.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::fe;

namespace {

// nx x ny unit-parameter quads at `at(i, j)`; `reversed(i, j)` gives a quad the other
// orientation; wrap_i closes the grid around in i (a tube).
FeModel grid(int nx, int ny, const std::function<glm::dvec3(int, int)>& at,
             const std::function<bool(int, int)>& reversed = {}, bool wrap_i = false) {
  FeModel m;
  const int part = m.push_part({.id = 1, .name = "grid"});
  const int cols = wrap_i ? nx : nx + 1;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i < cols; ++i) m.push_node(j * cols + i + 1, at(i, j));
  const auto id = [&](int i, int j) { return std::int32_t(j * cols + (wrap_i ? i % nx : i)); };
  int sid = 1;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      std::array<std::int32_t, 4> c{id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)};
      if (reversed && reversed(i, j)) std::swap(c[1], c[3]);
      m.push_shell(sid++, part, c, "CQUAD4");
    }
  m.finish_read(nullptr);
  return m;
}

FeModel plate(int n, const std::function<bool(int, int)>& reversed = {}) {
  return grid(n, n, [](int i, int j) { return glm::dvec3(i, j, 0); }, reversed);
}

// A generic rotation, so lines and planes are oblique to the grid.
glm::dvec3 rotate(const glm::dvec3& p) {
  const double a = 0.5, b = 0.7, c = 0.3;
  const glm::dmat3 rx(1, 0, 0, 0, std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a));
  const glm::dmat3 ry(std::cos(b), 0, -std::sin(b), 0, 1, 0, std::sin(b), 0, std::cos(b));
  const glm::dmat3 rz(std::cos(c), std::sin(c), 0, -std::sin(c), std::cos(c), 0, 0, 0, 1);
  return rz * ry * rx * p;
}

template <class F>
void for_each_voxel(const DistanceVolume& vol, F&& f) {
  const glm::ivec3 d = vol.dims();
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x) f(glm::ivec3(x, y, z), vol.position({x, y, z}), vol.distance({x, y, z}));
}

double cutoff_distance(const DistanceVolume& vol, const VolumeParams& p) { return p.cutoff * vol.voxel_size() * std::numbers::sqrt3; }

// Every voxel of the grid against the plate [0, n]^2 x {0}: the foot point is the clamped
// position; inside the plate the distance is `side` * z, on the rim the voxel is the true distance
// within boundary_angle of the normal, beyond it the plane's distance out to rim_extension and
// invalid farther, and nothing beyond the cut-off.
void check_plate(const DistanceVolumeResult& r, int n, const VolumeParams& p, double side) {
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const double cut = cutoff_distance(r.volume, p), cos_b = std::cos(p.boundary_angle * std::numbers::pi / 180);
  int interior = 0, rim_valid = 0, rim_invalid = 0, above_near_rim = 0, beyond_rim_at_height = 0, ties = 0, extended = 0, extended_either = 0;
  for_each_voxel(r.volume, [&](const glm::ivec3& v, const glm::dvec3& q, std::optional<float> d) {
    const glm::dvec3 foot(std::clamp(q.x, 0.0, double(n)), std::clamp(q.y, 0.0, double(n)), 0.0);
    const double dist = glm::length(q - foot);
    if (std::abs(dist - cut) < 1e-9) return;  // on the cut-off: either answer is right
    if (dist > cut) {
      EXPECT_FALSE(d) << "beyond the cut-off at " << q.x << " " << q.y << " " << q.z;
      return;
    }
    const bool inside = foot.x > 0 && foot.x < n && foot.y > 0 && foot.y < n;
    if (inside) {
      ASSERT_TRUE(d) << "above the plate at " << q.x << " " << q.y << " " << q.z;
      EXPECT_NEAR(*d, side * q.z, 1e-6 * std::max(1.0, std::abs(q.z)));
      ++interior;
      if (q.x > n - 1 || q.x < 1) ++above_near_rim;
      return;
    }
    const double c = std::abs(q.z) / dist;
    if (std::abs(c - cos_b) < 1e-9) {  // exactly at the angle (the grid is symmetric): either answer is right
      ties += !d;
      extended_either += d && r.volume.beyond_rim(v);
      return;
    }
    if (c < cos_b) {
      // Beyond the rim: the tangent plane's distance within rim_extension of the rim (measured in
      // the plane), invalid farther.
      const double past = glm::length(glm::dvec2(q.x - foot.x, q.y - foot.y));
      const double reach = p.rim_extension * r.volume.voxel_size();
      if (std::abs(past - reach) < 1e-9) {  // on the extension's edge: either answer is right
        extended_either += d.has_value();
        return;
      }
      if (past < reach) {
        ASSERT_TRUE(d) << "beyond the rim within the extension at " << q.x << " " << q.y << " " << q.z;
        EXPECT_NEAR(*d, side * q.z, 1e-6 * std::max(1.0, std::abs(q.z)));
        EXPECT_TRUE(r.volume.beyond_rim(v));
        ++extended;
        return;
      }
      EXPECT_FALSE(d) << "beyond the rim and its extension at " << q.x << " " << q.y << " " << q.z;
      ++rim_invalid;
      if (std::abs(q.z) < r.volume.voxel_size() && q.y > 0 && q.y < n) ++beyond_rim_at_height;
    } else {
      ASSERT_TRUE(d) << "over the rim within the angle at " << q.x << " " << q.y << " " << q.z;
      EXPECT_NEAR(*d, side * (q.z > 0 ? dist : -dist), 1e-6 * std::max(1.0, dist));
      ++rim_valid;
    }
  });
  EXPECT_GT(interior, 0);
  EXPECT_GT(above_near_rim, 0);
  EXPECT_GT(rim_valid, 0);
  EXPECT_GT(beyond_rim_at_height, 0);
  EXPECT_GT(extended, 0);
  EXPECT_EQ(r.invalid_boundary, rim_invalid + ties);
  EXPECT_EQ(r.extended, extended + extended_either);
}

TEST(DistanceVolume, PlateDefaultVoxelIsItsEdge) {
  const FeModel m = plate(10);
  const VolumeParams p;
  const auto r = build_distance_volume(m, {}, p);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_DOUBLE_EQ(r.volume.voxel_size(), 1.0);
  EXPECT_EQ(r.shells, 100);
  EXPECT_EQ(r.flipped_shells, 0);
  check_plate(r, 10, p, 1.0);
}

TEST(DistanceVolume, PlateSignedDistanceAndRim) {
  VolumeParams p;
  p.voxel_size = 0.23;
  check_plate(build_distance_volume(plate(10), {}, p), 10, p, 1.0);
  p.boundary_angle = 45;
  check_plate(build_distance_volume(plate(10), {}, p), 10, p, 1.0);
}

TEST(DistanceVolume, PlateWithMixedOrientations) {
  VolumeParams p;
  p.voxel_size = 0.23;
  // Half of the shells turned (checkerboard): the first shell's side wins the tie.
  const auto half = build_distance_volume(plate(10, [](int i, int j) { return (i + j) % 2 == 1; }), {}, p);
  EXPECT_EQ(half.flipped_shells, 50);
  check_plate(half, 10, p, 1.0);
  // All but three turned: the three are flipped, the distance is -z.
  const auto most = build_distance_volume(plate(10, [](int i, int j) { return !(j == 0 && i < 3); }), {}, p);
  EXPECT_EQ(most.flipped_shells, 3);
  check_plate(most, 10, p, -1.0);
  // The sign flips across the plate, in the same place whatever the orientation.
  const glm::dvec3 rel = (glm::dvec3(5.1, 5.1, 0.0) - half.volume.origin()) / 0.23;
  const glm::ivec3 above(int(rel.x), int(rel.y), int(std::ceil(rel.z))), below = above - glm::ivec3(0, 0, 1);
  ASSERT_TRUE(half.volume.distance(above) && half.volume.distance(below));
  EXPECT_GT(*half.volume.distance(above), 0);
  EXPECT_LT(*half.volume.distance(below), 0);
}

TEST(DistanceVolume, OpenTube) {
  const int seg = 64, rows = 16;
  int reversed = 0;
  for (int i = 0; i < seg; ++i)
    for (int j = 0; j < rows; ++j) reversed += (i + 2 * j) % 3 == 0;
  // Every third shell reversed; the tube's side is outward.
  const FeModel m = grid(
      seg, rows,
      [&](int i, int j) {
        const double t = 2 * std::numbers::pi * i / seg;
        return glm::dvec3(std::cos(t), std::sin(t), double(j) / rows);
      },
      [](int i, int j) { return (i + 2 * j) % 3 == 0; }, true);
  VolumeParams p;
  p.size_from = VoxelSizeFrom::shortest_edge;  // the thesis's voxel: the axial edges, 1 / rows
  const auto r = build_distance_volume(m, {}, p);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.flipped_shells, reversed);
  EXPECT_NEAR(r.volume.voxel_size(), 1.0 / rows, 1e-12);
  VolumeParams median;
  const auto rm = build_distance_volume(m, {}, median);
  ASSERT_TRUE(rm.status.ok());
  EXPECT_GT(rm.volume.voxel_size(), r.volume.voxel_size()) << "the default: the median edge, the round ones here";
  const double cut = cutoff_distance(r.volume, p), sagitta = 1 - std::cos(std::numbers::pi / seg);
  int outside_sign = 0, inside_sign = 0, checked = 0;
  for_each_voxel(r.volume, [&](const glm::ivec3&, const glm::dvec3& q, std::optional<float> d) {
    const double radius = std::hypot(q.x, q.y);
    if (q.z < 0.1 || q.z > 0.9) return;  // away from the rims
    if (std::abs(radius - 1) < cut - 0.01) {
      ASSERT_TRUE(d) << "in the band at " << q.x << " " << q.y << " " << q.z;
    }
    if (!d) return;
    EXPECT_NEAR(std::abs(*d), std::abs(radius - 1), sagitta + 1e-6);
    ++checked;
    if (std::abs(radius - 1) < 2 * sagitta) return;
    const int s = *d > 0 ? 1 : -1;
    int& side = radius > 1 ? outside_sign : inside_sign;
    if (!side) side = s;
    EXPECT_EQ(s, side) << "sign at " << q.x << " " << q.y << " " << q.z;
  });
  EXPECT_GT(checked, 1000);
  EXPECT_EQ(outside_sign, 1);  // the majority's normals point outward
  EXPECT_EQ(inside_sign, -1);
}

TEST(DistanceVolume, ClosedBoxSignsAtEdgesAndCorners) {
  // Outward normals, a few shells turned: voxels off the box's edges and corners take their sign
  // from the averaged normals there, and nothing is a boundary.
  FeModel m = test::box_of_quads(4);
  for (std::int32_t s : {0, 5, 17, 40}) {
    auto c = m.shell_corners(s);
    std::swap(c[1], c[3]);
    m.set_shell_corners(s, c);
  }
  VolumeParams p;
  p.voxel_size = 0.07;
  const auto r = build_distance_volume(m, {}, p);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.flipped_shells, 4);
  EXPECT_EQ(r.invalid_boundary, 0);
  EXPECT_TRUE(r.volume.boundary_segments.empty());
  const double cut = cutoff_distance(r.volume, p);
  int outside_corner = 0;
  for_each_voxel(r.volume, [&](const glm::ivec3&, const glm::dvec3& q, std::optional<float> d) {
    const glm::dvec3 out = q - glm::clamp(q, 0.0, 1.0);
    const bool inside = out == glm::dvec3(0.0);
    const double dist = inside ? std::min({q.x, 1 - q.x, q.y, 1 - q.y, q.z, 1 - q.z}) : glm::length(out);
    if (std::abs(dist - cut) < 1e-9) return;
    if (dist > cut) {
      EXPECT_FALSE(d);
      return;
    }
    ASSERT_TRUE(d) << q.x << " " << q.y << " " << q.z;
    EXPECT_NEAR(*d, inside ? -dist : dist, 1e-6);
    outside_corner += out.x != 0 && out.y != 0 && out.z != 0;
  });
  EXPECT_GT(outside_corner, 8);
}

TEST(DistanceVolume, SharpFoldSignFromTheEdgeNormal) {
  // Folded up by 150 degrees along x = 4: a 30 degree wedge. Outside its edge the distance
  // vector can point away from one face's normal; the averaged normal of the edge still gives the
  // outside its sign. Inside the wedge is the flat part's +z side.
  const FeModel m = test::folded_grid(8, 4, 4, 150);
  VolumeParams p;
  p.voxel_size = 0.2;
  const auto r = build_distance_volume(m, {}, p);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const glm::dvec2 dir(std::cos(150 * std::numbers::pi / 180), std::sin(150 * std::numbers::pi / 180));
  int checked = 0, beyond_edge = 0;
  for_each_voxel(r.volume, [&](const glm::ivec3&, const glm::dvec3& q, std::optional<float> d) {
    if (!d || std::abs(*d) < 1e-6 || q.y < 0.5 || q.y > 3.5) return;
    const bool in_wedge = q.z > 0 && dir.x * q.z - dir.y * (q.x - 4) > 0;
    EXPECT_EQ(*d > 0, in_wedge) << q.x << " " << q.y << " " << q.z;
    ++checked;
    beyond_edge += q.x > 4 && !in_wedge;
  });
  EXPECT_GT(checked, 1000);
  EXPECT_GT(beyond_edge, 20);
}

TEST(DistanceVolume, TieBetweenElementAndBoundaryEdgeFavoursTheElement) {
  // Plate A in z = 0; plate B upright in x = bx from z = 1 up, its free lower rim 1 above A. A
  // voxel at (bx, y, 0.5) is 0.5 from A and 0.5 from B's rim, where the boundary test would
  // reject it: the element is favoured (thesis Fig. 2.3c). With bx = 3 the foot on A lies on its
  // inner edges, with bx = 3.5 on its faces (and diagonals).
  for (const double bx : {3.0, 3.5}) {
    FeModel m;
    const int part = m.push_part({.id = 1, .name = "tee"});
    const int n = 10;
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) m.push_node(std::int64_t(m.node_count()) + 1, {double(i), double(j), 0.0});
    const int b0 = int(m.node_count());
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= 2; ++k) m.push_node(std::int64_t(m.node_count()) + 1, {bx, double(j), 1.0 + k});
    int id = 1;
    for (int j = 0; j < n; ++j)  // B first: its triangles would win a tie broken by index alone
      for (int k = 0; k < 2; ++k) {
        const int a = b0 + j * 3 + k;
        m.push_shell(id++, part, {a, a + 3, a + 4, a + 1}, "CQUAD4");
      }
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int a = j * (n + 1) + i;
        m.push_shell(id++, part, {a, a + 1, a + n + 2, a + n + 1}, "CQUAD4");
      }
    m.finish_read(nullptr);
    VolumeParams p;
    p.voxel_size = 0.25;
    p.cutoff = 2 / std::numbers::sqrt3;  // cut-off 0.5, padding 0.75: voxels on x = bx, z = 0.5
    const auto r = build_distance_volume(m, {}, p);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    for (int j = 1; j < 4 * n; ++j) {
      const glm::ivec3 v(int(std::lround((bx + 0.75) / 0.25)), j + 3, 5);
      const glm::dvec3 q = r.volume.position(v);
      ASSERT_NEAR(q.x, bx, 1e-12);
      ASSERT_NEAR(q.z, 0.5, 1e-12);
      const auto d = r.volume.distance(v);
      ASSERT_TRUE(d) << "x = " << bx << ", y = " << q.y;
      EXPECT_NEAR(*d, 0.5, 1e-6);
    }
  }
}

TEST(DistanceVolume, FoldMarksTheCellsItCrosses) {
  // 8 x 6 unit quads folded up by 90 degrees along x = 4, then turned obliquely.
  const FeModel m = grid(8, 6, [](int i, int j) { return rotate(i <= 4 ? glm::dvec3(i, j, 0) : glm::dvec3(4, j, i - 4)); });
  VolumeParams p;
  p.voxel_size = 0.37;
  const auto r = build_distance_volume(m, {}, p);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const DistanceVolume& vol = r.volume;
  ASSERT_EQ(vol.feature_segments.size(), 6u);  // the crease; boundaries are separate
  EXPECT_EQ(vol.boundary_segments.size(), 28u);
  const glm::dvec3 a = rotate({4, 0, 0}), b = rotate({4, 6, 0});
  for (const auto& s : vol.feature_segments)
    for (const auto& q : s) EXPECT_NEAR(glm::length(glm::cross(q - a, b - a)) / glm::length(b - a), 0.0, 1e-12);
  // Every point of the line lies in a marked cell, marked with the segment holding it.
  const auto cell_of = [&](const glm::dvec3& q) { return glm::ivec3(glm::floor((q - vol.origin()) / vol.voxel_size())); };
  for (int k = 0; k <= 6000; ++k) {
    const double t = k / 6000.0;
    const glm::dvec3 q = a + t * (b - a);
    const auto marks = vol.features_in_cell(cell_of(q));
    bool holds = false;
    for (auto s : marks) {
      const auto& seg = vol.feature_segments[s];
      const double u = glm::dot(q - seg[0], seg[1] - seg[0]) / glm::dot(seg[1] - seg[0], seg[1] - seg[0]);
      holds |= u >= -1e-9 && u <= 1 + 1e-9;
    }
    EXPECT_TRUE(holds) << "t = " << t;
  }
  // No mark on a cell the segment does not reach (its centre within half a cell diagonal).
  int marked = 0;
  const double half_diagonal = 0.5 * std::numbers::sqrt3 * vol.voxel_size();
  for_each_voxel(vol, [&](const glm::ivec3& c, const glm::dvec3& corner, std::optional<float>) {
    for (auto s : vol.features_in_cell(c)) {
      ++marked;
      const auto& seg = vol.feature_segments[s];
      const glm::dvec3 centre = corner + 0.5 * vol.voxel_size();
      const double u = std::clamp(glm::dot(centre - seg[0], seg[1] - seg[0]) / glm::dot(seg[1] - seg[0], seg[1] - seg[0]), 0.0, 1.0);
      EXPECT_LE(glm::length(centre - (seg[0] + u * (seg[1] - seg[0]))), half_diagonal + 1e-9);
    }
  });
  EXPECT_GT(marked, 6 / 0.37);
  // The fold's ends on the boundary are corners (three feature lines meet there).
  FeatureParams fp;
  fp.crease_angle = p.feature_angle;
  const auto features = detect_features(m, fp);
  ASSERT_EQ(vol.feature_corners.size(), features.corner_nodes.size());
  for (std::size_t i = 0; i < features.corner_nodes.size(); ++i)
    EXPECT_EQ(vol.feature_corners[i], m.node_position(features.corner_nodes[i]));
  // They lie on the rim, so they are the rim trim's (dual_rim.cpp), not marked in their cells.
  for (const glm::dvec3& end : {a, b}) EXPECT_EQ(vol.corner_in_cell(cell_of(end)), -1);
  // The outer side of the fold keeps one sign, the inner the other.
  const glm::dvec3 outer = rotate({4.5, 3, -0.5}), inner = rotate({3.5, 3, 0.5});
  const auto voxel_at = [&](const glm::dvec3& q) { return glm::ivec3(glm::round((q - vol.origin()) / vol.voxel_size())); };
  const auto dout = vol.distance(voxel_at(outer)), din = vol.distance(voxel_at(inner));
  ASSERT_TRUE(dout && din);
  EXPECT_LT(*dout * *din, 0);
}

TEST(DistanceVolume, MemoryGrowsWithTheArea) {
  // A plate turned obliquely: its bounding box grows 8x when its side doubles, its area 4x.
  VolumeParams p;
  p.voxel_size = 0.5;
  const auto tilted = [](int n) { return grid(n, n, [](int i, int j) { return rotate(glm::dvec3(i, j, 0)); }); };
  const auto small = build_distance_volume(tilted(32), {}, p), large = build_distance_volume(tilted(64), {}, p);
  ASSERT_TRUE(small.status.ok() && large.status.ok());
  const double ratio = double(large.volume.memory_bytes()) / double(small.volume.memory_bytes());
  const auto cells = [](const DistanceVolume& v) { return double(v.dims().x) * v.dims().y * v.dims().z; };
  std::printf("narrow band: %zu -> %zu bytes (x%.2f), grid %0.f -> %0.f voxels (x%.2f)\n", small.volume.memory_bytes(),
              large.volume.memory_bytes(), ratio, cells(small.volume), cells(large.volume), cells(large.volume) / cells(small.volume));
  EXPECT_GT(ratio, 3.0);
  EXPECT_LT(ratio, 4.5);  // 4 for the area, less for the band round the rim (which grows 2x)
  EXPECT_GT(cells(large.volume) / cells(small.volume), 6.0);
  EXPECT_LT(double(large.volume.memory_bytes()), 0.3 * cells(large.volume) * 5);  // far below a full grid
}

TEST(DistanceVolume, TooLargeIsRefusedBeforeAllocating) {
  VolumeParams p;
  p.voxel_size = 1e-3;
  const auto r = build_distance_volume(plate(8), {}, p);
  EXPECT_EQ(r.status.code, StatusCode::invalid_input);
  EXPECT_NE(r.status.message.find("MiB"), std::string::npos) << r.status.message;
  EXPECT_NE(r.status.message.find("max_megabytes = 2048 MiB"), std::string::npos) << r.status.message;
  EXPECT_LT(r.seconds, 0.5);  // no band was enumerated or allocated
  EXPECT_TRUE(r.volume.blocks().empty());
  // Near the limit the band's blocks are counted, and the refusal says what they need.
  p.voxel_size = 0.05;
  const auto ok = build_distance_volume(plate(8), {}, p);
  ASSERT_TRUE(ok.status.ok()) << ok.status.message;
  const double block_mib = double(ok.volume.blocks().size()) * (512 * 5 + 32) / (1024.0 * 1024.0);
  p.max_megabytes = 0.9 * block_mib;
  const auto near = build_distance_volume(plate(8), {}, p);
  ASSERT_EQ(near.status.code, StatusCode::invalid_input);
  double needed = 0;
  const auto at = near.status.message.find("need ");
  ASSERT_NE(at, std::string::npos) << near.status.message;
  ASSERT_EQ(std::sscanf(near.status.message.c_str() + at, "need %lf MiB", &needed), 1) << near.status.message;
  EXPECT_NEAR(needed, block_mib, 0.06) << near.status.message;
  EXPECT_NE(near.status.message.find("max_megabytes"), std::string::npos) << near.status.message;
  p.max_megabytes = needed + 0.1;
  EXPECT_TRUE(build_distance_volume(plate(8), {}, p).status.ok());
}

TEST(DistanceVolume, BadInput) {
  FeModel empty;
  empty.finish_read(nullptr);
  const auto none = build_distance_volume(empty, {});
  EXPECT_EQ(none.status.code, StatusCode::invalid_input);
  const FeModel m = plate(2);
  const std::int32_t bad[] = {0, 7};
  EXPECT_EQ(build_distance_volume(m, bad).status.code, StatusCode::invalid_input);
  VolumeParams negative;
  negative.voxel_size = -1;
  EXPECT_EQ(build_distance_volume(m, {}, negative).status.code, StatusCode::invalid_input);
  Progress cancelled;
  cancelled.cancel();
  EXPECT_EQ(build_distance_volume(m, {}, {}, cancelled).status.code, StatusCode::cancelled);
}

TEST(DistanceVolume, MoebiusStripIsNotOrientable) {
  FeModel m;
  const int part = m.push_part({.id = 1, .name = "moebius"});
  const int n = 24;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * std::numbers::pi * i / n;
    for (double s : {-0.5, 0.5})
      m.push_node(std::int64_t(m.node_count()) + 1,
                  {(2 + s * std::cos(t / 2)) * std::cos(t), (2 + s * std::cos(t / 2)) * std::sin(t), s * std::sin(t / 2)});
  }
  for (int i = 0; i + 1 < n; ++i) m.push_shell(i + 1, part, {2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1}, "CQUAD4");
  m.push_shell(n, part, {2 * (n - 1), 1, 0, 2 * (n - 1) + 1}, "CQUAD4");  // the half twist closes it
  m.finish_read(nullptr);
  const auto r = build_distance_volume(m, {});
  EXPECT_EQ(r.status.code, StatusCode::invalid_input);
  EXPECT_NE(r.status.message.find("orientable"), std::string::npos) << r.status.message;
  // Without the closing shell it is an ordinary twisted strip.
  std::vector<std::int32_t> open(n - 1);
  for (int i = 0; i < n - 1; ++i) open[i] = i;
  EXPECT_TRUE(build_distance_volume(m, open).status.ok());
}

TEST(DistanceVolume, DegenerateShells) {
  FeModel m;
  const int part = m.push_part({.id = 1, .name = "plate"});
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= 2; ++i) m.push_node(j * 3 + i + 1, {double(i), double(j), 0.0});
  m.push_node(10, {0.5, 0.0, 0.0});  // on the edge of nodes 0 and 1
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) m.push_shell(j * 2 + i + 1, part, {j * 3 + i, j * 3 + i + 1, j * 3 + i + 4, j * 3 + i + 3}, "CQUAD4");
  m.push_shell(5, part, {0, 9, 1, -1}, "CTRIA3");       // zero area
  m.push_shell(6, part, {4, 5, 5, 4}, "CQUAD4");        // collapsed to an edge
  m.push_shell(7, part, {2, 2, 2, -1}, "CTRIA3");       // a point
  m.finish_read(nullptr);
  const auto r = build_distance_volume(m, {});
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.shells, 4);  // the degenerate ones are left out
  EXPECT_GT(r.volume.valid_count(), 0u);
  EXPECT_DOUBLE_EQ(r.volume.voxel_size(), 1.0);  // not the zero-area triangle's half edges
  EXPECT_EQ(r.volume.boundary_segments.size(), 8u);  // the zero-area triangle on the rim hides no edge of it
  // Beyond the rim where the zero-area triangle lies the voxels are invalid as elsewhere.
  VolumeParams fine;
  fine.voxel_size = 0.1;
  const auto f = build_distance_volume(m, {}, fine);
  ASSERT_TRUE(f.status.ok()) << f.status.message;
  for (const double x : {0.25, 0.5, 0.75}) {
    const glm::ivec3 beyond(glm::round((glm::dvec3(x, -0.3, 0.0) - f.volume.origin()) / 0.1));
    const glm::dvec3 q = f.volume.position(beyond);
    ASSERT_LT(std::abs(q.z), 0.06);
    EXPECT_FALSE(f.volume.distance(beyond)) << q.x << " " << q.y << " " << q.z;
    EXPECT_TRUE(f.volume.distance(beyond + glm::ivec3(0, 4, 0)));  // above the plate
  }
  const std::int32_t only_degenerate[] = {4, 5, 6};
  EXPECT_EQ(build_distance_volume(m, only_degenerate).status.code, StatusCode::invalid_input);
}

TEST(DistanceVolume, SharkDeck) {
  const FeModel m = io::read_fe_model(test::shared_data("fe/cgal__mech-holes-shark.off"));
  const auto r = build_distance_volume(m, {});
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const DistanceVolume& vol = r.volume;
  std::printf("shark: %zu shells, voxel %.5g, grid %d x %d x %d, %zu blocks, %zu valid voxels, %.1f MiB, %.2f s, "
              "%d flipped, %d invalid at the boundary, %zu feature segments, %zu corners\n",
              m.shell_count(), vol.voxel_size(), vol.dims().x, vol.dims().y, vol.dims().z, vol.blocks().size(), vol.valid_count(),
              double(vol.memory_bytes()) / (1024.0 * 1024.0), r.seconds, r.flipped_shells, r.invalid_boundary,
              vol.feature_segments.size(), vol.feature_corners.size());
  EXPECT_GT(vol.valid_count(), 10000u);
  // Sampled valid voxels against the brute-force distance to every triangle.
  const auto blocks = vol.blocks();
  int compared = 0;
  for (std::size_t b = 0; b < blocks.size(); b += std::max<std::size_t>(1, blocks.size() / 40))
    for (int i = 0; i < 512; i += 37) {
      const glm::ivec3 v = blocks[b] + glm::ivec3(i % 8, i / 8 % 8, i / 64);
      const auto d = vol.distance(v);
      if (!d || vol.beyond_rim(v)) continue;  // beyond the rim: the tangent plane's distance, not the surface's
      const glm::dvec3 q = vol.position(v);
      double best = 1e300;
      for (std::size_t s = 0; s < m.shell_count(); ++s) {
        const auto c = m.shell_corners(s);
        const auto to = [&](int i, int j, int k) {
          return glm::length(q - closest_point_on_triangle(q, m.node_position(c[i]), m.node_position(c[j]), m.node_position(c[k])));
        };
        best = std::min(best, to(0, 1, 2));
        if (c[3] >= 0) best = std::min(best, to(0, 2, 3));
      }
      EXPECT_NEAR(std::abs(*d), best, 1e-6 * (1 + best));
      ++compared;
    }
  EXPECT_GT(compared, 20);
  // The same volume again (the blocks' order and values do not depend on scheduling).
  const auto again = build_distance_volume(m, {});
  ASSERT_EQ(again.volume.valid_count(), vol.valid_count());
  for (const auto& b : blocks)
    for (int i = 0; i < 512; ++i) {
      const glm::ivec3 v = b + glm::ivec3(i % 8, i / 8 % 8, i / 64);
      ASSERT_EQ(again.volume.distance(v), vol.distance(v));
    }
}

}  // namespace
