// Edges the rim trim and the snapping onto creases leave almost zero long (two nodes put on the
// same corner of a line): their quad has a corner of nearly 180 degrees and two of nearly 0,
// which no node move mends, while the element without that edge is a good triangle. A quad with
// two opposite corners on one spot goes (its diagonal collapsed).
#include <algorithm>
#include <numeric>
#include <set>

#include "tessera/fe/remesh/quad_adjust.hpp"

namespace tessera::fe {

namespace {

constexpr double kCos30 = 0.8660254037844386;

std::int32_t root_of(std::vector<std::int32_t>& parent, std::int32_t i) {
  while (parent[std::size_t(i)] != i) i = parent[std::size_t(i)] = parent[std::size_t(parent[std::size_t(i)])];
  return i;
}

// Whether an angle of the element lies outside 30..150 degrees.
bool out_of_shape(const QuadMesh& mesh, const std::array<std::int32_t, 4>& f, int n) {
  for (int k = 0; k < n; ++k) {
    const glm::dvec3 at = mesh.nodes[std::size_t(f[std::size_t(k)])];
    const glm::dvec3 a = mesh.nodes[std::size_t(f[std::size_t((k + n - 1) % n)])] - at, b = mesh.nodes[std::size_t(f[std::size_t((k + 1) % n)])] - at;
    const double la = glm::length(a), lb = glm::length(b);
    if (!(la > 0) || !(lb > 0)) return true;
    const double c = glm::dot(a, b) / (la * lb);
    if (c > kCos30 || c < -kCos30) return true;
  }
  return false;
}

}  // namespace

int collapse_short_edges(QuadMesh& mesh, double min_length) {
  std::vector<std::int32_t> parent(mesh.nodes.size());
  std::iota(parent.begin(), parent.end(), 0);
  int collapsed = 0;
  for (const auto& f : mesh.faces) {
    const int n = f[3] < 0 ? 3 : 4;
    if (!out_of_shape(mesh, f, n)) continue;  // a small element of good shape stays one
    for (int k = 0; k < n; ++k) {
      const std::int32_t a = root_of(parent, f[std::size_t(k)]), b = root_of(parent, f[std::size_t((k + 1) % n)]);
      if (a == b || glm::length(mesh.nodes[std::size_t(a)] - mesh.nodes[std::size_t(b)]) >= min_length) continue;
      parent[std::size_t(std::max(a, b))] = std::min(a, b);  // the node kept stays where it was
      ++collapsed;
    }
    // A quad folded flat onto a line, two opposite corners on one spot: its diagonal collapses
    // and the quad goes (its neighbours keep their shapes, two edges become one).
    for (int k = 0; k + 2 < n && n == 4; ++k) {
      const std::int32_t a = root_of(parent, f[std::size_t(k)]), b = root_of(parent, f[std::size_t(k + 2)]);
      if (a == b || glm::length(mesh.nodes[std::size_t(a)] - mesh.nodes[std::size_t(b)]) >= min_length) continue;
      parent[std::size_t(std::max(a, b))] = std::min(a, b);
      ++collapsed;
    }
  }
  if (collapsed == 0) return 0;
  std::vector<std::array<std::int32_t, 4>> kept;
  std::set<std::array<std::int32_t, 4>> seen;  // an element collapsed onto another's nodes goes
  for (const auto& f : mesh.faces) {
    std::array<std::int32_t, 4> g{-1, -1, -1, -1};
    int n = 0;
    for (std::int32_t v : f) {
      if (v < 0) continue;
      const std::int32_t r = root_of(parent, v);
      if (n == 0 || g[std::size_t(n - 1)] != r) g[std::size_t(n++)] = r;
    }
    if (n > 1 && g[std::size_t(n - 1)] == g[0]) g[std::size_t(--n)] = -1;
    if (n < 3 || (n == 4 && (g[0] == g[2] || g[1] == g[3]))) continue;
    std::array<std::int32_t, 4> key = g;
    std::sort(key.begin(), key.end());
    if (!seen.insert(key).second) continue;
    kept.push_back(g);
  }
  mesh.faces = std::move(kept);
  drop_unused_nodes(mesh);
  return collapsed;
}

}  // namespace tessera::fe
