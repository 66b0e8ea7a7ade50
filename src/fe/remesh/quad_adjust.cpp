#include "tessera/fe/remesh/quad_adjust.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <utility>

#include "tessera/fe/quality/quality_metrics.hpp"

namespace tessera::fe {

namespace {


}  // namespace

void drop_unused_nodes(QuadMesh& mesh) {
  std::vector<std::int32_t> index(mesh.nodes.size(), -1);
  std::vector<glm::dvec3> nodes;
  for (auto& f : mesh.faces)
    for (int k = 0; k < corner_count(f); ++k) {
      auto& v = f[std::size_t(k)];
      if (index[std::size_t(v)] < 0) index[std::size_t(v)] = std::int32_t(nodes.size()), nodes.push_back(mesh.nodes[std::size_t(v)]);
      v = index[std::size_t(v)];
    }
  mesh.nodes = std::move(nodes);
}

std::vector<int> node_degrees(const QuadMesh& mesh, std::vector<char>* boundary) {
  std::vector<std::pair<std::int32_t, std::int32_t>> all;
  for (const auto& f : mesh.faces)
    for (int k = 0; k < corner_count(f); ++k) {
      const std::int32_t a = f[std::size_t(k)], b = f[std::size_t((k + 1) % corner_count(f))];
      all.emplace_back(std::min(a, b), std::max(a, b));
    }
  std::sort(all.begin(), all.end());
  std::vector<int> degree(mesh.nodes.size(), 0);
  if (boundary) boundary->assign(mesh.nodes.size(), 0);
  for (std::size_t i = 0; i < all.size();) {
    std::size_t j = i;
    while (j < all.size() && all[j] == all[i]) ++j;
    ++degree[std::size_t(all[i].first)], ++degree[std::size_t(all[i].second)];
    if (boundary && j - i == 1) (*boundary)[std::size_t(all[i].first)] = (*boundary)[std::size_t(all[i].second)] = 1;
    i = j;
  }
  return degree;
}

int remove_rhombi(QuadMesh& mesh) {
  int removed = 0;
  for (int pass = 0; pass < 50; ++pass) {
    std::vector<char> rim;
    const std::vector<int> degree = node_degrees(mesh, &rim);
    std::vector<char> touched(mesh.nodes.size(), 0);  // one collapse per neighbourhood and pass
    std::vector<std::int32_t> merge(mesh.nodes.size(), -1);
    std::vector<char> gone(mesh.faces.size(), 0);
    int this_pass = 0;
    for (std::size_t fi = 0; fi < mesh.faces.size(); ++fi) {
      const auto& f = mesh.faces[fi];
      if (corner_count(f) != 4) continue;
      bool ok = true;
      for (std::int32_t v : f) ok = ok && !rim[std::size_t(v)] && !touched[std::size_t(v)] && degree[std::size_t(v)] % 2 == 1;
      if (!ok) continue;
      // Degrees alternate low, high, low, high: the low diagonal (0-2 or 1-3) collapses.
      const int d0 = degree[std::size_t(f[0])], d1 = degree[std::size_t(f[1])], d2 = degree[std::size_t(f[2])], d3 = degree[std::size_t(f[3])];
      int a = -1, c = -1;
      if (std::max(d0, d2) < std::min(d1, d3)) a = 0, c = 2;
      else if (std::max(d1, d3) < std::min(d0, d2)) a = 1, c = 3;
      if (a < 0) continue;
      const std::int32_t va = f[std::size_t(a)], vc = f[std::size_t(c)];
      mesh.nodes[std::size_t(va)] = 0.5 * (mesh.nodes[std::size_t(va)] + mesh.nodes[std::size_t(vc)]);
      merge[std::size_t(vc)] = va;
      gone[fi] = 1;
      for (std::int32_t v : f) touched[std::size_t(v)] = 1;
      ++this_pass;
    }
    if (!this_pass) break;
    std::vector<std::array<std::int32_t, 4>> faces;
    for (std::size_t fi = 0; fi < mesh.faces.size(); ++fi) {
      if (gone[fi]) continue;
      auto f = mesh.faces[fi];
      for (int k = 0; k < corner_count(f); ++k)
        if (merge[std::size_t(f[std::size_t(k)])] >= 0) f[std::size_t(k)] = merge[std::size_t(f[std::size_t(k)])];
      // A face that got both ends of a collapsed diagonal loses a corner (or goes).
      std::array<std::int32_t, 4> g{-1, -1, -1, -1};
      int n = 0;
      for (int k = 0; k < corner_count(f); ++k)
        if (std::find(g.begin(), g.begin() + n, f[std::size_t(k)]) == g.begin() + n) g[std::size_t(n++)] = f[std::size_t(k)];
      if (n >= 3) faces.push_back(g);
    }
    mesh.faces = std::move(faces);
    drop_unused_nodes(mesh);
    removed += this_pass;
  }
  return removed;
}

int pair_triangles(QuadMesh& mesh) {
  // Each edge shared by two triangles and nothing else (an edge of three elements is a T-joint
  // line), with the quad the pair would make (in the triangles' orientation).
  std::map<std::pair<std::int32_t, std::int32_t>, std::vector<std::size_t>> at_edge;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const int n = corner_count(mesh.faces[f]);
    for (int k = 0; k < n; ++k) {
      const std::int32_t a = mesh.faces[f][std::size_t(k)], b = mesh.faces[f][std::size_t((k + 1) % n)];
      at_edge[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  }
  struct Candidate {
    double score;  // the quad's smallest angle
    std::size_t t0, t1;
    std::array<std::int32_t, 4> quad;
  };
  std::vector<Candidate> candidates;
  for (const auto& [e, tris] : at_edge) {
    if (tris.size() != 2 || mesh.faces[tris[0]][3] >= 0 || mesh.faces[tris[1]][3] >= 0) continue;
    const auto& t0 = mesh.faces[tris[0]];
    const auto& t1 = mesh.faces[tris[1]];
    // t0 runs ... a -> b ..., t1 runs b -> a; the quad is t0's apex, a, t1's apex, b in t0's order.
    int k0 = 0;
    while (!((t0[std::size_t(k0)] == e.first || t0[std::size_t(k0)] == e.second) &&
             (t0[std::size_t((k0 + 1) % 3)] == e.first || t0[std::size_t((k0 + 1) % 3)] == e.second)))
      ++k0;
    const std::int32_t a = t0[std::size_t(k0)], b = t0[std::size_t((k0 + 1) % 3)], c = t0[std::size_t((k0 + 2) % 3)];
    std::int32_t d = -1;
    bool opposed = false;
    for (int k = 0; k < 3; ++k) {
      if (t1[std::size_t(k)] != a && t1[std::size_t(k)] != b) d = t1[std::size_t(k)];
      opposed |= t1[std::size_t(k)] == b && t1[std::size_t((k + 1) % 3)] == a;
    }
    if (!opposed || d < 0 || d == c) continue;
    const std::array<std::int32_t, 4> q{a, d, b, c};
    const ElementQuality eq = quad_quality({mesh.nodes[std::size_t(q[0])], mesh.nodes[std::size_t(q[1])], mesh.nodes[std::size_t(q[2])],
                                            mesh.nodes[std::size_t(q[3])]});
    if (eq.min_angle_deg < 30 || eq.max_angle_deg > 150 || eq.warping_deg > 20) continue;
    candidates.push_back({eq.min_angle_deg, tris[0], tris[1], q});
  }
  std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) { return x.score > y.score; });
  std::vector<char> taken(mesh.faces.size(), 0);
  std::vector<char> drop(mesh.faces.size(), 0);
  int made = 0;
  for (const Candidate& c : candidates) {
    if (taken[c.t0] || taken[c.t1]) continue;
    taken[c.t0] = taken[c.t1] = 1;
    mesh.faces[c.t0] = c.quad;
    drop[c.t1] = 1;
    ++made;
  }
  std::size_t w = 0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    if (!drop[f]) mesh.faces[w++] = mesh.faces[f];
  mesh.faces.resize(w);
  return made;
}

namespace {

using Edge = std::pair<std::int32_t, std::int32_t>;  // smaller node first
using Face = std::array<std::int32_t, 4>;
Edge edge_of(std::int32_t a, std::int32_t b) { return {std::min(a, b), std::max(a, b)}; }

glm::dvec3 area_vector(const std::vector<glm::dvec3>& nodes, const Face& f) {
  glm::dvec3 n(0.0);  // Newell's: also for a warped quad
  for (int k = 0; k < corner_count(f); ++k) n += glm::cross(nodes[std::size_t(f[std::size_t(k)])], nodes[std::size_t(f[std::size_t((k + 1) % corner_count(f))])]);
  return 0.5 * n;
}

// The boundary of the union of `faces` as one cycle in their orientation, or empty where it is no
// disc bounded by every node of it (a node inside, a pinched node, faces oriented against each other).
std::vector<std::int32_t> union_boundary(const QuadMesh& mesh, const std::vector<std::size_t>& faces) {
  std::map<Edge, int> directed;  // +1 for a -> b with a < b, -1 for b -> a, 2 inside the union
  std::set<std::int32_t> nodes;
  for (std::size_t f : faces)
    for (int k = 0; k < corner_count(mesh.faces[f]); ++k) {
      const std::int32_t a = mesh.faces[f][std::size_t(k)], b = mesh.faces[f][std::size_t((k + 1) % corner_count(mesh.faces[f]))];
      nodes.insert(a);
      int& d = directed[edge_of(a, b)];
      if (d == 2 || d == (a < b ? 1 : -1)) return {};
      d = d != 0 ? 2 : (a < b ? 1 : -1);
    }
  std::map<std::int32_t, std::int32_t> next;
  for (const auto& [e, d] : directed)
    if (d != 2 && !next.emplace(d > 0 ? e.first : e.second, d > 0 ? e.second : e.first).second) return {};  // pinched
  if (next.size() != nodes.size()) return {};
  std::vector<std::int32_t> cycle{next.begin()->first};
  for (std::int32_t v = next.begin()->second; v != cycle.front() && cycle.size() <= next.size(); v = next[v]) cycle.push_back(v);
  return cycle.size() == next.size() ? cycle : std::vector<std::int32_t>{};
}

// A corner's angle in degrees, over 180 where it turns against `normal`.
double corner_angle(const glm::dvec3& prev, const glm::dvec3& p, const glm::dvec3& next, const glm::dvec3& normal) {
  const glm::dvec3 u = prev - p, v = next - p;
  const double a = glm::degrees(std::atan2(glm::length(glm::cross(u, v)), glm::dot(u, v)));
  return glm::dot(glm::cross(v, u), normal) < 0 ? 360 - a : a;
}

// The split of polygon `p` (nodes in face order) into quads without new nodes that is best by
// max-min of `quad_score` (negative rules a quad out). A diagonal must not be an
// edge of the mesh outside the polygon (`outside`), which would then have three faces.
template <class Score, class Outside>
std::vector<Face> best_split(const std::vector<std::int32_t>& p, Score quad_score, Outside outside) {
  const int n = int(p.size());
  const auto at = [&](int i) { return p[std::size_t(i)]; };
  // best[a][b]: the sub-polygon p[a..b] closed by b -> a; two neighbours are just an edge.
  constexpr double none = -1, edge = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> best(std::size_t(n), std::vector<double>(std::size_t(n), none));
  std::vector<std::vector<std::array<int, 2>>> how(std::size_t(n), std::vector<std::array<int, 2>>(std::size_t(n), {-1, -1}));
  for (int a = 0; a + 1 < n; ++a) best[std::size_t(a)][std::size_t(a + 1)] = edge;
  for (int len = 3; len < n; len += 2)
    for (int a = 0; a + len < n; ++a) {
      const int b = a + len;
      if (len < n - 1 && outside(edge_of(at(a), at(b)))) continue;
      double& out = best[std::size_t(a)][std::size_t(b)];
      for (int i = a + 1; i < b; i += 2)
        for (int j = i + 1; j < b; j += 2) {
          const double sub = std::min({best[std::size_t(a)][std::size_t(i)], best[std::size_t(i)][std::size_t(j)], best[std::size_t(j)][std::size_t(b)]});
          if (sub <= out) continue;
          const double s = std::min(sub, quad_score(Face{at(a), at(i), at(j), at(b)}));
          if (s > out) out = s, how[std::size_t(a)][std::size_t(b)] = {i, j};
        }
    }
  std::vector<Face> quads;
  if (best[0][std::size_t(n - 1)] < 0) return quads;
  std::vector<std::array<int, 2>> todo{{0, n - 1}};
  while (!todo.empty()) {
    const auto [a, b] = todo.back();
    todo.pop_back();
    if (b - a < 3) continue;
    const auto [i, j] = how[std::size_t(a)][std::size_t(b)];
    quads.push_back({at(a), at(i), at(j), at(b)});
    todo.push_back({a, i}), todo.push_back({i, j}), todo.push_back({j, b});
  }
  return quads;
}

// How far an element is inside 30..150 degrees and 20 degrees of warping, in degrees (negative:
// outside), every corner turning as `normal`; -1000 where one does not.
template <class At>
double shape_margin(const Face& f, At at, const glm::dvec3& normal) {
  const int n = corner_count(f);
  std::array<glm::dvec3, 4> p;
  for (int k = 0; k < n; ++k) p[std::size_t(k)] = at(f[std::size_t(k)]);
  for (int k = 0; k < n; ++k)
    if (glm::dot(glm::cross(p[std::size_t(k)] - p[std::size_t((k + n - 1) % n)], p[std::size_t((k + 1) % n)] - p[std::size_t(k)]), normal) <= 0) return -1000;
  const ElementQuality q = n == 3 ? tria_quality({p[0], p[1], p[2]}) : quad_quality(p);
  return std::min({q.min_angle_deg - 30, 150 - q.max_angle_deg, 20 - q.warping_deg});
}

// A change: the path's faces (T1, Q1..Qk, T2) become `quads`, nodes move.
struct Patch {
  double margin = 0;  // the worst element's shape_margin after it
  std::vector<std::size_t> faces;
  std::vector<Face> quads;
  std::vector<std::pair<std::int32_t, glm::dvec3>> moves;
  std::vector<std::size_t> around;  // the other faces at moved nodes
};

}  // namespace

int pair_triangles_through_quads(QuadMesh& mesh, int max_quads) {
  int pairs = 0;
  for (int pass = 0; pass < 20; ++pass) {
    std::map<Edge, std::vector<std::size_t>> at_edge;
    std::vector<std::vector<std::size_t>> at_node(mesh.nodes.size());
    for (std::size_t f = 0; f < mesh.faces.size(); ++f)
      for (int k = 0; k < corner_count(mesh.faces[f]); ++k) {
        at_edge[edge_of(mesh.faces[f][std::size_t(k)], mesh.faces[f][std::size_t((k + 1) % corner_count(mesh.faces[f]))])].push_back(f);
        at_node[std::size_t(mesh.faces[f][std::size_t(k)])].push_back(f);
      }
    std::vector<char> rim;
    node_degrees(mesh, &rim);
    std::vector<glm::dvec3> normal(mesh.faces.size());
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) normal[f] = glm::normalize(area_vector(mesh.nodes, mesh.faces[f]));
    // A node may move (within the polygon's plane) off the rim where its elements lie flat (not on a crease).
    std::vector<char> movable(mesh.nodes.size(), 0);
    for (std::size_t v = 0; v < mesh.nodes.size(); ++v) {
      movable[v] = !rim[v] && !at_node[v].empty();
      for (std::size_t f : at_node[v]) movable[v] = movable[v] && glm::dot(normal[f], normal[at_node[v][0]]) > std::cos(glm::radians(10.0));
    }

    // The polygon of `path` split anew; the nodes on its boundary off the rim moved to the best
    // shape of the elements at them. Empty where no element may be out of shape.
    const auto patch_of = [&](const std::vector<std::size_t>& path) -> Patch {
      const std::vector<std::int32_t> polygon = union_boundary(mesh, path);
      if (polygon.size() != 2 * path.size()) return {};  // k quads and two triangles: 2k + 4 edges
      glm::dvec3 plane(0.0);
      for (std::size_t h : path) plane += area_vector(mesh.nodes, mesh.faces[h]);
      if (!(glm::length(plane) > 0)) return {};
      plane = glm::normalize(plane);
      const auto in_path = [&](std::size_t h) { return std::find(path.begin(), path.end(), h) != path.end(); };
      const auto outside = [&](const Edge& e) {
        const auto it = at_edge.find(e);
        return it != at_edge.end() && std::any_of(it->second.begin(), it->second.end(), [&](std::size_t h) { return !in_path(h); });
      };
      // Before the nodes move: rim corners within 30..150 degrees, corners that may move up to
      // flat and a little beyond (the straight runs of a staircase the grid leaves inside the rim).
      const auto loose = [&](const Face& q) {
        double worst = 1000;
        for (int k = 0; k < 4; ++k) {
          const std::int32_t v = q[std::size_t(k)];
          const double a = corner_angle(mesh.nodes[std::size_t(q[std::size_t((k + 3) % 4)])], mesh.nodes[std::size_t(v)], mesh.nodes[std::size_t(q[std::size_t((k + 1) % 4)])], plane);
          worst = std::min(worst, movable[std::size_t(v)] ? std::min(a - 20, 190 - a) : std::min(a - 30, 150 - a));
        }
        return worst;
      };
      Patch patch;
      patch.quads = best_split(polygon, loose, outside);
      if (patch.quads.empty()) return {};
      // The elements at each node that may move, with the normal each keeps.
      std::vector<std::int32_t> free;
      std::vector<std::pair<Face, glm::dvec3>> elements;
      for (const Face& q : patch.quads) elements.emplace_back(q, plane);
      for (std::int32_t v : polygon) {
        if (!movable[std::size_t(v)]) continue;
        free.push_back(v);
        for (std::size_t h : at_node[std::size_t(v)])
          if (!in_path(h) && std::find(patch.around.begin(), patch.around.end(), h) == patch.around.end())
            patch.around.push_back(h), elements.emplace_back(mesh.faces[h], normal[h]);
      }
      std::vector<glm::dvec3> moved(free.size());  // the free nodes' trial positions
      for (std::size_t i = 0; i < free.size(); ++i) moved[i] = mesh.nodes[std::size_t(free[i])];
      const auto old_at = [&](std::int32_t v) { return mesh.nodes[std::size_t(v)]; };
      const auto new_at = [&](std::int32_t v) {
        const auto it = std::find(free.begin(), free.end(), v);
        return it == free.end() ? mesh.nodes[std::size_t(v)] : moved[std::size_t(it - free.begin())];
      };
      const auto margin_at = [&](std::int32_t v) {
        double m = 1000;
        for (const auto& [f, n] : elements)
          if (std::find(f.begin(), f.end(), v) != f.end()) m = std::min(m, shape_margin(f, new_at, n));
        return m;
      };
      // Pattern search in the polygon's plane, coarse to fine, node after node.
      const glm::dvec3 t0 = glm::normalize(glm::cross(plane, std::abs(plane.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
      const glm::dvec3 t1 = glm::cross(plane, t0);
      double length = 0;
      for (std::size_t i = 0; i < polygon.size(); ++i)
        length += glm::length(mesh.nodes[std::size_t(polygon[i])] - mesh.nodes[std::size_t(polygon[(i + 1) % polygon.size()])]);
      length /= double(polygon.size());
      for (double step = 0.2 * length; step > 0.01 * length; step *= 0.5)
        for (int sweep = 0; sweep < 2; ++sweep)
          for (std::size_t i = 0; i < free.size(); ++i) {
            const glm::dvec3 p = moved[i];
            double best = margin_at(free[i]);
            glm::dvec3 to = p;
            for (int d = 0; d < 8; ++d) {
              const double a = d * 0.25 * std::numbers::pi;
              moved[i] = p + step * (std::cos(a) * t0 + std::sin(a) * t1);
              const double m = margin_at(free[i]);
              if (m > best) best = m, to = moved[i];
            }
            moved[i] = to;
          }
      patch.margin = 1000;
      for (std::size_t i = 0; i < elements.size(); ++i) {
        const double m = shape_margin(elements[i].first, new_at, elements[i].second);
        // An old element at a moved node may stay as far out of shape as it was, no further.
        const double floor = i < patch.quads.size() ? 0 : std::min(0.0, shape_margin(elements[i].first, old_at, elements[i].second));
        if (m < floor) return {};
        patch.margin = std::min(patch.margin, m);
      }
      for (std::size_t i = 0; i < free.size(); ++i)
        if (moved[i] != mesh.nodes[std::size_t(free[i])]) patch.moves.emplace_back(free[i], moved[i]);
      patch.faces = path;
      return patch;
    };

    std::vector<Patch> patches;
    std::vector<std::size_t> path;
    // Walks from path.back() to the faces across its edges: quads extend the path up to `quads`, a
    // triangle ends it. The paths from one triangle branch threefold at each quad, so they are
    // walked one length at a time: every path up to kAllPaths quads, then only the shortest
    // that reach a triangle, a bounded number of them.
    constexpr int kAllPaths = 4, kTriesPerTriangle = 48, kStepsPerTriangle = 3000;  // longer paths: the shortest, a bounded number
    int tries = 0, found = 0, steps = 0;
    const auto walk = [&](auto&& self, int quads) -> void {
      const Face& f = mesh.faces[path.back()];
      for (int k = 0; k < corner_count(f) && (quads <= kAllPaths || (tries < kTriesPerTriangle && ++steps < kStepsPerTriangle)); ++k) {
        const auto& across = at_edge.find(edge_of(f[std::size_t(k)], f[std::size_t((k + 1) % corner_count(f))]))->second;
        if (across.size() != 2) continue;
        const std::size_t g = across[0] == path.back() ? across[1] : across[0];
        if (std::find(path.begin(), path.end(), g) != path.end()) continue;
        path.push_back(g);
        if (corner_count(mesh.faces[g]) == 3) {
          if (int(path.size()) == quads + 2 && quads > 0 && g > path.front()) {
            ++tries;
            if (Patch p = patch_of(path); !p.faces.empty()) patches.push_back(std::move(p)), ++found;
          }
        } else if (int(path.size()) <= quads + 1) {
          self(self, quads);
        }
        path.pop_back();
      }
    };
    for (std::size_t t = 0; t < mesh.faces.size(); ++t) {
      if (corner_count(mesh.faces[t]) != 3) continue;
      tries = 0, found = 0, steps = 0;
      for (int quads = 1; quads <= max_quads && !(quads > kAllPaths && (found > 0 || tries >= kTriesPerTriangle || steps >= kStepsPerTriangle)); ++quads)
        path = {t}, walk(walk, quads);
    }
    if (patches.empty()) break;
    // Shorter paths first (fewer elements changed), then the best shapes.
    std::stable_sort(patches.begin(), patches.end(), [](const Patch& x, const Patch& y) {
      return x.faces.size() != y.faces.size() ? x.faces.size() < y.faces.size() : x.margin > y.margin;
    });
    // Patches apart: no face of one changed or moved by another, no diagonal made twice.
    std::vector<char> used(mesh.faces.size(), 0), drop(mesh.faces.size(), 0);
    std::set<Edge> made;
    int this_pass = 0;
    for (const Patch& p : patches) {
      const auto edges = [&](auto&& each) {
        for (const Face& q : p.quads)
          for (int k = 0; k < 4; ++k) each(edge_of(q[std::size_t(k)], q[std::size_t((k + 1) % 4)]));
      };
      bool apart = true;
      for (std::size_t f : p.faces) apart = apart && !used[f];
      for (std::size_t f : p.around) apart = apart && !used[f];
      edges([&](const Edge& e) { apart = apart && !made.count(e); });
      if (!apart) continue;
      for (std::size_t f : p.faces) used[f] = 1;
      for (std::size_t f : p.around) used[f] = 1;
      edges([&](const Edge& e) {
        if (!at_edge.count(e)) made.insert(e);
      });
      for (std::size_t i = 0; i < p.faces.size(); ++i)
        if (i < p.quads.size()) mesh.faces[p.faces[i]] = p.quads[i];
        else drop[p.faces[i]] = 1;
      for (const auto& [v, to] : p.moves) mesh.nodes[std::size_t(v)] = to;
      ++this_pass;
    }
    std::size_t w = 0;
    for (std::size_t f = 0; f < mesh.faces.size(); ++f)
      if (!drop[f]) mesh.faces[w++] = mesh.faces[f];
    mesh.faces.resize(w);
    pairs += this_pass;
  }
  return pairs;
}

}  // namespace tessera::fe
