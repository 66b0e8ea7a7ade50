// Feature detection on generated meshes with known features and on the real decks, against a
// brute-force edge map (std::map, Newell normals) and the README's independent topology counts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <numeric>
#include <set>

#include "fe_test_meshes.hpp"
#include "tessera/fe/features/features.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::fe;
using namespace tessera::test;

namespace {

FeModel read(const std::string& name) { return io::read_fe_model(test::shared_data("fe/" + name)); }

struct EdgeOracle {
  int boundary = 0, t_joint = 0, part_border = 0, crease_candidates = 0;
  std::map<std::pair<int, int>, double> dihedral_deg;  // two-shell edges
};

/// Independent classification: edges counted in a std::map, normals by Newell's method, the
/// neighbour's normal flipped when both shells run along the edge the same way.
EdgeOracle brute_force(const FeModel& m, double crease_deg) {
  std::map<std::pair<int, int>, std::vector<std::pair<int, bool>>> uses;  // shell, runs lo -> hi
  std::vector<glm::dvec3> normal(m.shell_count());
  for (std::size_t s = 0; s < m.shell_count(); ++s) {
    const auto c = m.shell_corners(s);
    const int k = m.shell_corner_count(s);
    glm::dvec3 n(0.0);
    for (int i = 0; i < k; ++i) {
      const auto p = m.node_position(c[i]), q = m.node_position(c[(i + 1) % k]);
      n += glm::dvec3((p.y - q.y) * (p.z + q.z), (p.z - q.z) * (p.x + q.x), (p.x - q.x) * (p.y + q.y));
      const int a = c[i], b = c[(i + 1) % k];
      uses[{std::min(a, b), std::max(a, b)}].push_back({int(s), a < b});
    }
    normal[s] = glm::normalize(n);
  }
  EdgeOracle o;
  for (const auto& [e, u] : uses) {
    if (u.size() == 1) ++o.boundary;
    if (u.size() >= 3) ++o.t_joint;
    if (u.size() != 2) continue;
    if (m.shell_part(u[0].first) != m.shell_part(u[1].first)) ++o.part_border;
    const double sign = u[0].second == u[1].second ? -1 : 1;
    const double a = std::acos(std::clamp(sign * glm::dot(normal[u[0].first], normal[u[1].first]), -1.0, 1.0)) * 180 / std::numbers::pi;
    o.dihedral_deg[e] = a;
    if (a > crease_deg) ++o.crease_candidates;
  }
  return o;
}

double turn_deg(const glm::dvec3& a, const glm::dvec3& v, const glm::dvec3& b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(v - a), glm::normalize(b - v)), -1.0, 1.0)) * 180 / std::numbers::pi;
}

/// Every feature edge on exactly one line; lines run corner to corner or are closed without one;
/// corners are exactly the nodes of feature degree other than 2 or with a sharp turn.
void expect_invariants(const FeModel& m, const FeatureResult& r, const FeatureParams& p = {}) {
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_EQ(r.feature_edges.size(), r.feature_edge_kinds.size());
  ASSERT_EQ(r.feature_edges.size(), r.feature_edge_lines.size());
  std::map<std::pair<int, int>, int> edge_index;
  std::vector<std::vector<int>> at(m.node_count());
  for (std::size_t e = 0; e < r.feature_edges.size(); ++e) {
    const auto [a, b] = r.feature_edges[e];
    EXPECT_LT(a, b);
    EXPECT_NE(r.feature_edge_kinds[e], 0);
    EXPECT_TRUE(edge_index.emplace(std::pair{a, b}, int(e)).second) << "duplicate edge";
    at[a].push_back(b);
    at[b].push_back(a);
  }
  std::vector<int> on_lines(r.feature_edges.size(), 0);
  std::set<int> corners(r.corner_nodes.begin(), r.corner_nodes.end());
  for (std::size_t l = 0; l < r.feature_lines.size(); ++l) {
    const auto& line = r.feature_lines[l];
    ASSERT_GE(line.size(), 2u);
    const bool closed = line.front() == line.back();
    if (!closed) {
      EXPECT_TRUE(corners.count(line.front()) && corners.count(line.back())) << "open line not between corners";
    }
    for (std::size_t i = 1; i + 1 < line.size(); ++i) EXPECT_FALSE(corners.count(line[i])) << "corner inside line " << l;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      auto it = edge_index.find({std::min(line[i], line[i + 1]), std::max(line[i], line[i + 1])});
      ASSERT_NE(it, edge_index.end()) << "line step is no feature edge";
      ++on_lines[it->second];
      EXPECT_EQ(r.feature_edge_lines[it->second], int(l));
    }
  }
  for (auto n : on_lines) EXPECT_EQ(n, 1);
  int corner_count = 0;
  for (std::size_t v = 0; v < m.node_count(); ++v) {
    const auto d = at[v].size();
    bool corner = d > 0 && d != 2;
    if (d == 2) corner = turn_deg(m.node_position(at[v][0]), m.node_position(v), m.node_position(at[v][1])) > p.corner_angle;
    EXPECT_EQ(corner, r.node_roles[v] == NodeRole::corner) << "node " << v << " degree " << d;
    corner_count += corner;
  }
  EXPECT_EQ(corner_count, r.corner_count);
  EXPECT_EQ(r.corner_count, int(r.corner_nodes.size()));
  EXPECT_EQ(r.line_count, int(r.feature_lines.size()));
}

int count_role(const FeatureResult& r, NodeRole role) { return int(std::count(r.node_roles.begin(), r.node_roles.end(), role)); }

}  // namespace

TEST(Features, BoxHasTwelveCreaseLinesAndEightCorners) {
  const int n = 5;
  const FeModel m = box_of_quads(n);
  const FeatureResult r = detect_features(m);
  expect_invariants(m, r);
  EXPECT_EQ(r.line_count, 12);
  EXPECT_EQ(r.corner_count, 8);
  EXPECT_EQ(r.crease_edge_count, 12 * n);
  EXPECT_EQ(int(r.feature_edges.size()), 12 * n);
  EXPECT_EQ(r.boundary_edge_count, 0);
  for (const auto& line : r.feature_lines) EXPECT_EQ(line.size(), std::size_t(n + 1));
  for (auto c : r.corner_nodes) {  // the cube's corners: every coordinate 0 or 1
    const auto p = m.node_position(c);
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(p[k] == 0.0 || p[k] == 1.0);
  }
  EXPECT_EQ(count_role(r, NodeRole::feature), 12 * (n - 1));
  EXPECT_EQ(count_role(r, NodeRole::free), int(m.node_count()) - 8 - 12 * (n - 1));
}

TEST(Features, FlippedElementsMakeNoCreases) {
  // Every other shell of the box written in reverse order: its normal points inwards, as between
  // parts meshed separately. The features must not change.
  const FeModel box = box_of_quads(4);
  FeModel m;
  m.push_part(box.part(0));
  for (std::size_t n = 0; n < box.node_count(); ++n) m.push_node(box.node_id(n), box.node_position(n));
  for (std::size_t s = 0; s < box.shell_count(); ++s) {
    auto c = box.shell_corners(s);
    if (s % 2) std::swap(c[1], c[3]);
    m.push_shell(box.shell_id(s), 0, c, "CQUAD4");
  }
  m.finish_read(nullptr);
  const FeatureResult r = detect_features(m);
  expect_invariants(m, r);
  EXPECT_EQ(r.line_count, 12);
  EXPECT_EQ(r.corner_count, 8);
  EXPECT_EQ(r.crease_edge_count, 12 * 4);
}

TEST(Features, FineCylinderHasNoCreasesOnlyItsTwoRims) {
  const FeModel m = open_cylinder(32, 4);  // 11.25 deg between neighbouring quads
  const FeatureResult r = detect_features(m);
  expect_invariants(m, r);
  EXPECT_EQ(r.crease_edge_count, 0);
  EXPECT_EQ(r.boundary_edge_count, 64);
  EXPECT_EQ(r.line_count, 2);
  EXPECT_EQ(r.corner_count, 0);
  for (const auto& line : r.feature_lines) EXPECT_EQ(line.front(), line.back());
  EXPECT_EQ(count_role(r, NodeRole::boundary), 64);
}

TEST(Features, CoarseCylinderCreasesEndAtTheRimsAsCorners) {
  const FeModel m = open_cylinder(16, 4);  // 22.5 deg: every vertical edge line is a crease
  const FeatureResult r = detect_features(m);
  expect_invariants(m, r);
  EXPECT_EQ(r.crease_edge_count, 16 * 4);
  EXPECT_EQ(r.corner_count, 32);
  EXPECT_EQ(r.line_count, 16 + 32);  // 16 creases, each rim cut into 16 pieces
  // A larger crease angle removes them all.
  const FeatureResult flat = detect_features(m, {.crease_angle = 25});
  expect_invariants(m, flat);
  EXPECT_EQ(flat.crease_edge_count, 0);
  EXPECT_EQ(flat.line_count, 2);
}

TEST(Features, FoldLineIsOneCreaseLineBetweenTwoCorners) {
  const FeModel m = folded_grid(6, 4, 3, 40);
  const FeatureResult r = detect_features(m);
  expect_invariants(m, r);
  EXPECT_EQ(r.crease_edge_count, 4);
  EXPECT_EQ(r.isolated_crease_count, 0);
  EXPECT_EQ(r.corner_count, 6);  // 4 rectangle corners (90 deg turns) + both fold ends
  EXPECT_EQ(r.line_count, 7);
}

TEST(Features, SingleKinkedEdgeIsDroppedAsIsolated) {
  const FeModel kink = folded_grid(6, 1, 3, 40);  // the fold is one edge long
  const FeatureResult r = detect_features(kink);
  expect_invariants(kink, r);
  EXPECT_EQ(r.crease_edge_count, 0);
  EXPECT_EQ(r.isolated_crease_count, 1);
  EXPECT_EQ(r.corner_count, 4);
  // Two edges in line make a line.
  const FeModel two = folded_grid(6, 2, 3, 40);
  const FeatureResult r2 = detect_features(two);
  EXPECT_EQ(r2.crease_edge_count, 2);
  EXPECT_EQ(r2.isolated_crease_count, 0);
}

TEST(Features, QuarterPlateWithHoleHasOneBoundaryLoopCutAtItsFiveRightAngles) {
  const FeModel m = read("pynastran__a101x.dat");
  const FeatureResult r = detect_features(m);
  expect_invariants(m, r);
  const EdgeOracle o = brute_force(m, 15);
  EXPECT_EQ(r.boundary_edge_count, o.boundary);
  EXPECT_EQ(r.t_joint_edge_count, 0);  // README: 0 NM edges
  EXPECT_EQ(r.crease_edge_count, 0);   // a flat plate
  EXPECT_EQ(int(r.feature_edges.size()), o.boundary);
  // One loop (README): the boundary edges are node-connected as one set.
  std::set<int> nodes;
  for (const auto& line : r.feature_lines) nodes.insert(line.begin(), line.end());
  EXPECT_EQ(int(nodes.size()), o.boundary);  // a single closed loop has as many nodes as edges
  EXPECT_EQ(r.corner_count, 5);  // 2 at the hole, 3 at the plate's outer corners
  EXPECT_EQ(r.line_count, 5);
}

// The wingbox is built of flat rectangles (README): its creases are whole straight junction lines
// (none isolated), each at one of a few plate-to-plate angles (its right-angled spar/skin
// junctions are T-joints, not creases).
TEST(Features, WingboxCreasesAreStraightJunctionLinesBetweenFlatPlates) {
  const FeModel m = read("pynastran__wingbox_stitched_together-000.bdf");
  const FeatureResult r = detect_features(m);
  expect_invariants(m, r);
  const EdgeOracle o = brute_force(m, 15);
  EXPECT_EQ(r.t_joint_edge_count, 256);  // README
  EXPECT_EQ(r.boundary_edge_count, o.boundary);
  EXPECT_EQ(r.part_border_edge_count, o.part_border);
  EXPECT_EQ(r.crease_edge_count, o.crease_candidates);
  EXPECT_EQ(r.isolated_crease_count, 0);
  std::map<long, int> angles;  // dihedral in 0.01 deg -> crease edges
  for (std::size_t e = 0; e < r.feature_edges.size(); ++e)
    if (r.feature_edge_kinds[e] & feature_crease) {
      const auto [a, b] = r.feature_edges[e];
      ++angles[std::lround(o.dihedral_deg.at({a, b}) * 100)];
    }
  EXPECT_LE(angles.size(), 8u) << "flat plates meet at a few angles only";
  EXPECT_EQ(angles.count(9000), 0u);
  std::map<std::pair<int, int>, std::uint8_t> kind;
  for (std::size_t e = 0; e < r.feature_edges.size(); ++e) kind[{r.feature_edges[e][0], r.feature_edges[e][1]}] = r.feature_edge_kinds[e];
  int crease_lines = 0;
  for (const auto& line : r.feature_lines) {
    bool creases_only = true;
    for (std::size_t i = 0; i + 1 < line.size(); ++i)
      creases_only &= kind.at({std::min(line[i], line[i + 1]), std::max(line[i], line[i + 1])}) == feature_crease;
    if (!creases_only) continue;
    ++crease_lines;
    for (std::size_t i = 1; i + 1 < line.size(); ++i)
      EXPECT_LT(turn_deg(m.node_position(line[i - 1]), m.node_position(line[i]), m.node_position(line[i + 1])), 1e-6);
  }
  EXPECT_GT(crease_lines, 0);
}

TEST(Features, RealDecksMatchTheBruteForceEdgeCounts) {
  const std::pair<const char*, int> decks[] = {{"pynastran__W1000BOstat.dat", 99}, {"pynastran__ISat_Dploy_Sm.dat", 586}};
  for (const auto& [name, nm] : decks) {
    SCOPED_TRACE(name);
    const FeModel m = read(name);
    const FeatureResult r = detect_features(m);
    expect_invariants(m, r);
    const EdgeOracle o = brute_force(m, 15);
    EXPECT_EQ(r.t_joint_edge_count, nm);  // README NM edges
    EXPECT_EQ(r.boundary_edge_count, o.boundary);
    EXPECT_EQ(r.part_border_edge_count, o.part_border);
    EXPECT_EQ(r.crease_edge_count + r.isolated_crease_count, o.crease_candidates);
  }
}

TEST(Features, PartBordersCanBeLeftOut) {
  const FeModel m = read("pynastran__W1000BOstat.dat");
  const FeatureResult with = detect_features(m);
  const FeatureResult without = detect_features(m, {.part_borders = false});
  expect_invariants(m, without);
  EXPECT_GT(with.part_border_edge_count, 0);
  EXPECT_EQ(without.part_border_edge_count, 0);
  EXPECT_LT(without.feature_edges.size(), with.feature_edges.size());
}

TEST(Features, RestrictedToShellsSeesOnlyThem) {
  const FeModel m = box_of_quads(4);
  std::vector<std::int32_t> face(16);
  std::iota(face.begin(), face.end(), 0);  // the first face: a flat square, its rim a boundary
  const FeatureResult r = detect_features(m, {.only_shells = face});
  expect_invariants(m, r);
  EXPECT_EQ(r.boundary_edge_count, 16);
  EXPECT_EQ(r.crease_edge_count, 0);
  EXPECT_EQ(r.corner_count, 4);
  EXPECT_EQ(count_role(r, NodeRole::unused), int(m.node_count()) - 25);
  const std::int32_t bad[] = {0, 999};
  EXPECT_EQ(detect_features(m, {.only_shells = bad}).status.code, StatusCode::invalid_input);
}

TEST(Features, NonFiniteAndCollapsedShellsMakeNoCrease) {
  FeModel m = folded_grid(4, 4, 2, 0, [](int i, int j) { return i == 1 && j == 1 ? NAN : 0.0; });
  const std::int32_t collapse[] = {13, 14};
  const glm::dvec3 same[] = {m.node_position(12), m.node_position(12)};
  m.apply_node_moves(collapse, same);
  const FeatureResult r = detect_features(m);
  ASSERT_TRUE(r.status.ok());
  EXPECT_EQ(r.crease_edge_count, 0);
  EXPECT_EQ(r.boundary_edge_count, 16);
}

// Two plates of unit quads (4 along x) joined by a strip of slivers 0.01 wide (angles under
// 1 deg): its far row lifted by `lift`, the far plate turned up by `fold_deg` from there.
FeModel plates_joined_by_slivers(double fold_deg, double lift) {
  FeModel m;
  m.push_part({.id = 1, .name = "plates"});
  const double w = 0.01, f = glm::radians(fold_deg);
  int id = 1;
  for (int x = 0; x <= 4; ++x) {
    m.push_node(id++, {x, -1, 0});
    m.push_node(id++, {x, 0, 0});
    m.push_node(id++, {x, w, lift});
    m.push_node(id++, {x, w + std::cos(f), lift + std::sin(f)});
  }
  const auto n = [](int x, int row) { return 4 * x + row; };
  int sid = 1;
  for (int x = 0; x < 4; ++x) {
    m.push_shell(sid++, 0, {n(x, 0), n(x + 1, 0), n(x + 1, 1), n(x, 1)}, "CQUAD4");
    m.push_shell(sid++, 0, {n(x, 1), n(x + 1, 1), n(x + 1, 2), -1}, "CTRIA3");
    m.push_shell(sid++, 0, {n(x, 1), n(x + 1, 2), n(x, 2), -1}, "CTRIA3");
    m.push_shell(sid++, 0, {n(x, 2), n(x + 1, 2), n(x + 1, 3), n(x, 3)}, "CQUAD4");
  }
  m.finish_read(nullptr);
  return m;
}

TEST(Features, ASliverStripMakesACreaseOnlyWhereTheSurfaceTurnsAcrossIt) {
  const FeatureParams wide{.sliver_width = 0.05};
  // A step of 0.01 (the slivers stand at 45 deg between two parallel plates): by their own
  // normals both rows of the strip are creases; the surface does not turn across it.
  const FeModel step = plates_joined_by_slivers(0, 0.01);
  const FeatureResult by_normals = detect_features(step);
  EXPECT_EQ(by_normals.crease_edge_count, 8);
  const FeatureResult r = detect_features(step, wide);
  expect_invariants(step, r, wide);
  EXPECT_EQ(r.crease_edge_count, 0);
  EXPECT_EQ(r.sliver_crease_count, 8);
  // A fold of 40 deg at the strip's far row: a crease either way; across the strip, its near
  // row is one too (the fold lies within the strip, 0.01 wide).
  const FeModel fold = plates_joined_by_slivers(40, 0);
  EXPECT_EQ(detect_features(fold).crease_edge_count, 4);
  const FeatureResult f = detect_features(fold, wide);
  expect_invariants(fold, f, wide);
  EXPECT_EQ(f.crease_edge_count, 8);
  EXPECT_EQ(f.sliver_crease_count, 0);
  // Slivers wider than sliver_width keep their own normals.
  EXPECT_EQ(detect_features(step, {.sliver_width = 0.005}).crease_edge_count, 8);
}

TEST(Features, CancelGivesCancelledStatus) {
  const FeModel m = box_of_quads(3);
  Progress p;
  p.cancel();
  EXPECT_EQ(detect_features(m, {}, p).status.code, StatusCode::cancelled);
}
