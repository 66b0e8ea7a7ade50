// The deviation map on real decks: nodes moved by known amounts along their (flat) fan normal are
// found exactly that far from the deck as read, every other node at 0; and random displacements
// of every node are measured as VTK's vtkImplicitPolyDataDistance measures them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>

#include "tessera/fe/deviation/deviation.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::fe;

namespace {

FeModel read(const std::string& name) { return io::read_fe_model(test::shared_data("fe/" + name)); }

struct Fan {
  std::vector<std::vector<std::uint32_t>> tris;  // per node: triangles using it
  std::vector<std::vector<std::uint32_t>> nbrs;  // per node: nodes sharing a triangle
};
Fan fans(const TriangleSurface& s) {
  Fan f{std::vector<std::vector<std::uint32_t>>(s.positions.size()), std::vector<std::vector<std::uint32_t>>(s.positions.size())};
  for (std::uint32_t t = 0; t < s.triangles.size() / 3; ++t)
    for (int k = 0; k < 3; ++k) {
      f.tris[s.triangles[3 * t + k]].push_back(t);
      for (int j = 1; j < 3; ++j) f.nbrs[s.triangles[3 * t + k]].push_back(s.triangles[3 * t + (k + j) % 3]);
    }
  return f;
}
glm::dvec3 normal(const TriangleSurface& s, std::uint32_t t) {
  const auto* v = &s.triangles[3 * t];
  return glm::normalize(glm::cross(s.positions[v[1]] - s.positions[v[0]], s.positions[v[2]] - s.positions[v[0]]));
}

// Moves every 2nd eligible node (interior, flat fan, clear of other triangles, not next to a moved node) along its fan normal by
// 0.2% .. 1% of its shortest edge; returns node -> amount (0 for the rest).
std::vector<double> displace_flat_nodes(FeModel& m) {
  const TriangleSurface s = shell_surface(m);
  const Fan f = fans(s);
  std::vector<double> amount(m.node_count(), 0.0);
  std::vector<std::uint8_t> blocked(m.node_count(), 0);
  std::vector<std::int32_t> nodes;
  std::vector<glm::dvec3> to;
  int eligible = 0;
  for (std::uint32_t n = 0; n < m.node_count(); ++n) {
    if (f.tris[n].size() < 3 || blocked[n]) continue;
    const glm::dvec3 nz = normal(s, f.tris[n][0]);
    bool flat = true;
    for (auto t : f.tris[n]) flat = flat && std::abs(glm::dot(normal(s, t), nz)) > 1 - 1e-12;
    // Interior nodes only (every neighbour seen from two triangles): a border node may have an
    // unmerged twin on another part whose surface lies nearer than the displacement.
    bool interior = true;
    for (auto q : f.nbrs[n]) interior = interior && std::count(f.nbrs[n].begin(), f.nbrs[n].end(), q) == 2;
    if (!flat || !interior) continue;
    double h = INFINITY;
    for (auto q : f.nbrs[n]) {
      h = std::min(h, glm::length(s.positions[q] - s.positions[n]));
    }
    // Clear of every other triangle (stacked plates a fraction of an element apart): c, a lower
    // bound of the distance to any triangle outside the fan (the larger of the distances to its
    // plane and to its bounding box), is above h / 10 and the move stays below 0.4 c, so no other
    // triangle comes nearer than the node's own position.
    double c = INFINITY;
    for (std::uint32_t t = 0; t < s.triangles.size() / 3; ++t) {
      const std::uint32_t* v = &s.triangles[3 * t];
      if (v[0] == n || v[1] == n || v[2] == n) continue;
      const glm::dvec3 p = s.positions[n];
      const glm::dvec3 lo = glm::min(glm::min(s.positions[v[0]], s.positions[v[1]]), s.positions[v[2]]);
      const glm::dvec3 hi = glm::max(glm::max(s.positions[v[0]], s.positions[v[1]]), s.positions[v[2]]);
      const double box = glm::length(glm::max(glm::max(lo - p, p - hi), glm::dvec3(0)));
      const double plane = std::abs(glm::dot(p - s.positions[v[0]], normal(s, t)));
      c = std::min(c, std::max(box, plane));
    }
    const bool clear = c > 0.1 * h;
    if (!clear || eligible++ % 2) continue;
    amount[n] = std::min(h * 0.002 * double(1 + nodes.size() % 5), 0.4 * c);
    nodes.push_back(std::int32_t(n));
    to.push_back(s.positions[n] + amount[n] * nz);
    for (auto q : f.nbrs[n]) blocked[q] = 1;
  }
  m.apply_node_moves(nodes, to);
  return amount;
}

void recover_known_displacements(const std::string& deck) {
  const FeModel original = read(deck);
  FeModel moved = read(deck);
  const std::vector<double> amount = displace_flat_nodes(moved);
  std::size_t moved_count = 0;
  for (double a : amount) moved_count += a > 0;
  ASSERT_GT(moved_count, 25u) << deck;
  auto r = deviation(moved, original);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const double size = 2 * original.bounds().radius();
  double expect_max = 0;
  for (std::size_t n = 0; n < amount.size(); ++n) {
    if (std::isnan(r.node_distances[n])) continue;
    EXPECT_NEAR(r.node_distances[n], amount[n], 1e-9 * size) << deck << " node " << moved.node_id(n) << " amount " << amount[n] << " moved by " << glm::length(moved.node_position(n) - original.node_position(n));
    expect_max = std::max(expect_max, amount[n]);
  }
  EXPECT_NEAR(r.max, expect_max, 1e-9 * size);
  // Unmoved nodes are vertices of the reference: 0, or a float rounding above it where another
  // part's triangle passes through the node (T-joints, unmerged twins) and Embree, which ranks
  // triangles in single precision relative to the model centre, finds that one.
  for (std::size_t n = 0; n < amount.size(); ++n)
    if (amount[n] == 0 && !std::isnan(r.node_distances[n])) {
      ASSERT_LE(r.node_distances[n], 1e-7 * size) << moved.node_id(n);
    }
}

}  // namespace

TEST(DeviationDecks, W1000_RecoversKnownNormalDisplacements) { recover_known_displacements("pynastran__W1000BOstat.dat"); }
TEST(DeviationDecks, ISat_RecoversKnownNormalDisplacements) { recover_known_displacements("pynastran__ISat_Dploy_Sm.dat"); }

TEST(DeviationDecks, W1000_RandomDisplacementsMatchVtk) {
  const FeModel original = read("pynastran__W1000BOstat.dat");
  FeModel moved = read("pynastran__W1000BOstat.dat");
  const double size = 2 * original.bounds().radius();
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 2e-3 * size);
  std::vector<std::int32_t> nodes(moved.node_count());
  std::vector<glm::dvec3> to(moved.node_count());
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    nodes[n] = std::int32_t(n);
    to[n] = moved.node_position(n) + glm::dvec3(g(rng), g(rng), g(rng));
  }
  moved.apply_node_moves(nodes, to);
  DeviationParams p;
  p.sample_elements = false;
  auto r = deviation(moved, original, p);
  ASSERT_TRUE(r.status.ok());

  const TriangleSurface ref = shell_surface(original);
  const auto dir = test::out_dir("fe_deviation");
  const auto in = dir / "w1000_in.bin", out = dir / "w1000_out.bin";
  {
    std::ofstream f(in, std::ios::binary);
    const std::int64_t head[3] = {std::int64_t(ref.positions.size()), std::int64_t(ref.triangles.size() / 3),
                                  std::int64_t(moved.node_count())};
    f.write(reinterpret_cast<const char*>(head), sizeof head);
    f.write(reinterpret_cast<const char*>(ref.positions.data()), std::streamsize(ref.positions.size() * sizeof(glm::dvec3)));
    for (auto i : ref.triangles) {
      const std::int64_t v = i;
      f.write(reinterpret_cast<const char*>(&v), sizeof v);
    }
    f.write(reinterpret_cast<const char*>(to.data()), std::streamsize(to.size() * sizeof(glm::dvec3)));
  }
  const std::string cmd = "/usr/bin/python3 " + test::source_dir("tests/unit/fe_deviation/vtk_distance.py").string() + " " +
                          in.string() + " " + out.string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd << " failed (python3-vtk9, scripts/install-deps.sh)";
  std::vector<double> vtk_d(moved.node_count());
  std::ifstream f(out, std::ios::binary);
  f.read(reinterpret_cast<char*>(vtk_d.data()), std::streamsize(vtk_d.size() * sizeof(double)));
  ASSERT_TRUE(f);
  std::size_t compared = 0;
  double sum = 0;
  for (std::size_t n = 0; n < vtk_d.size(); ++n) {
    if (std::isnan(r.node_distances[n])) continue;
    ++compared;
    sum += vtk_d[n];
    // Embree ranks triangles in float: a tie between two triangles may resolve to the other one.
    EXPECT_NEAR(r.node_distances[n], vtk_d[n], 1e-6 * size) << "node " << moved.node_id(n);
  }
  EXPECT_GT(compared, 5000u);
  EXPECT_NEAR(r.mean, sum / double(compared), 1e-6 * size);
}
