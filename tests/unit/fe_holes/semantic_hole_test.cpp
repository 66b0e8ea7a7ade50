// Semantic holes from picked nodes (fe/holes/semantic_hole, thesis §2.4.3): procedural plates
// (a rectangle on a grid, a 90° fold, two independently meshed plates near and far apart), bad
// input, and a loop on a part of the W1000 deck.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <random>
#include <set>

#include "tessera/fe/holes/semantic_hole.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::fe;

namespace {

// nx x ny quads of part `pid` on the surface at(i, j); returns node index of (i, j).
std::function<std::int32_t(int, int)> add_grid(FeModel& m, std::int64_t pid, int nx, int ny, std::function<glm::dvec3(int, int)> at) {
  const std::int32_t part = m.push_part({.id = pid, .name = "plate " + std::to_string(pid)});
  const std::int32_t first = std::int32_t(m.node_count());
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.push_node(std::int64_t(m.node_count()) + 1, at(i, j));
  auto node = [first, nx](int i, int j) { return first + j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      m.push_shell(std::int64_t(m.shell_count()) + 1, part, {node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)}, "CQUAD4");
  return node;
}

std::set<std::pair<std::int32_t, std::int32_t>> element_edges(const FeModel& m) {
  std::set<std::pair<std::int32_t, std::int32_t>> out;
  for (std::size_t s = 0; s < m.shell_count(); ++s) {
    const auto c = m.shell_corners(s);
    const int n = m.shell_corner_count(s);
    for (int k = 0; k < n; ++k) out.insert(std::minmax(c[k], c[(k + 1) % n]));
  }
  return out;
}

// Closed, no node twice, every edge an element edge or one of the gap edges (which are not).
void expect_valid_loop(const FeModel& m, const SemanticHoleResult& r) {
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const auto& n = r.loop.nodes;
  EXPECT_TRUE(r.loop.closed);
  EXPECT_EQ(r.loop.kind, LoopClass::hole);
  EXPECT_EQ(std::set<std::int32_t>(n.begin(), n.end()).size(), n.size()) << "a node repeated";
  const auto edges = element_edges(m);
  std::set<std::pair<std::int32_t, std::int32_t>> gaps;
  for (const auto& g : r.gap_edges) gaps.insert(std::minmax(g[0], g[1]));
  std::size_t gap_count = 0;
  for (std::size_t k = 0; k < n.size(); ++k) {
    const auto e = std::minmax(n[k], n[(k + 1) % n.size()]);
    if (gaps.count(e)) {
      ++gap_count;
      EXPECT_FALSE(edges.count(e)) << "a gap edge that is an element edge";
    } else {
      EXPECT_TRUE(edges.count(e)) << "loop edge " << m.node_id(e.first) << "-" << m.node_id(e.second) << " is no element edge";
    }
  }
  EXPECT_EQ(gap_count, r.gap_edges.size());
  double perimeter = 0;
  for (std::size_t k = 0; k < n.size(); ++k) perimeter += glm::length(m.node_position(n[(k + 1) % n.size()]) - m.node_position(n[k]));
  EXPECT_NEAR(r.length, perimeter, 1e-9 * (1 + perimeter));
}

// Two 10 x 10 plates of unit quads, the second `gap` beyond the first in x; picks two on each.
struct TwoPlates {
  FeModel m;
  std::vector<std::int32_t> picks;
};
TwoPlates two_plates(double gap) {
  TwoPlates t;
  auto left = add_grid(t.m, 1, 10, 10, [](int i, int j) { return glm::dvec3(i, j, 0); });
  auto right = add_grid(t.m, 2, 10, 10, [gap](int i, int j) { return glm::dvec3(10 + gap + i, j, 0); });
  t.m.finish_read(nullptr);
  t.picks = {left(2, 2), left(2, 8), right(8, 8), right(8, 2)};
  return t;
}

}  // namespace

TEST(SemanticHole, FourPicksOnAPlateGiveTheRectangleThroughThem) {
  FeModel m;
  auto node = add_grid(m, 1, 12, 10, [](int i, int j) { return glm::dvec3(i, j, 0); });
  m.finish_read(nullptr);
  const std::vector<std::int32_t> picks{node(2, 2), node(9, 2), node(9, 7), node(2, 7)};
  const SemanticHoleResult r = semantic_hole(m, picks);
  ASSERT_NO_FATAL_FAILURE(expect_valid_loop(m, r));
  ASSERT_EQ(r.loop.nodes.size(), 24u);
  for (auto v : r.loop.nodes) {
    const glm::dvec3 p = m.node_position(v);
    const bool on_side = ((p.x == 2 || p.x == 9) && p.y >= 2 && p.y <= 7) || ((p.y == 2 || p.y == 7) && p.x >= 2 && p.x <= 9);
    EXPECT_TRUE(on_side) << "node at " << p.x << ", " << p.y << " is off the rectangle";
  }
  EXPECT_NEAR(r.length, 2 * (7 + 5), 1e-9);
  EXPECT_NEAR(r.loop.perimeter, r.length, 0);
  EXPECT_NEAR(r.loop.area, 35.0, 1e-9);
  EXPECT_NEAR(std::abs(r.loop.normal.z), 1.0, 1e-12);
  EXPECT_TRUE(r.gap_edges.empty());
  EXPECT_EQ(r.loop.parts, std::vector<std::int32_t>{0});
  EXPECT_EQ(r.loop.reason, "semantic: 4 picks");
  EXPECT_EQ(r.loop.nodes.front(), picks[0]);
  // The picks appear in pick order along the loop.
  std::vector<std::size_t> at;
  for (auto p : picks) at.push_back(std::size_t(std::find(r.loop.nodes.begin(), r.loop.nodes.end(), p) - r.loop.nodes.begin()));
  EXPECT_TRUE(std::is_sorted(at.begin(), at.end()) && at.back() < r.loop.nodes.size());
}

// A plate of 10 x 10 unit quads folded 90° along y = 0 (the fold's nodes at (i, 0, 0)): half flat
// (y > 0), half upright (z > 0).
TEST(SemanticHole, APathNearAFoldRunsAlongTheFold) {
  FeModel m;
  auto node = add_grid(m, 1, 10, 10, [](int i, int j) { return j >= 5 ? glm::dvec3(i, j - 5, 0) : glm::dvec3(i, 0, 5 - j); });
  m.finish_read(nullptr);
  auto fold = [&](int i) { return node(i, 5); };
  // The A -> B stretch of a loop starting at A, and how many fold edges it runs.
  auto stretch = [&](const SemanticHoleResult& r, std::int32_t b) {
    const auto& n = r.loop.nodes;
    const auto end = std::find(n.begin(), n.end(), b);
    return end == n.end() ? std::vector<std::int32_t>{} : std::vector<std::int32_t>(n.begin(), end + 1);
  };
  auto fold_edges = [&](const std::vector<std::int32_t>& path) {
    int count = 0;
    for (std::size_t k = 0; k + 1 < path.size(); ++k)
      for (int i = 0; i < 10; ++i) count += std::minmax(path[k], path[k + 1]) == std::minmax(fold(i), fold(i + 1));
    return count;
  };
  // Picks at both ends of the fold: the path is the fold, node by node.
  {
    const SemanticHoleResult r = semantic_hole(m, std::vector<std::int32_t>{fold(0), fold(10), node(5, 9)});
    ASSERT_NO_FATAL_FAILURE(expect_valid_loop(m, r));
    std::vector<std::int32_t> want;
    for (int i = 0; i <= 10; ++i) want.push_back(fold(i));
    EXPECT_EQ(stretch(r, fold(10)), want);
  }
  // From the fold's start to a node one row beside its end: every 11-edge path is as short, the
  // fold is favoured, so the path runs the whole fold before it steps off; without the favour it
  // leaves the fold halfway (the straightest staircase).
  const std::vector<std::int32_t> picks{fold(0), node(10, 6), node(5, 9)};
  SemanticHoleParams p;
  p.straightness = 0.25;
  const SemanticHoleResult favoured = semantic_hole(m, picks, p);
  ASSERT_NO_FATAL_FAILURE(expect_valid_loop(m, favoured));
  const auto path = stretch(favoured, node(10, 6));
  EXPECT_EQ(path.size(), 12u);
  EXPECT_EQ(fold_edges(path), 10);
  p.preferred_cost = 1.0;
  const SemanticHoleResult plain = semantic_hole(m, picks, p);
  ASSERT_NO_FATAL_FAILURE(expect_valid_loop(m, plain));
  EXPECT_EQ(stretch(plain, node(10, 6)).size(), 12u);
  EXPECT_LT(fold_edges(stretch(plain, node(10, 6))), 10);
  // The fold is a feature only above feature_angle: at 95° it is a plain edge again.
  p.preferred_cost = 0.5;
  p.feature_angle = 95.0;
  EXPECT_LT(fold_edges(stretch(semantic_hole(m, picks, p), node(10, 6))), 10);
}

TEST(SemanticHole, PlatesMeshedApartWithASmallGapAreJoinedByTwoGapEdges) {
  const TwoPlates t = two_plates(0.1);
  const SemanticHoleResult r = semantic_hole(t.m, t.picks);
  ASSERT_NO_FATAL_FAILURE(expect_valid_loop(t.m, r));
  ASSERT_EQ(r.gap_edges.size(), 2u);
  const double max_gap = 3.0;  // 3 x the mean edge length (1)
  for (const auto& g : r.gap_edges) {
    const double len = glm::length(t.m.node_position(g[1]) - t.m.node_position(g[0]));
    EXPECT_LT(len, max_gap);
    EXPECT_NEAR(len, 0.1, 1e-9);  // straight across at the picks' rows (ρ = 0), not a longer diagonal
  }
  EXPECT_EQ(r.loop.parts, (std::vector<std::int32_t>{0, 1}));
  EXPECT_EQ(r.loop.component, -1);  // two components
  // Straight along the rows: 6 + 8 + 0.1 + 8 + 6 + 8 + 0.1 + 8.
  EXPECT_NEAR(r.length, 44.2, 1e-9);
  // The jump is the pair best in line with the target (ρ first), not the nearest (|d_j|): from
  // (9, 1) towards (19.1, 9), the pair at row 2 (6.6° off) beats the one at row 1 (38.4° off, but
  // one edge closer).
  {
    TwoPlates u = two_plates(0.1);
    auto left = [](int i, int j) { return std::int32_t(j * 11 + i); };
    auto right = [](int i, int j) { return std::int32_t(121 + j * 11 + i); };
    const SemanticHoleResult d = semantic_hole(u.m, std::vector<std::int32_t>{left(9, 1), right(9, 9), left(1, 5)});
    ASSERT_NO_FATAL_FAILURE(expect_valid_loop(u.m, d));
    ASSERT_EQ(d.gap_edges.size(), 2u);
    EXPECT_EQ(d.gap_edges[0], (std::array<std::int32_t, 2>{left(10, 2), right(0, 2)}));
    EXPECT_EQ(d.gap_edges[1], (std::array<std::int32_t, 2>{right(0, 7), left(10, 7)}));  // 12.5° below the line, as the target
  }
  // A max_gap under the gap joins nothing.
  SemanticHoleParams p;
  p.max_gap = 0.05;
  EXPECT_EQ(semantic_hole(t.m, t.picks, p).status.code, StatusCode::invalid_input);
}

TEST(SemanticHole, PlatesTenEdgesApartAreRefusedNamingThePicks) {
  const TwoPlates t = two_plates(10.0);
  const SemanticHoleResult r = semantic_hole(t.m, t.picks);
  EXPECT_EQ(r.status.code, StatusCode::invalid_input);
  EXPECT_NE(r.status.message.find("pick 1 (node id"), std::string::npos) << r.status.message;
  EXPECT_NE(r.status.message.find("to pick 2 (node id"), std::string::npos) << r.status.message;
  EXPECT_NE(r.status.message.find("max_gap"), std::string::npos) << r.status.message;
  EXPECT_TRUE(r.loop.nodes.empty());
  EXPECT_TRUE(r.gap_edges.empty());
  // A max_gap over the distance joins them.
  SemanticHoleParams p;
  p.max_gap = 10.5;
  const SemanticHoleResult wide = semantic_hole(t.m, t.picks, p);
  ASSERT_NO_FATAL_FAILURE(expect_valid_loop(t.m, wide));
  EXPECT_EQ(wide.gap_edges.size(), 2u);
}

TEST(SemanticHole, BadInputGivesInvalidInputWithoutCrashing) {
  FeModel m;
  auto node = add_grid(m, 1, 4, 4, [](int i, int j) { return glm::dvec3(i, j, 0); });
  const std::int32_t loose = m.push_node(1000, glm::dvec3(9, 9, 9));  // on no shell
  m.finish_read(nullptr);
  auto check = [&](std::vector<std::int32_t> picks, const char* says, const SemanticHoleParams& p = {}) {
    const SemanticHoleResult r = semantic_hole(m, picks, p);
    EXPECT_EQ(r.status.code, StatusCode::invalid_input) << says;
    EXPECT_NE(r.status.message.find(says), std::string::npos) << r.status.message;
    EXPECT_TRUE(r.loop.nodes.empty());
  };
  check({}, "0 picks");
  check({node(0, 0), node(3, 3)}, "2 picks");
  check({node(0, 0), node(3, 0), node(0, 0)}, "picks 0 and 2 are the same node");
  check({node(0, 0), node(3, 0), node(3, 3), node(3, 0)}, "picks 1 and 3 are the same node");
  check({node(0, 0), node(3, 0), 99999}, "pick 2 is node index 99999, out of range");
  check({-1, node(3, 0), node(3, 3)}, "pick 0 is node index -1, out of range");
  check({node(0, 0), loose, node(3, 3)}, "pick 1 (node id 1000) is on no element edge");
  SemanticHoleParams p;
  p.straightness = NAN;
  check({node(1, 1), node(3, 1), node(3, 3)}, "straightness", p);
  p = {};
  p.max_gap = -1.0;
  check({node(1, 1), node(3, 1), node(3, 3)}, "max_gap", p);
  // Three picks in a row on a strip one cell wide: the way back is the other side.
  FeModel strip;
  auto s = add_grid(strip, 1, 10, 1, [](int i, int j) { return glm::dvec3(i, j, 0); });
  strip.finish_read(nullptr);
  const SemanticHoleResult row = semantic_hole(strip, std::vector<std::int32_t>{s(0, 0), s(5, 0), s(10, 0)});
  ASSERT_NO_FATAL_FAILURE(expect_valid_loop(strip, row));
  EXPECT_NEAR(row.length, 22.0, 1e-12);
  // A pick the earlier path must cross is refused, not looped through twice.
  const SemanticHoleResult cut = semantic_hole(strip, std::vector<std::int32_t>{s(0, 0), s(0, 1), s(10, 0), s(10, 1)});
  EXPECT_EQ(cut.status.code, StatusCode::invalid_input);
  EXPECT_NE(cut.status.message.find("no path"), std::string::npos) << cut.status.message;
  // Cancelled before it starts.
  Progress progress;
  progress.cancel();
  EXPECT_EQ(semantic_hole(m, std::vector<std::int32_t>{node(1, 1), node(3, 1), node(3, 3)}, {}, progress).status.code,
            StatusCode::cancelled);
}

// W1000: a loop through four nodes of one mesh of its largest part, near the corners of a
// rectangle across that mesh's two longest extents.
TEST(SemanticHoleDecks, ALoopThroughFourNodesOfAW1000Part) {
  const FeModel m = io::read_fe_file(test::shared_data("fe/pynastran__W1000BOstat.dat")).model;
  std::int32_t part = 0;
  for (std::int32_t p = 1; p < std::int32_t(m.part_count()); ++p)
    if (m.part_shells(p).size() > m.part_shells(part).size()) part = p;
  // The part's shells may form several meshes: keep the one of its first shell (grown by shared nodes).
  const std::vector<std::int32_t> shells = m.part_shells(part);
  std::set<std::int32_t> nodes;
  std::vector<bool> taken(shells.size(), false);
  for (bool grew = true; grew;) {
    grew = false;
    for (std::size_t k = 0; k < shells.size(); ++k) {
      if (taken[k]) continue;
      const auto c = m.shell_corners(std::size_t(shells[k]));
      const int n = m.shell_corner_count(std::size_t(shells[k]));
      bool touches = nodes.empty();
      for (int q = 0; q < n && !touches; ++q) touches = nodes.count(c[q]) > 0;
      if (!touches) continue;
      for (int q = 0; q < n; ++q) nodes.insert(c[q]);
      taken[k] = grew = true;
    }
  }
  glm::dvec3 lo(1e300), hi(-1e300);
  for (auto v : nodes) lo = glm::min(lo, m.node_position(v)), hi = glm::max(hi, m.node_position(v));
  const glm::dvec3 ext = hi - lo;
  int a = 0, b = 1;  // the two longest axes
  for (int k = 0; k < 3; ++k)
    if (ext[k] > ext[a]) a = k;
  b = (a + 1) % 3;
  for (int k = 0; k < 3; ++k)
    if (k != a && ext[k] > ext[b]) b = k;
  std::vector<std::int32_t> picks;
  for (auto [u, w] : {std::pair{0.25, 0.25}, {0.75, 0.25}, {0.75, 0.75}, {0.25, 0.75}}) {
    glm::dvec3 q = 0.5 * (lo + hi);
    q[a] = lo[a] + u * ext[a], q[b] = lo[b] + w * ext[b];
    std::int32_t best = -1;
    for (auto v : nodes)
      if (best < 0 || glm::length(m.node_position(v) - q) < glm::length(m.node_position(best) - q)) best = v;
    picks.push_back(best);
  }
  ASSERT_EQ(std::set<std::int32_t>(picks.begin(), picks.end()).size(), 4u);
  const auto t0 = std::chrono::steady_clock::now();
  const SemanticHoleResult r = semantic_hole(m, picks);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_NO_FATAL_FAILURE(expect_valid_loop(m, r));
  EXPECT_GE(r.loop.nodes.size(), 4u);
  for (auto p : picks) EXPECT_NE(std::find(r.loop.nodes.begin(), r.loop.nodes.end(), p), r.loop.nodes.end());
  EXPECT_TRUE(std::binary_search(r.loop.parts.begin(), r.loop.parts.end(), part));
  std::printf("W1000 part %lld (%zu of its %zu shells): %zu loop nodes, %zu gap edges, length %.4g, %.2f ms\n", (long long)m.part(std::size_t(part)).id,
              std::size_t(std::count(taken.begin(), taken.end(), true)), shells.size(), r.loop.nodes.size(), r.gap_edges.size(), r.length, ms);
}

// W1000's hat-section channel (part 6, its own mesh) sits on the plate of parts 1/12/13 with its
// flange on the plate, sharing no node but a few coincident ones: a loop from two nodes along the
// channel's top to two on the plate beneath jumps twice, each jump under max_gap.
TEST(SemanticHoleDecks, ALoopAcrossTwoIndependentW1000MeshesJumpsTwice) {
  const FeModel m = io::read_fe_file(test::shared_data("fe/pynastran__W1000BOstat.dat")).model;
  std::vector<std::int32_t> picks;
  for (std::int64_t id : {25234, 25264, 281, 187}) picks.push_back(m.find_node(id));  // channel top x 3003, 3303; plate x 3297, 3001
  for (auto p : picks) ASSERT_GE(p, 0);
  double total = 0;
  const auto edges = element_edges(m);
  for (const auto& [a, b] : edges) total += glm::length(m.node_position(b) - m.node_position(a));
  const double max_gap = 3 * total / double(edges.size());
  const auto t0 = std::chrono::steady_clock::now();
  const SemanticHoleResult r = semantic_hole(m, picks);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_NO_FATAL_FAILURE(expect_valid_loop(m, r));
  ASSERT_EQ(r.gap_edges.size(), 2u);
  for (const auto& g : r.gap_edges) EXPECT_LT(glm::length(m.node_position(g[1]) - m.node_position(g[0])), max_gap);
  const std::int32_t channel = m.find_part(6);
  EXPECT_TRUE(std::binary_search(r.loop.parts.begin(), r.loop.parts.end(), channel));
  EXPECT_GE(r.loop.parts.size(), 2u);
  std::printf("W1000 channel to plate: %zu loop nodes, gaps %.3g and %.3g (max_gap %.4g), length %.4g, %.2f ms\n", r.loop.nodes.size(),
              glm::length(m.node_position(r.gap_edges[0][1]) - m.node_position(r.gap_edges[0][0])),
              glm::length(m.node_position(r.gap_edges[1][1]) - m.node_position(r.gap_edges[1][0])), max_gap, r.length, ms);
}

// Random picks anywhere on W1000 (fixed seed): each call gives a valid loop or invalid_input with
// a reason, never another status, a crash or a hang.
TEST(SemanticHoleDecks, RandomPicksOnW1000GiveAValidLoopOrAReason) {
  const FeModel m = io::read_fe_file(test::shared_data("fe/pynastran__W1000BOstat.dat")).model;
  std::mt19937 rng(2024);
  std::uniform_int_distribution<std::int32_t> any(0, std::int32_t(m.node_count()) - 1);
  int ok = 0, refused = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<std::int32_t> picks(3 + trial % 3);
    for (auto& p : picks) p = any(rng);
    const SemanticHoleResult r = semantic_hole(m, picks);
    if (r.status.ok()) {
      ++ok;
      ASSERT_NO_FATAL_FAILURE(expect_valid_loop(m, r));
    } else {
      ++refused;
      EXPECT_EQ(r.status.code, StatusCode::invalid_input) << r.status.message;
      EXPECT_FALSE(r.status.message.empty());
      EXPECT_TRUE(r.loop.nodes.empty());
    }
  }
  std::printf("W1000 random picks: %d loops, %d refused\n", ok, refused);
  EXPECT_GT(ok, 0);
}
