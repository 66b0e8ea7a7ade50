#pragma once
// A brute-force reduced surface, the independent reference for the RS and SES tests: every atom
// triple within reach gives its two probe positions, kept when no other atom intersects them; the
// edges follow from sorting each pair's faces by the probe's angle about the pair's axis and
// keeping the free arcs between neighbours (free tori and isolated atoms tested by one probe
// position). O(n · m³) for m atoms within reach: fine for a few thousand atoms. Generic input
// only (no four atoms on one probe sphere). Follows the conventions of reduced_surface.hpp.
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <span>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/mol/surface/reduced_surface.hpp"

namespace tessera::test {

struct OracleProbe {
  bool ok = false;
  glm::dvec3 up{0.0}, down{0.0};  // up on the side of (a1-a0)x(a2-a0)
};

/// The two probe centres at distance r_i + rp from the three atoms.
inline OracleProbe oracle_probes(const glm::dvec4& a0, const glm::dvec4& a1, const glm::dvec4& a2, double rp) {
  const glm::dvec3 p0(a0), e1 = glm::dvec3(a1) - p0, e2 = glm::dvec3(a2) - p0;
  const double s0 = a0.w + rp, s1 = a1.w + rp, s2 = a2.w + rp;
  const glm::dvec3 n = glm::cross(e1, e2);
  const double nn = glm::dot(n, n);
  if (nn < 1e-18 * glm::dot(e1, e1) * glm::dot(e2, e2)) return {};
  // b - p0 = x e1 + y e2 with 2 e_k.(b - p0) = |e_k|^2 + s0^2 - s_k^2.
  const double r1 = 0.5 * (glm::dot(e1, e1) + s0 * s0 - s1 * s1), r2 = 0.5 * (glm::dot(e2, e2) + s0 * s0 - s2 * s2);
  const double g11 = glm::dot(e1, e1), g12 = glm::dot(e1, e2), g22 = glm::dot(e2, e2), det = g11 * g22 - g12 * g12;
  const double x = (r1 * g22 - r2 * g12) / det, y = (r2 * g11 - r1 * g12) / det;
  const glm::dvec3 b = p0 + x * e1 + y * e2;
  const double h2 = s0 * s0 - glm::dot(b - p0, b - p0);
  if (!(h2 > 0.0)) return {};
  const glm::dvec3 off = n * (std::sqrt(h2) / std::sqrt(nn));
  return {true, b + off, b - off};
}

inline mol::ReducedSurface oracle_reduced_surface(std::span<const glm::dvec4> atoms, double rp) {
  using mol::rs_none;
  mol::ReducedSurface rs;
  rs.probe_radius = rp;
  rs.atoms.assign(atoms.begin(), atoms.end());
  const std::size_t n = atoms.size();
  std::vector<char> valid(n);
  for (std::size_t i = 0; i < n; ++i)
    valid[i] = atoms[i].w > 0 && std::isfinite(atoms[i].x) && std::isfinite(atoms[i].y) && std::isfinite(atoms[i].z);
  rs.ignored_atoms = int(std::count(valid.begin(), valid.end(), 0));
  auto reach = [&](std::size_t i, std::size_t j) {
    return glm::distance(glm::dvec3(atoms[i]), glm::dvec3(atoms[j])) < atoms[i].w + atoms[j].w + 2 * rp;
  };
  std::vector<std::vector<std::uint32_t>> nb(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (i != j && valid[i] && valid[j] && reach(i, j)) nb[i].push_back(std::uint32_t(j));
  auto free_at = [&](const glm::dvec3& p, std::initializer_list<std::uint32_t> skip, std::uint32_t near) {
    for (std::uint32_t k : nb[near]) {
      if (std::find(skip.begin(), skip.end(), k) != skip.end()) continue;
      const double s = atoms[k].w + rp;
      if (glm::dot(p - glm::dvec3(atoms[k]), p - glm::dvec3(atoms[k])) < s * s * (1 - 1e-10)) return false;
    }
    return true;
  };
  // Faces.
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j : nb[i]) {
      if (j <= i) continue;
      for (std::uint32_t k : nb[i]) {
        if (k <= j || !reach(j, k)) continue;
        const OracleProbe pr = oracle_probes(atoms[i], atoms[j], atoms[k], rp);
        if (!pr.ok) continue;
        if (free_at(pr.up, {i, j, k}, i)) rs.faces.push_back({{i, j, k}, pr.up, {rs_none, rs_none, rs_none}, rs_none});
        if (free_at(pr.down, {i, j, k}, i)) rs.faces.push_back({{i, k, j}, pr.down, {rs_none, rs_none, rs_none}, rs_none});
      }
    }
  // Edges: per pair, faces sorted by the probe's angle about a1 - a0, free arcs between neighbours.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> pair_faces;
  for (std::uint32_t f = 0; f < rs.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      auto a = rs.faces[f].atoms[k], b = rs.faces[f].atoms[(k + 1) % 3];
      pair_faces[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  auto torus = [&](std::uint32_t i, std::uint32_t j, glm::dvec3& t, glm::dvec3& u, glm::dvec3& v, double& radius) {
    const glm::dvec3 ai(atoms[i]), d = glm::dvec3(atoms[j]) - ai;
    const double L2 = glm::dot(d, d), si = atoms[i].w + rp, sj = atoms[j].w + rp;
    t = ai + d * (0.5 + (si * si - sj * sj) / (2 * L2));
    radius = std::sqrt(std::max(0.0, si * si - glm::dot(t - ai, t - ai)));
    const glm::dvec3 w = d / std::sqrt(L2);
    u = glm::normalize(glm::cross(w, std::abs(w.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
    v = glm::cross(w, u);
  };
  for (auto& [key, fs] : pair_faces) {
    auto [i, j] = key;
    glm::dvec3 t, u, v;
    double radius;
    torus(i, j, t, u, v, radius);
    std::vector<std::pair<double, std::uint32_t>> ang;
    for (auto f : fs) {
      const glm::dvec3 q = rs.faces[f].probe - t;
      ang.push_back({std::atan2(glm::dot(q, v), glm::dot(q, u)), f});
    }
    std::sort(ang.begin(), ang.end());
    for (std::size_t s = 0; s < ang.size(); ++s) {
      const auto& [a0, f0] = ang[s];
      double a1 = ang[(s + 1) % ang.size()].first;
      if (a1 <= a0) a1 += 2 * M_PI;
      const double mid = 0.5 * (a0 + a1);
      const glm::dvec3 p = t + radius * (std::cos(mid) * u + std::sin(mid) * v);
      if (!free_at(p, {i, j}, i)) continue;
      rs.edges.push_back({{i, j}, {f0, ang[(s + 1) % ang.size()].second}, rs_none});
    }
  }
  for (std::uint32_t e = 0; e < rs.edges.size(); ++e)
    for (auto f : rs.edges[e].faces)
      for (int k = 0; k < 3; ++k) {
        auto a = rs.faces[f].atoms[k], b = rs.faces[f].atoms[(k + 1) % 3];
        if (std::min(a, b) == rs.edges[e].atoms[0] && std::max(a, b) == rs.edges[e].atoms[1]) rs.faces[f].edges[k] = e;
      }
  // Free edges: a pair without faces whose probe circle is free somewhere is free everywhere.
  std::vector<char> has_edge(n);
  for (auto& e : rs.edges) has_edge[e.atoms[0]] = has_edge[e.atoms[1]] = 1;
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j : nb[i]) {
      if (j <= i || pair_faces.count({i, j})) continue;
      glm::dvec3 t, u, v;
      double radius;
      torus(i, j, t, u, v, radius);
      if (radius <= 0) continue;
      if (free_at(t + radius * u, {i, j}, i)) {
        rs.edges.push_back({{i, j}, {rs_none, rs_none}, rs_none});
        has_edge[i] = has_edge[j] = 1;
      }
    }
  // Components: union of faces across edges; free edges with their atoms' surface; isolated atoms alone.
  std::vector<std::uint32_t> parent(rs.faces.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (auto& e : rs.edges)
    if (e.faces[0] != rs_none) parent[find(e.faces[0])] = find(e.faces[1]);
  std::map<std::uint32_t, std::uint32_t> comp_of_root;
  auto new_component = [&] {
    rs.components.emplace_back();
    rs.component_vertices.emplace_back();
    return std::uint32_t(rs.components.size() - 1);
  };
  for (auto& f : rs.faces) {
    auto r = find(std::uint32_t(&f - rs.faces.data()));
    if (!comp_of_root.count(r)) comp_of_root[r] = new_component();
    f.component = comp_of_root[r];
  }
  // A free edge belongs to the surface its atoms are vertices of (a side chain's tip the probe rolls
  // all the way round is part of the protein's surface); free edges whose atoms have no face are
  // joined where they share an atom (a chain of free tori), else each is a free pair.
  std::vector<std::vector<std::uint32_t>> face_components(n);
  for (auto& f : rs.faces)
    for (auto a : f.atoms)
      if (std::find(face_components[a].begin(), face_components[a].end(), f.component) == face_components[a].end())
        face_components[a].push_back(f.component);
  std::vector<std::uint32_t> free_parent(n);
  std::iota(free_parent.begin(), free_parent.end(), 0u);
  auto free_find = [&](std::uint32_t x) {
    while (free_parent[x] != x) x = free_parent[x] = free_parent[free_parent[x]];
    return x;
  };
  for (auto& e : rs.edges)
    if (e.faces[0] == rs_none && face_components[e.atoms[0]].empty() && face_components[e.atoms[1]].empty())
      free_parent[free_find(e.atoms[0])] = free_find(e.atoms[1]);
  std::map<std::uint32_t, std::uint32_t> free_component;
  for (auto& e : rs.edges) {
    if (e.faces[0] != rs_none) {
      e.component = rs.faces[e.faces[0]].component;
    } else if (!face_components[e.atoms[0]].empty() || !face_components[e.atoms[1]].empty()) {
      // An atom lining two surfaces (outside and a cavity) is ambiguous; generic input has none here.
      const auto& fc = !face_components[e.atoms[0]].empty() ? face_components[e.atoms[0]] : face_components[e.atoms[1]];
      e.component = *std::min_element(fc.begin(), fc.end());
    } else {
      const auto root = free_find(e.atoms[0]);
      if (!free_component.count(root)) free_component[root] = new_component();
      e.component = free_component[root];
    }
  }
  for (auto& f : rs.faces)
    for (auto a : f.atoms) rs.component_vertices[f.component].push_back(a);
  for (auto& e : rs.edges)
    for (auto a : e.atoms) rs.component_vertices[e.component].push_back(a);
  for (std::uint32_t i = 0; i < n; ++i) {
    if (!valid[i] || has_edge[i]) continue;
    if (free_at(glm::dvec3(atoms[i]) + glm::dvec3(atoms[i].w + rp, 0, 0), {i}, i)) rs.component_vertices[new_component()].push_back(i);
  }
  std::vector<char> vertex(n);
  for (std::size_t c = 0; c < rs.components.size(); ++c) {
    auto& cv = rs.component_vertices[c];
    std::sort(cv.begin(), cv.end());
    cv.erase(std::unique(cv.begin(), cv.end()), cv.end());
    for (auto a : cv) vertex[a] = 1;
    rs.components[c].vertices = int(cv.size());
  }
  for (auto& f : rs.faces) ++rs.components[f.component].faces;
  for (auto& e : rs.edges) ++rs.components[e.component].edges;
  // A cavity's faces face into it: the RS polyhedron's signed volume is negative.
  std::vector<double> volume(rs.components.size());
  for (auto& f : rs.faces)
    volume[f.component] += glm::dot(glm::dvec3(atoms[f.atoms[0]]), glm::cross(glm::dvec3(atoms[f.atoms[1]]), glm::dvec3(atoms[f.atoms[2]]))) / 6;
  for (std::size_t c = 0; c < rs.components.size(); ++c) rs.components[c].outer = volume[c] >= 0;
  for (std::size_t i = 0; i < n; ++i) rs.buried_atoms += valid[i] && !vertex[i];
  return rs;
}

}  // namespace tessera::test
