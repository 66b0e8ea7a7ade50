#include "tessera/fe/remesh/quad_adjust.hpp"

#include <algorithm>
#include <map>
#include <utility>

#include "tessera/fe/quality/quality_metrics.hpp"

namespace tessera::fe {

namespace {

int corners(const std::array<std::int32_t, 4>& f) { return f[3] < 0 ? 3 : 4; }

// Drops unused nodes, renumbering the faces.
void compact(QuadMesh& mesh) {
  std::vector<std::int32_t> index(mesh.nodes.size(), -1);
  std::vector<glm::dvec3> nodes;
  for (auto& f : mesh.faces)
    for (int k = 0; k < corners(f); ++k) {
      auto& v = f[std::size_t(k)];
      if (index[std::size_t(v)] < 0) index[std::size_t(v)] = std::int32_t(nodes.size()), nodes.push_back(mesh.nodes[std::size_t(v)]);
      v = index[std::size_t(v)];
    }
  mesh.nodes = std::move(nodes);
}

}  // namespace

std::vector<int> node_degrees(const QuadMesh& mesh, std::vector<char>* boundary) {
  std::vector<std::pair<std::int32_t, std::int32_t>> all;
  for (const auto& f : mesh.faces)
    for (int k = 0; k < corners(f); ++k) {
      const std::int32_t a = f[std::size_t(k)], b = f[std::size_t((k + 1) % corners(f))];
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
      if (corners(f) != 4) continue;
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
      for (int k = 0; k < corners(f); ++k)
        if (merge[std::size_t(f[std::size_t(k)])] >= 0) f[std::size_t(k)] = merge[std::size_t(f[std::size_t(k)])];
      // A face that got both ends of a collapsed diagonal loses a corner (or goes).
      std::array<std::int32_t, 4> g{-1, -1, -1, -1};
      int n = 0;
      for (int k = 0; k < corners(f); ++k)
        if (std::find(g.begin(), g.begin() + n, f[std::size_t(k)]) == g.begin() + n) g[std::size_t(n++)] = f[std::size_t(k)];
      if (n >= 3) faces.push_back(g);
    }
    mesh.faces = std::move(faces);
    compact(mesh);
    removed += this_pass;
  }
  return removed;
}

int pair_triangles(QuadMesh& mesh) {
  // Each edge shared by two triangles, with the quad the pair would make (in the triangles' orientation).
  std::map<std::pair<std::int32_t, std::int32_t>, std::vector<std::size_t>> at_edge;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    if (mesh.faces[f][3] >= 0) continue;
    for (int k = 0; k < 3; ++k) {
      const std::int32_t a = mesh.faces[f][std::size_t(k)], b = mesh.faces[f][std::size_t((k + 1) % 3)];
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
    if (tris.size() != 2) continue;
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

}  // namespace tessera::fe
