// Whole-model edge topology: sorted edge keys (no hash map), union-find components, boundary loops
// traced through the element fan at each node so a pinch node (4 boundary edges) splits its loops.
#include "tessera/fe/topology/topology.hpp"

#include <algorithm>
#include <numeric>

namespace tessera::fe {

std::uint64_t edge_key(std::int32_t a, std::int32_t b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

int distinct_corners(const FeModel& m, std::int32_t s, std::array<std::int32_t, 4>& c) {
  const auto raw = m.shell_corners(s);
  const int n = m.shell_corner_count(s);
  int k = 0;
  for (int i = 0; i < n; ++i)
    if (k == 0 || raw[i] != c[k - 1]) c[k++] = raw[i];
  while (k > 1 && c[k - 1] == c[0]) --k;
  return k;
}

// Bucketed by the lower node (counting sort), then each small bucket sorted: the same order as
// one std::sort over all uses, in a fraction of the time on a million shells.
std::vector<EdgeUse> sorted_edge_uses(const FeModel& m, std::span<const std::int32_t> shells) {
  const std::size_t n = shells.empty() ? m.shell_count() : shells.size();
  auto for_each_use = [&](auto&& f) {
    for (std::size_t i = 0; i < n; ++i) {
      const auto s = shells.empty() ? std::int32_t(i) : shells[i];
      std::array<std::int32_t, 4> c{};
      const int k = distinct_corners(m, s, c);
      for (int j = 0; j < k && k >= 2; ++j) {
        const auto a = c[j], b = c[(j + 1) % k];
        if (a != b && !(k == 2 && j == 1)) f(EdgeUse{edge_key(a, b), s});
      }
    }
  };
  std::vector<std::uint32_t> first(m.node_count() + 1, 0);
  for_each_use([&](const EdgeUse& u) { ++first[std::size_t(u.lo()) + 1]; });
  for (std::size_t i = 1; i < first.size(); ++i) first[i] += first[i - 1];
  std::vector<EdgeUse> uses(first.back());
  {
    std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
    for_each_use([&](const EdgeUse& u) { uses[fill[std::size_t(u.lo())]++] = u; });
  }
  for (std::size_t v = 0; v + 1 < first.size(); ++v)
    if (first[v + 1] - first[v] > 1) std::sort(uses.begin() + first[v], uses.begin() + first[v + 1]);
  return uses;
}

namespace {

struct UnionFind {
  std::vector<std::int32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::int32_t find(std::int32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::int32_t a, std::int32_t b) { a = find(a); b = find(b); if (a != b) parent[std::max(a, b)] = std::min(a, b); }
};

int count_coincident(const FeModel& m, double tol) {
  // Sweep along a generic direction: FE meshes are full of nodes sharing one x (structured rows,
  // tiled copies), which makes an x-sorted window quadratic; a skew unit direction does not.
  const auto pos = m.node_positions();
  const glm::dvec3 dir = glm::normalize(glm::dvec3(1.0, 0.6180339887, 0.4142135624));
  std::vector<std::pair<double, std::int32_t>> order(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) order[i] = {glm::dot(pos[i], dir), std::int32_t(i)};
  std::sort(order.begin(), order.end());
  // A node counts when it lies within tol of a node with a smaller index.
  std::vector<bool> hit(pos.size(), false);
  const double tol2 = tol * tol;
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size() && order[j].first - order[i].first <= tol; ++j) {
      const glm::dvec3 d = pos[order[j].second] - pos[order[i].second];
      if (glm::dot(d, d) <= tol2) hit[std::max(order[i].second, order[j].second)] = true;
    }
  return int(std::count(hit.begin(), hit.end(), true));
}

}  // namespace

namespace {

/// The whole analysis; a cancel between stages throws (analyze_topology turns it into the Status).
TopologyResult analyze(const FeModel& m, const TopologyParams& params, Progress& progress) {
  TopologyResult r;
  std::vector<std::int32_t> shells;
  if (params.only_shells.empty()) {
    shells.resize(m.shell_count());
    std::iota(shells.begin(), shells.end(), 0);
  } else {
    shells.assign(params.only_shells.begin(), params.only_shells.end());
  }

  // Edge uses, sorted by edge.
  std::vector<EdgeUse> uses = sorted_edge_uses(m, shells);
  progress.report(0.25);
  progress.check();
  std::vector<std::array<std::uint64_t, 4>> corner_sets;
  corner_sets.reserve(shells.size());
  for (auto s : shells) {
    std::array<std::int32_t, 4> c{};
    const int k = distinct_corners(m, s, c);
    std::array<std::uint64_t, 4> cs{~0ull, ~0ull, ~0ull, ~0ull};
    for (int i = 0; i < k; ++i) cs[i] = std::uint32_t(c[i]);
    std::sort(cs.begin(), cs.end());
    corner_sets.push_back(cs);
  }
  std::sort(corner_sets.begin(), corner_sets.end());
  progress.check();
  for (std::size_t i = 1; i < corner_sets.size(); ++i)
    if (corner_sets[i] == corner_sets[i - 1]) ++r.duplicate_shell_count;

  // Components and edge classes.
  UnionFind uf(m.shell_count());
  std::vector<std::size_t> boundary_use;  // index into uses of each boundary edge
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i + 1;
    while (j < uses.size() && uses[j].key == uses[i].key) { uf.unite(uses[i].shell, uses[j].shell); ++j; }
    ++r.edge_count;
    const auto lo = std::int32_t(uses[i].key >> 32), hi = std::int32_t(uses[i].key & 0xffffffffu);
    if (j - i == 1) boundary_use.push_back(i);
    else if (j - i >= 3) r.nonmanifold_edges.push_back({lo, hi});
    i = j;
  }
  r.nonmanifold_edge_count = int(r.nonmanifold_edges.size());
  r.boundary_edge_count = int(boundary_use.size());
  r.shell_components.assign(m.shell_count(), -1);
  {
    std::vector<std::int32_t> label(m.shell_count(), -1);
    for (auto s : shells) {
      const auto root = uf.find(s);
      if (label[root] < 0) label[root] = r.component_count++;
      r.shell_components[s] = label[root];
    }
  }

  // Boundary edges oriented as in their shell, and node -> boundary edges (CSR).
  const std::size_t nb = boundary_use.size();
  std::vector<std::int32_t>& be_shell = r.boundary_edge_shells;
  be_shell.resize(nb);
  r.boundary_edges.resize(nb);
  for (std::size_t e = 0; e < nb; ++e) {
    const auto& u = uses[boundary_use[e]];
    const auto lo = std::int32_t(u.key >> 32), hi = std::int32_t(u.key & 0xffffffffu);
    std::array<std::int32_t, 4> c{};
    const int k = distinct_corners(m, u.shell, c);
    std::array<std::int32_t, 2> ed{lo, hi};
    for (int i = 0; i < k; ++i)
      if (c[i] == hi && c[(i + 1) % k] == lo) ed = {hi, lo};
    r.boundary_edges[e] = ed;
    be_shell[e] = u.shell;
  }
  std::vector<std::int32_t> first(m.node_count() + 1, 0), adj(2 * nb);
  for (const auto& e : r.boundary_edges) { ++first[e[0] + 1]; ++first[e[1] + 1]; }
  for (std::size_t i = 1; i < first.size(); ++i) first[i] += first[i - 1];
  {
    std::vector<std::int32_t> fill(first.begin(), first.end() - 1);
    for (std::size_t e = 0; e < nb; ++e) { adj[fill[r.boundary_edges[e][0]]++] = std::int32_t(e); adj[fill[r.boundary_edges[e][1]]++] = std::int32_t(e); }
  }
  auto boundary_edge_of = [&](std::int32_t a, std::int32_t b) -> std::int32_t {
    for (auto i = first[a]; i < first[a + 1]; ++i) {
      const auto& e = r.boundary_edges[adj[i]];
      if ((e[0] == a && e[1] == b) || (e[0] == b && e[1] == a)) return adj[i];
    }
    return -1;
  };
  auto other_shell = [&](std::int32_t a, std::int32_t b, std::int32_t s) -> std::int32_t {
    const auto key = edge_key(a, b);
    auto it = std::lower_bound(uses.begin(), uses.end(), EdgeUse{key, INT32_MIN});
    std::int32_t other = -1;
    int n = 0;
    for (; it != uses.end() && it->key == key; ++it, ++n)
      if (it->shell != s) other = it->shell;
    return n == 2 ? other : -1;  // non-manifold fans are not followed
  };
  // In shell s, the neighbour of node v that is not `not_this`.
  auto fan_neighbor = [&](std::int32_t s, std::int32_t v, std::int32_t not_this) -> std::int32_t {
    std::array<std::int32_t, 4> c{};
    const int k = distinct_corners(m, s, c);
    for (int i = 0; i < k; ++i)
      if (c[i] == v) {
        const auto p = c[(i + k - 1) % k], n = c[(i + 1) % k];
        return p == not_this ? n : p;
      }
    return -1;
  };

  // Trace loops: leave node v through the fan of the incoming edge's shell.
  std::vector<bool> used(nb, false);
  std::vector<std::int32_t> at(m.node_count(), -1);  // position of a node in the walk being traced
  for (std::size_t start = 0; start < nb; ++start) {
    if (used[start]) continue;
    used[start] = true;
    std::vector<std::int32_t> loop{r.boundary_edges[start][0]};
    at[std::size_t(loop[0])] = 0;
    std::int32_t prev = r.boundary_edges[start][0], v = r.boundary_edges[start][1], s = be_shell[start];
    for (std::size_t guard = 0; guard <= nb; ++guard) {
      if (v == loop.front()) break;  // closed
      if (const std::int32_t i = at[std::size_t(v)]; i > 0) {
        // Back at a pinch node of this walk: the stretch since is a closed walk of its own.
        std::vector<std::int32_t> sub(loop.begin() + i, loop.end());
        for (std::int32_t x : sub) at[std::size_t(x)] = -1;
        loop.resize(std::size_t(i));
        if (params.collect_loops) r.boundary_loop_nodes.push_back(std::move(sub));
      }
      at[std::size_t(v)] = std::int32_t(loop.size());
      loop.push_back(v);
      std::int32_t next_edge = -1, cur_s = s, from = prev;
      for (int fan = 0; fan < 64; ++fan) {
        const auto w = fan_neighbor(cur_s, v, from);
        if (w < 0) break;
        const auto be = boundary_edge_of(v, w);
        if (be >= 0) { if (!used[be]) next_edge = be; break; }
        const auto o = other_shell(v, w, cur_s);
        if (o < 0) break;
        cur_s = o; from = w;
      }
      if (next_edge < 0)  // non-manifold fan: take any unused boundary edge at v
        for (auto i = first[v]; i < first[v + 1]; ++i)
          if (!used[adj[i]]) { next_edge = adj[i]; break; }
      if (next_edge < 0) break;  // open chain (only through non-manifold nodes); counted as one loop
      used[next_edge] = true;
      const auto& e = r.boundary_edges[next_edge];
      prev = v;
      v = e[0] == v ? e[1] : e[0];
      s = be_shell[next_edge];
    }
    for (std::int32_t x : loop) at[std::size_t(x)] = -1;
    if (params.collect_loops) r.boundary_loop_nodes.push_back(std::move(loop));
  }

  // Loops = node-connected sets of boundary edges (what independent counts call a loop when
  // T-joint ends leave nodes of odd boundary degree).
  {
    UnionFind nodes(m.node_count());
    for (const auto& e : r.boundary_edges) nodes.unite(e[0], e[1]);
    std::vector<std::int32_t> label(m.node_count(), -1);
    r.boundary_edge_loops.resize(nb);
    for (std::size_t e = 0; e < nb; ++e) {
      const auto root = nodes.find(r.boundary_edges[e][0]);
      if (label[root] < 0) label[root] = r.boundary_loop_count++;
      r.boundary_edge_loops[e] = label[root];
    }
  }

  std::vector<bool> referenced(m.node_count(), false);
  for (auto s : shells) {
    const auto c = m.shell_corners(s);
    for (int i = 0; i < m.shell_corner_count(s); ++i) referenced[c[i]] = true;
  }
  r.unused_node_count = int(std::count(referenced.begin(), referenced.end(), false));
  progress.check();
  if (params.coincident_tolerance > 0) r.coincident_node_count = count_coincident(m, params.coincident_tolerance);
  progress.report(1.0);
  return r;
}

}  // namespace

std::vector<std::int32_t> without_duplicate_shells(const FeModel& m, std::span<const std::int32_t> shells) {
  std::vector<std::int32_t> all(shells.begin(), shells.end());
  if (all.empty())
    for (std::size_t s = 0; s < m.shell_count(); ++s) all.push_back(std::int32_t(s));
  std::vector<std::pair<std::array<std::int32_t, 4>, std::size_t>> sets;  // sorted corner set, position in `all`
  sets.reserve(all.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all[i] < 0 || std::size_t(all[i]) >= m.shell_count()) continue;  // left for the caller to refuse
    std::array<std::int32_t, 4> c{};
    const int k = distinct_corners(m, all[i], c);
    for (int j = k; j < 4; ++j) c[std::size_t(j)] = -1;
    std::sort(c.begin(), c.end());
    sets.push_back({c, i});
  }
  std::sort(sets.begin(), sets.end());
  std::vector<char> drop(all.size(), 0);
  for (std::size_t i = 1; i < sets.size(); ++i)
    if (sets[i].first == sets[i - 1].first) drop[sets[i].second] = 1;  // the later one of the two
  std::vector<std::int32_t> out;
  out.reserve(all.size());
  for (std::size_t i = 0; i < all.size(); ++i)
    if (!drop[i]) out.push_back(all[i]);
  return out;
}

TopologyResult analyze_topology(const FeModel& m, const TopologyParams& params, Progress& progress) {
  TopologyResult r;
  r.status = capture_status([&] { r = analyze(m, params, progress); });
  return r;
}

}  // namespace tessera::fe
