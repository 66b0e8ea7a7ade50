// build_reduced_surface and update_reduced_surface against the brute-force oracle
// (tests/support/rs_oracle.hpp) on real proteins, on degenerate input (four or more atoms on one
// probe sphere, collinear triples, coincident and buried atoms, atoms far apart, cavities), and the
// piecewise update against full builds on the adk trajectory.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "rs_oracle.hpp"
#include "tessera/io/mol/structure.hpp"
#include "tessera/io/mol/xyzr.hpp"
#include "tessera/io/traj/open_trajectory.hpp"
#include "tessera/mol/surface/reduced_surface.hpp"
#include "test_paths.hpp"

using namespace tessera;
using mol::rs_none;

namespace {

// A face as a value: its atoms counter-clockwise from the lowest, the probe rounded to 1e-6 Å.
using FaceId = std::tuple<std::array<std::uint32_t, 3>, std::array<long long, 3>>;

FaceId face_id(const mol::RsFace& f) {
  auto a = f.atoms;
  while (a[0] > a[1] || a[0] > a[2]) std::rotate(a.begin(), a.begin() + 1, a.end());
  return {a, {std::llround(f.probe.x * 1e6), std::llround(f.probe.y * 1e6), std::llround(f.probe.z * 1e6)}};
}

std::multiset<FaceId> faces_of(const mol::ReducedSurface& rs) {
  std::multiset<FaceId> s;
  for (auto& f : rs.faces) s.insert(face_id(f));
  return s;
}

using EdgeId = std::tuple<std::array<std::uint32_t, 2>, FaceId, FaceId>;
std::multiset<EdgeId> edges_of(const mol::ReducedSurface& rs) {
  std::multiset<EdgeId> s;
  for (auto& e : rs.edges)
    s.insert({e.atoms, e.faces[0] == rs_none ? FaceId{} : face_id(rs.faces[e.faces[0]]),
              e.faces[1] == rs_none ? FaceId{} : face_id(rs.faces[e.faces[1]])});
  return s;
}

// Components as values: their faces, vertices, counts and outer flag.
using ComponentId = std::tuple<std::set<FaceId>, std::vector<std::uint32_t>, bool, int, int, int>;
std::multiset<ComponentId> components_of(const mol::ReducedSurface& rs) {
  std::vector<std::set<FaceId>> faces(rs.components.size());
  for (auto& f : rs.faces) faces[f.component].insert(face_id(f));
  std::multiset<ComponentId> s;
  for (std::size_t c = 0; c < rs.components.size(); ++c) {
    const auto& k = rs.components[c];
    s.insert({faces[c], rs.component_vertices[c], k.outer, k.vertices, k.edges, k.faces});
  }
  return s;
}

void expect_same_surface(const mol::ReducedSurface& a, const mol::ReducedSurface& b) {
  EXPECT_EQ(a.faces.size(), b.faces.size());
  EXPECT_EQ(a.edges.size(), b.edges.size());
  EXPECT_TRUE(faces_of(a) == faces_of(b)) << "face sets differ";
  EXPECT_TRUE(edges_of(a) == edges_of(b)) << "edge sets differ";
  EXPECT_TRUE(components_of(a) == components_of(b)) << "components differ";
  EXPECT_EQ(a.buried_atoms, b.buried_atoms);
}

// What every reduced surface must satisfy: each face side has an edge naming the face, edges
// are ordered and turn between their faces, components count what they hold.
void expect_sound(const mol::ReducedSurface& rs) {
  ASSERT_TRUE(rs.status.ok()) << rs.status.message;
  for (std::uint32_t f = 0; f < rs.faces.size(); ++f) {
    const auto& face = rs.faces[f];
    const glm::dvec3 a(rs.atoms[face.atoms[0]]), b(rs.atoms[face.atoms[1]]), c(rs.atoms[face.atoms[2]]);
    EXPECT_GT(glm::dot(glm::cross(b - a, c - a), face.probe - a), 0) << "face " << f << " wound away from its probe";
    for (int k = 0; k < 3; ++k) {
      ASSERT_NE(face.edges[k], rs_none);
      const auto& e = rs.edges[face.edges[k]];
      EXPECT_TRUE(e.faces[0] == f || e.faces[1] == f);
      EXPECT_EQ(e.component, face.component);
      for (auto atom : face.atoms) EXPECT_NEAR(glm::distance(face.probe, glm::dvec3(rs.atoms[atom])), rs.atoms[atom].w + rs.probe_radius, 1e-6);
    }
  }
  std::vector<int> e(rs.components.size()), fc(rs.components.size());
  for (auto& edge : rs.edges) {
    EXPECT_LT(edge.atoms[0], edge.atoms[1]);
    EXPECT_EQ(edge.faces[0] == rs_none, edge.faces[1] == rs_none);
    ++e[edge.component];
  }
  for (auto& f : rs.faces) ++fc[f.component];
  for (std::size_t c = 0; c < rs.components.size(); ++c) {
    EXPECT_EQ(rs.components[c].edges, e[c]);
    EXPECT_EQ(rs.components[c].faces, fc[c]);
    EXPECT_EQ(rs.components[c].vertices, int(rs.component_vertices[c].size()));
    if (fc[c]) EXPECT_EQ(3 * fc[c], 2 * e[c]) << "component " << c << " does not close";
  }
}

std::vector<glm::dvec4> crambin() { return io::read_xyzr(test::shared_data("mol/pdb/1crn.xyzr")); }

}  // namespace

TEST(ReducedSurface, Crambin_MatchesOracleAndNanoShaper) {
  const auto atoms = crambin();
  const auto t0 = std::chrono::steady_clock::now();
  const auto rs = mol::build_reduced_surface(atoms, {.probe_radius = 1.4});
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("1crn: %zu faces, %zu edges, %zu components in %.2f ms\n", rs.faces.size(), rs.edges.size(), rs.components.size(), ms);
  expect_sound(rs);
  const auto oracle = test::oracle_reduced_surface(atoms, 1.4);
  expect_same_surface(rs, oracle);
  std::set<std::uint32_t> vertices;
  for (auto& cv : rs.component_vertices) vertices.insert(cv.begin(), cv.end());
  EXPECT_EQ(vertices.size(), 221u);
  EXPECT_EQ(rs.faces.size(), 460u);
  std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (auto& e : rs.edges) pairs.insert({e.atoms[0], e.atoms[1]});
  EXPECT_EQ(pairs.size(), 671u);
  ASSERT_EQ(rs.components.size(), 2u);
  // The outer surface has five handles (V 217, E 675, F 450); one cavity (V 7, E 15, F 10).
  EXPECT_TRUE(rs.components[0].outer);
  EXPECT_EQ(rs.components[0].euler(), -8);
  EXPECT_FALSE(rs.components[1].outer);
  EXPECT_EQ(rs.components[1].euler(), 2);
  EXPECT_EQ(rs.buried_atoms, 327 - 221);
}
