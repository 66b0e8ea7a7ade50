#pragma once
// Synthetic backbones for the cartoon tests: Cα where the test wants them, C and O placed so that
// C→O points along a chosen direction, and the checks every cartoon must pass.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

#include <glm/geometric.hpp>

#include "tessera/mol/cartoon/cartoon.hpp"
#include "tessera/mol/structure/molecule_builder.hpp"

namespace tessera::test {

struct SyntheticResidue {
  glm::vec3 ca{0.0f};
  glm::vec3 co{0.0f, 1.0f, 0.0f};  // C→O direction; zero = no C and O (CA-only)
  std::string resname = "ALA";
  std::string chain = "A";
  bool has_ca = true;
};

inline mol::Molecule make_chain(const std::vector<SyntheticResidue>& residues) {
  mol::MoleculeBuilder b;
  int serial = 1, resid = 1;
  for (const auto& r : residues) {
    auto add = [&](const char* name, glm::vec3 p, int element) {
      mol::AtomRecord a;
      a.position = p;
      a.name = name;
      a.resname = r.resname;
      a.chain = r.chain;
      a.resid = resid;
      a.serial = serial++;
      a.element = element;
      b.add_atom(a);
    };
    add("N", r.ca + glm::vec3(-0.5f, -0.9f, 0.3f), 7);
    add(r.has_ca ? "CA" : "CX", r.ca, 6);
    if (r.co != glm::vec3(0.0f)) {
      const glm::vec3 c = r.ca + glm::vec3(0.6f, 0.3f, 0.9f);
      add("C", c, 6);
      add("O", c + 1.23f * glm::normalize(r.co), 8);
    }
    ++resid;
  }
  return b.finish();
}

/// Cα only (a CA-only model): one atom per residue.
inline mol::Molecule make_ca_only(const std::vector<glm::vec3>& cas, const std::string& resname = "ALA") {
  mol::MoleculeBuilder b;
  for (std::size_t i = 0; i < cas.size(); ++i) {
    mol::AtomRecord a;
    a.position = cas[i];
    a.name = "CA";
    a.resname = resname;
    a.chain = "A";
    a.resid = int(i) + 1;
    a.serial = int(i) + 1;
    a.element = 6;
    b.add_atom(a);
  }
  return b.finish();
}

/// The analytic α-helix: radius 2.3 Å, rise 1.5 Å and 100° per residue, about the z axis.
inline glm::vec3 helix_point(float i) {
  const float a = i * 100.0f * std::numbers::pi_v<float> / 180.0f;
  return {2.3f * std::cos(a), 2.3f * std::sin(a), 1.5f * i};
}

inline std::vector<glm::vec3> straight_points(int n, float spacing = 3.8f) {
  std::vector<glm::vec3> p;
  for (int i = 0; i < n; ++i) p.push_back({spacing * float(i), 0.0f, 0.0f});
  return p;
}

/// Unit normals, finite positions, every index and residue in range.
inline void expect_sane(const mol::CartoonResult& r, const mol::Molecule& m) {
  const auto& g = r.geometry;
  ASSERT_EQ(g.positions.size(), g.normals.size());
  ASSERT_EQ(g.positions.size(), g.vertex_residue.size());
  ASSERT_EQ(g.triangles.size() % 3, 0u);
  int bad_normals = 0, bad_positions = 0, bad_residues = 0;
  for (std::size_t v = 0; v < g.positions.size(); ++v) {
    bad_normals += !(std::abs(glm::length(g.normals[v]) - 1.0f) < 1e-4f);
    bad_positions += !(std::isfinite(g.positions[v].x) && std::isfinite(g.positions[v].y) && std::isfinite(g.positions[v].z));
    bad_residues += g.vertex_residue[v] >= m.residue_count();
  }
  EXPECT_EQ(bad_normals, 0);
  EXPECT_EQ(bad_positions, 0);
  EXPECT_EQ(bad_residues, 0);
  for (auto i : g.triangles) ASSERT_LT(i, g.positions.size());
}

/// Triangles whose face normal points against their vertex normals (inside out), among those with area.
inline int inward_triangles(const mol::CartoonGeometry& g) {
  int inward = 0;
  for (std::size_t t = 0; t < g.triangles.size(); t += 3) {
    const auto a = g.triangles[t], b = g.triangles[t + 1], c = g.triangles[t + 2];
    const glm::vec3 f = glm::cross(g.positions[b] - g.positions[a], g.positions[c] - g.positions[a]);
    if (glm::length(f) < 1e-8f) continue;
    inward += glm::dot(f, g.normals[a] + g.normals[b] + g.normals[c]) <= 0.0f;
  }
  return inward;
}

/// Edges (vertices welded by position) not used by exactly two triangles: 0 for a closed surface,
/// so no gap at any joint.
inline int open_edges(const mol::CartoonGeometry& g) {
  std::map<std::tuple<long, long, long>, std::uint32_t> weld;
  std::vector<std::uint32_t> id(g.positions.size());
  for (std::size_t v = 0; v < g.positions.size(); ++v) {
    const auto& p = g.positions[v];
    auto key = std::make_tuple(std::lround(p.x * 1e4), std::lround(p.y * 1e4), std::lround(p.z * 1e4));
    id[v] = weld.emplace(key, std::uint32_t(weld.size())).first->second;
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (std::size_t t = 0; t < g.triangles.size(); t += 3) {
    const std::uint32_t a = id[g.triangles[t]], b = id[g.triangles[t + 1]], c = id[g.triangles[t + 2]];
    if (a == b || b == c || a == c) continue;  // the arrow's tip
    for (auto e : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) ++uses[{std::min(e.first, e.second), std::max(e.first, e.second)}];
  }
  int open = 0;
  for (const auto& [e, n] : uses) open += n != 2;
  return open;
}

}  // namespace tessera::test
