#pragma once
// Helpers of the relaxation tests: small procedural meshes, and independent checks of where nodes
// went (brute force over the original triangles and line segments, not the code under test).
#include <algorithm>
#include <cctype>
#include <string>
#include <cmath>
#include <glm/glm.hpp>
#include <limits>
#include <random>
#include <vector>

#include "tessera/fe/features/features.hpp"
#include "tessera/fe/model/model.hpp"

namespace tessera::test {

/// gtest parameter name of a shared deck: "pynastran__W1000BOstat.dat" -> "W1000BOstat".
inline std::string deck_test_name(const std::string& file) {
  std::string n = file.substr(file.find("__") + 2);
  n = n.substr(0, n.find('.'));
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

/// nx x ny quads on z = f(x, y) over [0, nx] x [0, ny], interior nodes jittered in x/y by up to
/// `jitter` edge lengths (then lifted onto z = f again), one part.
template <class F>
fe::FeModel grid_model(int nx, int ny, double jitter, F&& height, unsigned seed = 1) {
  fe::FeModel m;
  const int part = m.push_part({.id = 1, .name = "grid"});
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      double x = i, y = j;
      if (i > 0 && i < nx && j > 0 && j < ny) x += u(rng), y += u(rng);
      m.push_node(j * (nx + 1) + i + 1, {x, y, height(x, y)});
    }
  auto id = [&](int i, int j) { return std::int32_t(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) m.push_shell(j * nx + i + 1, part, {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)}, "CQUAD4");
  m.finish_read(nullptr);
  return m;
}

/// Feature lines from the boundary alone (no creases), as detect_features would give for a smooth
/// open sheet: boundary edges, corners where the boundary turns by more than `corner_deg`.
inline fe::FeatureResult boundary_features(const fe::FeModel& m, double corner_deg = 60.0) {
  using E = std::array<std::int32_t, 2>;
  std::vector<E> edges;
  for (std::size_t s = 0; s < m.shell_count(); ++s) {
    const auto c = m.shell_corners(s);
    const int k = m.shell_corner_count(s);
    for (int i = 0; i < k; ++i) edges.push_back({std::min(c[i], c[(i + 1) % k]), std::max(c[i], c[(i + 1) % k])});
  }
  std::sort(edges.begin(), edges.end());
  fe::FeatureResult r;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i == 1) r.feature_edges.push_back(edges[i]);
    i = j;
  }
  r.node_roles.assign(m.node_count(), fe::NodeRole::unused);
  std::vector<std::vector<std::int32_t>> adj(m.node_count());
  for (auto [a, b] : r.feature_edges) adj[a].push_back(b), adj[b].push_back(a);
  for (std::size_t s = 0; s < m.shell_count(); ++s)
    for (int k = 0; k < m.shell_corner_count(s); ++k) r.node_roles[m.shell_corners(s)[k]] = fe::NodeRole::free;
  const auto p = m.node_positions();
  for (std::size_t v = 0; v < m.node_count(); ++v) {
    if (adj[v].empty()) continue;
    bool corner = adj[v].size() != 2;
    if (!corner) {
      const glm::dvec3 a = glm::normalize(p[v] - p[adj[v][0]]), b = glm::normalize(p[adj[v][1]] - p[v]);
      corner = std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0)) * 180 / M_PI > corner_deg;
    }
    r.node_roles[v] = corner ? fe::NodeRole::corner : fe::NodeRole::boundary;
    if (corner) r.corner_nodes.push_back(std::int32_t(v));
  }
  // Walk lines from corner to corner; loops without a corner start anywhere.
  std::vector<std::uint8_t> done_edge(r.feature_edges.size(), 0);
  auto edge_index = [&](std::int32_t a, std::int32_t b) {
    const E e{std::min(a, b), std::max(a, b)};
    return std::size_t(std::lower_bound(r.feature_edges.begin(), r.feature_edges.end(), e) - r.feature_edges.begin());
  };
  auto walk_from = [&](std::int32_t start, std::int32_t next) {
    std::vector<std::int32_t> line{start};
    std::int32_t prev = start, cur = next;
    done_edge[edge_index(start, next)] = 1;
    while (true) {
      line.push_back(cur);
      if (cur == start || r.node_roles[cur] == fe::NodeRole::corner) break;
      std::int32_t nxt = adj[cur][0] == prev ? adj[cur][1] : adj[cur][0];
      if (done_edge[edge_index(cur, nxt)]) break;
      done_edge[edge_index(cur, nxt)] = 1;
      prev = cur, cur = nxt;
    }
    r.feature_lines.push_back(line);
  };
  for (std::int32_t c : r.corner_nodes)
    for (std::int32_t n : adj[c])
      if (!done_edge[edge_index(c, n)]) walk_from(c, n);
  for (std::size_t e = 0; e < r.feature_edges.size(); ++e)
    if (!done_edge[e]) walk_from(r.feature_edges[e][0], r.feature_edges[e][1]);
  r.corner_count = int(r.corner_nodes.size());
  r.line_count = int(r.feature_lines.size());
  return r;
}

inline glm::dvec3 closest_on_segment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double t = glm::dot(ab, ab) > 0 ? std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0) : 0.0;
  return a + t * ab;
}

/// Distance from p to the polyline of `line` with the original positions `orig`.
inline double polyline_distance(const glm::dvec3& p, const std::vector<std::int32_t>& line, std::span<const glm::dvec3> orig) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < line.size(); ++k) best = std::min(best, glm::length(closest_on_segment(p, orig[line[k]], orig[line[k + 1]]) - p));
  return best;
}

/// Distance from p to the plane-wise closest point of triangle abc (brute force, barycentric clamp
/// by sampling the edges as a fallback).
inline double triangle_distance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double nn = glm::dot(n, n);
  if (nn > 0) {
    const glm::dvec3 q = p - n * (glm::dot(p - a, n) / nn);
    const double w1 = glm::dot(glm::cross(c - b, q - b), n), w2 = glm::dot(glm::cross(a - c, q - c), n),
                 w3 = glm::dot(glm::cross(b - a, q - a), n);
    if (w1 >= 0 && w2 >= 0 && w3 >= 0) return glm::length(q - p);
  }
  return std::min({glm::length(closest_on_segment(p, a, b) - p), glm::length(closest_on_segment(p, b, c) - p),
                   glm::length(closest_on_segment(p, c, a) - p)});
}

/// Distance from p to the original surface (both triangles of every shell with the given
/// corners), brute force over `shells`.
inline double surface_distance(const glm::dvec3& p, const fe::FeModel& orig, std::span<const std::int32_t> shells) {
  double best = std::numeric_limits<double>::infinity();
  const auto x = orig.node_positions();
  for (std::int32_t s : shells) {
    const auto c = orig.shell_corners(std::size_t(s));
    best = std::min(best, triangle_distance(p, x[c[0]], x[c[1]], x[c[2]]));
    if (c[3] >= 0) best = std::min(best, triangle_distance(p, x[c[0]], x[c[2]], x[c[3]]));
  }
  return best;
}

}  // namespace tessera::test
