// Semantic holes (thesis §2.4.3). One Tracer per call:
//   [graph]    the element edges of the whole model (fe/topology's edge use), their lengths,
//              feature flags (fe/features) and the meshes (node-connected edge sets);
//   [path]     A* between two nodes of one mesh: cost = ∫ (factor + straightness · d / ℓ̄) ds
//              per edge at its midpoint, factor = preferred_cost on feature and boundary edges;
//   [connect]  the jump between two meshes: node pairs within max_gap (surface distance from the
//              BVH, nearest node from a grid, mutual nearest), best by ρ, then |d_j|, then Δ_j;
//   [loop]     the segments pick to pick, the checks, measure_loop and the loop's parts.
// docs/holes_semantic.md explains each choice.
#include "tessera/fe/holes/semantic_hole.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <numeric>
#include <queue>
#include <string>

#include "tessera/core/spatial_grid.hpp"
#include "tessera/core/triangle_bvh.hpp"
#include "tessera/fe/features/features.hpp"
#include "tessera/fe/topology/topology.hpp"

namespace tessera::fe {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Connection ranking: angles ρ within this of the best tie (then |d_j| decides), |d_j| within
// this share of the model's mean edge length tie (then Δ_j decides).
constexpr double kAngleTie = 2.0 * std::numbers::pi / 180.0;
constexpr double kLengthTie = 1e-6;
// A* checks for cancel every this many expanded nodes.
constexpr int kCheckEvery = 4096;

double segment_distance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double l2 = glm::dot(ab, ab);
  const double t = l2 > 0 ? std::clamp(glm::dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

bool finite(const glm::dvec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

struct Candidate {
  std::int32_t near = -1, far = -1;  // v_j1 on the current mesh, v_j2 on the target mesh
  double rho = 0, dj = 0, gap = 0;   // angle ρ (rad), |d_j|, Δ_j
};

class Tracer {
 public:
  Tracer(const FeModel& m, const SemanticHoleParams& p, Progress& progress) : m_(m), p_(p), progress_(progress) {}

  SemanticHoleResult run(std::span<const std::int32_t> picks) {
    check_params();
    check_pick_indices(picks);
    progress_.set_stage("semantic hole");
    build_graph();
    check_picks_on_mesh(picks);
    max_gap_ = p_.max_gap ? *p_.max_gap : 3.0 * mean_length_;
    trace(picks);
    return finish(picks);
  }

 private:
  // ---- [graph] ----
  void build_graph() {
    TopologyParams tp;
    tp.coincident_tolerance = 0;
    tp.collect_loops = false;
    const TopologyResult topo = analyze_topology(m_, tp, progress_);
    throw_if_failed(topo.status);
    shell_component_ = topo.shell_components;
    FeatureParams fp;
    fp.crease_angle = p_.feature_angle;
    const FeatureResult features = detect_features(m_, fp, progress_);
    throw_if_failed(features.status);
    progress_.check();

    uses_ = sorted_edge_uses(m_);
    const std::size_t n = m_.node_count();
    std::vector<std::int32_t> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](std::int32_t x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    adj_first_.assign(n + 1, 0);
    double total = 0;
    std::size_t f = 0;  // features.feature_edges are sorted like the keys
    for (std::size_t i = 0; i < uses_.size();) {
      std::size_t j = i;
      while (j < uses_.size() && uses_[j].key == uses_[i].key) ++j;
      const std::int32_t a = uses_[i].lo(), b = uses_[i].hi();
      const double len = glm::length(m_.node_position(b) - m_.node_position(a));
      if (std::isfinite(len)) {
        while (f < features.feature_edges.size() && edge_key(features.feature_edges[f][0], features.feature_edges[f][1]) < uses_[i].key) ++f;
        const bool feature = f < features.feature_edges.size() && edge_key(features.feature_edges[f][0], features.feature_edges[f][1]) == uses_[i].key;
        edges_.push_back({uses_[i].key, a, b, std::int32_t(i), std::int32_t(j), len, feature || j - i == 1});
        ++adj_first_[a + 1], ++adj_first_[b + 1];
        total += len;
        if (const auto ra = find(a), rb = find(b); ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
      }
      i = j;
    }
    mean_length_ = edges_.empty() ? 0.0 : total / double(edges_.size());
    for (std::size_t v = 0; v < n; ++v) adj_first_[v + 1] += adj_first_[v];
    adj_.resize(adj_first_.back());
    std::vector<std::int32_t> fill(adj_first_.begin(), adj_first_.end() - 1);
    for (std::size_t e = 0; e < edges_.size(); ++e) {
      adj_[fill[edges_[e].a]++] = std::int32_t(e);
      adj_[fill[edges_[e].b]++] = std::int32_t(e);
    }
    mesh_.assign(n, -1);
    std::vector<std::int32_t> id(n, -1);
    for (std::size_t v = 0; v < n; ++v) {
      if (adj_first_[v + 1] == adj_first_[v]) continue;
      auto& r = id[find(std::int32_t(v))];
      if (r < 0) r = mesh_count_++;
      mesh_[v] = r;
    }
    dist_.assign(n, kInf);
    prev_.assign(n, -1);
    mark_.assign(n, 0);
    on_loop_.assign(n, 0);
    pending_.assign(n, 0);
  }

  std::int32_t other(std::int32_t e, std::int32_t v) const { return edges_[e].a == v ? edges_[e].b : edges_[e].a; }
  glm::dvec3 pos(std::int32_t v) const { return m_.node_position(std::size_t(v)); }
  // A node a path may enter: not on the loop and not a pick still to come, or the target itself.
  bool open(std::int32_t v, std::int32_t target) const { return v == target || (!on_loop_[v] && !pending_[v]); }

  // ---- [path] ----
  // Cheapest path from `from` to `to` on one mesh through open nodes, straight line a-b; empty when none.
  std::vector<std::int32_t> path(std::int32_t from, std::int32_t to, const glm::dvec3& a, const glm::dvec3& b) {
    if (from == to) return {from};
    const double h_factor = std::min(p_.preferred_cost, 1.0);
    const double per_length = mean_length_ > 0 ? p_.straightness / mean_length_ : 0.0;
    const glm::dvec3 goal = pos(to);
    struct Item {
      double f, g;
      std::int32_t v;
      bool operator>(const Item& o) const { return f > o.f || (f == o.f && v > o.v); }
    };
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    std::vector<std::int32_t> touched{from};
    dist_[from] = 0;
    queue.push({h_factor * glm::length(goal - pos(from)), 0.0, from});
    int popped = 0;
    bool found = false;
    while (!queue.empty()) {
      const Item top = queue.top();
      queue.pop();
      if (top.g > dist_[top.v]) continue;  // superseded
      if (top.v == to) { found = true; break; }
      if (++popped % kCheckEvery == 0) progress_.check();
      for (std::int32_t k = adj_first_[top.v]; k < adj_first_[top.v + 1]; ++k) {
        const Edge& e = edges_[adj_[k]];
        const std::int32_t w = other(adj_[k], top.v);
        if (!open(w, to)) continue;
        const glm::dvec3 mid = 0.5 * (pos(e.a) + pos(e.b));
        const double cost = e.length * ((e.preferred ? p_.preferred_cost : 1.0) + per_length * segment_distance(mid, a, b));
        const double g = top.g + cost;
        if (g < dist_[w]) {
          if (dist_[w] == kInf) touched.push_back(w);
          dist_[w] = g, prev_[w] = top.v;
          queue.push({g + h_factor * glm::length(goal - pos(w)), g, w});
        }
      }
    }
    std::vector<std::int32_t> out;
    if (found)
      for (std::int32_t v = to; v >= 0; v = v == from ? -1 : prev_[v]) out.push_back(v);
    std::reverse(out.begin(), out.end());
    for (auto v : touched) dist_[v] = kInf, prev_[v] = -1;
    return out;
  }

  // Nodes reachable from `start` through open nodes (start itself counts), marked with `stamp`.
  std::vector<std::int32_t> reachable(std::int32_t start, std::uint32_t stamp) {
    std::vector<std::int32_t> out{start};
    mark_[start] = stamp;
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (i % kCheckEvery == 0) progress_.check();
      const std::int32_t v = out[i];
      for (std::int32_t k = adj_first_[v]; k < adj_first_[v + 1]; ++k)
        if (const std::int32_t w = other(adj_[k], v); mark_[w] != stamp && open(w, -1)) mark_[w] = stamp, out.push_back(w);
    }
    return out;
  }

  // ---- [connect] ----
  // The grid over the nodes and each mesh's triangles, at the first jump.
  void build_search() {
    if (!mesh_tris_.empty()) return;
    mesh_tris_.resize(std::size_t(mesh_count_));
    bvh_.resize(std::size_t(mesh_count_));
    for (std::size_t s = 0; s < m_.shell_count(); ++s) {
      std::array<std::int32_t, 4> c{};
      const int k = distinct_corners(m_, std::int32_t(s), c);
      for (int t = 1; t + 1 < k; ++t) {
        const std::array<std::int32_t, 3> tri{c[0], c[t], c[t + 1]};
        if (!finite(pos(tri[0])) || !finite(pos(tri[1])) || !finite(pos(tri[2])) || mesh_[tri[0]] < 0) continue;
        for (auto v : tri) mesh_tris_[std::size_t(mesh_[tri[0]])].push_back(std::uint32_t(v));
      }
    }
    // Nodes no triangle uses may be non-finite: kept out of the BVHs' bounds and the grid.
    safe_.assign(m_.node_positions().begin(), m_.node_positions().end());
    for (auto& q : safe_)
      if (!finite(q)) q = glm::dvec3(0.0);
    std::vector<glm::vec3> points(m_.node_count());
    for (std::size_t v = 0; v < points.size(); ++v) points[v] = mesh_[v] >= 0 ? glm::vec3(safe_[v]) : glm::vec3(NAN);
    grid_ = SpatialGrid(points, float(std::max(max_gap_, 1e-3 * mean_length_)));
  }

  // The BVH of one mesh's triangles (quads split at their first corner), built when first asked.
  const TriangleBvh& bvh(std::int32_t mesh) {
    auto& b = bvh_[std::size_t(mesh)];
    if (!b) b = std::make_unique<TriangleBvh>(safe_, mesh_tris_[std::size_t(mesh)]);
    return *b;
  }

  // The node marked `stamp` nearest to q within `radius` (ties: lower index) and its distance; -1 if none.
  std::pair<std::int32_t, double> nearest(const glm::dvec3& q, double radius, std::uint32_t stamp) const {
    std::int32_t best = -1;
    double best_d = kInf;
    const float r = float(radius) * (1.0f + 1e-5f) + 1e-30f;  // the grid measures in float
    grid_.for_each_within(glm::vec3(q), r, [&](std::uint32_t i, float) {
      if (mark_[i] != stamp) return;
      const double d = glm::length(pos(std::int32_t(i)) - q);
      if (d <= radius && (d < best_d || (d == best_d && std::int32_t(i) < best))) best = std::int32_t(i), best_d = d;
    });
    return {best, best_d};
  }

  // The segment from pick `i` (node from) to the next (node to) on another mesh.
  void connect(std::size_t i, std::size_t next, std::int32_t from, std::int32_t to) {
    build_search();
    const std::uint32_t here = ++stamp_, there = ++stamp_;
    const std::vector<std::int32_t> near_nodes = reachable(from, here);
    reachable(to, there);
    const glm::dvec3 vs = pos(from), dt = pos(to) - vs;
    const TriangleBvh& target = bvh(mesh_[to]);
    std::vector<Candidate> found;
    for (std::size_t k = 0; k < near_nodes.size(); ++k) {
      if (k % 256 == 0) progress_.check();
      const std::int32_t v = near_nodes[k];
      if (!target.closest_point(pos(v), max_gap_)) continue;  // the thesis's test: the surface distance first
      const auto [w, gap] = nearest(pos(v), max_gap_, there);
      if (w < 0 || nearest(pos(w), gap, here).second < gap) continue;  // mutual nearest only: v is (one of) w's nearest
      Candidate c{v, w, 0.0, glm::length(pos(v) - vs), gap};
      const double l = glm::length(dt) * c.dj;
      if (l > 0) c.rho = std::acos(std::clamp(glm::dot(dt, pos(v) - vs) / l, -1.0, 1.0));
      found.push_back(c);
    }
    if (found.empty()) throw Error(StatusCode::invalid_input, no_connection(i, next, from, to));
    // ρ first, |d_j| among the near-best angles, Δ_j among the near-shortest.
    const double rho = std::min_element(found.begin(), found.end(), [](auto& x, auto& y) { return x.rho < y.rho; })->rho;
    std::erase_if(found, [&](const Candidate& c) { return c.rho > rho + kAngleTie; });
    const double dj = std::min_element(found.begin(), found.end(), [](auto& x, auto& y) { return x.dj < y.dj; })->dj;
    std::erase_if(found, [&](const Candidate& c) { return c.dj > dj + kLengthTie * mean_length_; });
    const Candidate best = *std::min_element(found.begin(), found.end(), [](auto& x, auto& y) {
      return x.gap < y.gap || (x.gap == y.gap && std::pair(x.near, x.far) < std::pair(y.near, y.far));
    });
    append(path(from, best.near, vs, pos(best.near)), i, next);
    gap_edges_.push_back({best.near, best.far});
    loop_.push_back(best.far);  // best.far may be `to` itself, or the first pick when closing
    if (best.far != loop_.front()) on_loop_[best.far] = 1, pending_[best.far] = 0;
    append(path(best.far, to, pos(best.far), pos(to)), i, next);
  }

  std::string no_connection(std::size_t i, std::size_t next, std::int32_t from, std::int32_t to) {
    // How close the meshes come at all (blocked nodes included), for the message.
    double closest = kInf;
    const TriangleBvh& target = bvh(mesh_[to]);
    for (std::size_t v = 0; v < m_.node_count(); ++v)
      if (mesh_[v] == mesh_[from])
        if (auto c = target.closest_point(pos(std::int32_t(v)), closest)) closest = std::min(closest, c->distance);
    char why[400];
    if (closest > max_gap_)
      std::snprintf(why, sizeof why,
                    "semantic hole: no path from pick %zu (node id %lld) to pick %zu (node id %lld): they lie on independent meshes "
                    "%.4g apart, farther than max_gap %.4g (pick a node on each mesh between them, or raise max_gap)",
                    i, (long long)m_.node_id(from), next, (long long)m_.node_id(to), closest, max_gap_);
    else
      std::snprintf(why, sizeof why,
                    "semantic hole: no path from pick %zu (node id %lld) to pick %zu (node id %lld): their meshes come %.4g close, "
                    "but no free node pair lies within max_gap %.4g (the nodes there lie farther apart, or are on the loop so far or cut off by it)",
                    i, (long long)m_.node_id(from), next, (long long)m_.node_id(to), closest, max_gap_);
    return why;
  }

  // ---- [loop] ----
  // Adds a path's nodes after its first (already the loop's last) to the loop.
  void append(const std::vector<std::int32_t>& p, std::size_t i, std::size_t next) {
    if (p.empty()) {
      char why[240];
      std::snprintf(why, sizeof why,
                    "semantic hole: no path from pick %zu (node id %lld) to pick %zu (node id %lld) along element edges that avoids the loop "
                    "so far (pick them in order around the hole)",
                    i, (long long)m_.node_id(std::size_t(picks_[i])), next, (long long)m_.node_id(std::size_t(picks_[next])));
      throw Error(StatusCode::invalid_input, why);
    }
    for (std::size_t k = 1; k < p.size(); ++k) {
      loop_.push_back(p[k]);
      on_loop_[p[k]] = 1;
      pending_[p[k]] = 0;
    }
  }

  void trace(std::span<const std::int32_t> picks) {
    picks_ = picks;
    const std::size_t n = picks.size();
    for (auto v : picks) pending_[v] = 1;
    loop_.push_back(picks[0]);
    on_loop_[picks[0]] = 1, pending_[picks[0]] = 0;
    for (std::size_t i = 0; i < n; ++i) {
      progress_.check();
      progress_.report(0.2 + 0.8 * double(i) / double(n));
      const std::size_t next = (i + 1) % n;
      const std::int32_t from = picks[i], to = picks[next];
      if (mesh_[from] == mesh_[to]) append(path(from, to, pos(from), pos(to)), i, next);
      else connect(i, next, from, to);
    }
    loop_.pop_back();  // the walk returned to the first pick
  }

  SemanticHoleResult finish(std::span<const std::int32_t> picks) {
    std::vector<std::int32_t> sorted = loop_;
    std::sort(sorted.begin(), sorted.end());
    if (auto it = std::adjacent_find(sorted.begin(), sorted.end()); it != sorted.end()) {
      char why[200];
      std::snprintf(why, sizeof why, "semantic hole: the loop passes node id %lld twice", (long long)m_.node_id(*it));
      throw Error(StatusCode::invalid_input, why);
    }
    SemanticHoleResult r;
    r.gap_edges = gap_edges_;
    r.loop = measure_loop(m_, loop_, true);
    BoundaryLoop& l = r.loop;
    l.kind = LoopClass::hole;
    l.flat = l.flatness <= HoleParams{}.flat_tolerance;
    l.reason = "semantic: " + std::to_string(picks.size()) + " picks";
    // Parts, component, extent and direction from the shells along the loop's element edges.
    int with = 0, against = 0;
    std::vector<std::int32_t> components;
    std::vector<std::uint8_t> has_edge(loop_.size(), 0);
    for (std::size_t k = 0; k < loop_.size(); ++k) {
      const std::int32_t a = loop_[k], b = loop_[(k + 1) % loop_.size()];
      const std::uint64_t key = edge_key(a, b);
      auto e = std::lower_bound(edges_.begin(), edges_.end(), key, [](const Edge& x, std::uint64_t y) { return x.key < y; });
      if (e == edges_.end() || e->key != key) continue;  // a gap edge
      has_edge[k] = has_edge[(k + 1) % loop_.size()] = 1;
      for (std::int32_t u = e->first_use; u < e->end_use; ++u) {
        const std::int32_t s = uses_[u].shell;
        l.parts.push_back(m_.shell_part(std::size_t(s)));
        if (std::size_t(s) < shell_component_.size()) components.push_back(shell_component_[std::size_t(s)]);
        std::array<std::int32_t, 4> c{};
        const int nc = distinct_corners(m_, s, c);
        for (int q = 0; q < nc; ++q)
          if (c[q] == a) (c[(q + 1) % nc] == b ? with : against)++;
      }
    }
    l.runs_with_shells = with > against;
    // A node whose both loop edges are gaps: the parts of its shells.
    std::vector<std::uint8_t> lone(m_.node_count(), 0);
    bool any_lone = false;
    for (std::size_t k = 0; k < loop_.size(); ++k)
      if (!has_edge[k]) lone[loop_[k]] = 1, any_lone = true;
    std::sort(components.begin(), components.end());
    components.erase(std::unique(components.begin(), components.end()), components.end());
    l.component = components.size() == 1 ? components[0] : -1;
    glm::dvec3 lo(kInf), hi(-kInf);
    for (std::size_t s = 0; s < m_.shell_count(); ++s) {
      const auto c = m_.shell_corners(s);
      const int nc = m_.shell_corner_count(s);
      if (any_lone)
        for (int q = 0; q < nc; ++q)
          if (c[q] >= 0 && lone[c[q]]) l.parts.push_back(m_.shell_part(s));
      if (s < shell_component_.size() && std::binary_search(components.begin(), components.end(), shell_component_[s]))
        for (int q = 0; q < nc; ++q) lo = glm::min(lo, pos(c[q])), hi = glm::max(hi, pos(c[q]));
    }
    l.extent = hi.x >= lo.x ? glm::length(hi - lo) : 0.0;
    std::sort(l.parts.begin(), l.parts.end());
    l.parts.erase(std::unique(l.parts.begin(), l.parts.end()), l.parts.end());
    r.length = l.perimeter;
    progress_.report(1.0);
    return r;
  }

  // ---- checks ----
  void check_params() const {
    for (const FieldInfo& f : semantic_hole_fields.fields()) check_value(f, f.get(&p_));
    if (p_.max_gap && !std::isfinite(*p_.max_gap)) throw Error(StatusCode::invalid_input, "semantic hole: \"max_gap\" must be finite");
  }

  void check_pick_indices(std::span<const std::int32_t> picks) const {
    char why[300];
    if (picks.size() < 3) {
      std::snprintf(why, sizeof why, "semantic hole: %zu picks; a loop needs at least 3 nodes", picks.size());
      throw Error(StatusCode::invalid_input, why);
    }
    for (std::size_t i = 0; i < picks.size(); ++i)
      if (picks[i] < 0 || std::size_t(picks[i]) >= m_.node_count()) {
        std::snprintf(why, sizeof why, "semantic hole: pick %zu is node index %d, out of range (the model has %zu nodes)", i, picks[i],
                      m_.node_count());
        throw Error(StatusCode::invalid_input, why);
      }
    std::vector<std::pair<std::int32_t, std::size_t>> order;
    for (std::size_t i = 0; i < picks.size(); ++i) order.push_back({picks[i], i});
    std::sort(order.begin(), order.end());
    for (std::size_t k = 1; k < order.size(); ++k)
      if (order[k].first == order[k - 1].first) {
        std::snprintf(why, sizeof why, "semantic hole: picks %zu and %zu are the same node (id %lld); a loop passes each node once",
                      order[k - 1].second, order[k].second, (long long)m_.node_id(std::size_t(order[k].first)));
        throw Error(StatusCode::invalid_input, why);
      }
  }

  void check_picks_on_mesh(std::span<const std::int32_t> picks) const {
    for (std::size_t i = 0; i < picks.size(); ++i)
      if (mesh_[picks[i]] < 0 || !finite(pos(picks[i]))) {
        char why[240];
        std::snprintf(why, sizeof why, "semantic hole: pick %zu (node id %lld) is on no element edge (not a corner of a shell, or not finite)",
                      i, (long long)m_.node_id(std::size_t(picks[i])));
        throw Error(StatusCode::invalid_input, why);
      }
  }

  struct Edge {
    std::uint64_t key;
    std::int32_t a, b;                 // a < b
    std::int32_t first_use, end_use;   // its uses in uses_
    double length;
    bool preferred;                    // feature or boundary edge
  };

  const FeModel& m_;
  const SemanticHoleParams& p_;
  Progress& progress_;
  std::vector<EdgeUse> uses_;
  std::vector<Edge> edges_;                    // sorted by key
  std::vector<std::int32_t> adj_first_, adj_;  // node -> edges (CSR)
  std::vector<std::int32_t> mesh_;             // node -> mesh (node-connected edges), -1 on none
  std::int32_t mesh_count_ = 0;
  std::vector<std::int32_t> shell_component_;  // TopologyResult::shell_components
  double mean_length_ = 0, max_gap_ = 0;
  std::vector<double> dist_;                   // A* scratch, kept at infinity between calls
  std::vector<std::int32_t> prev_;
  std::vector<std::uint32_t> mark_;            // reachability stamps
  std::uint32_t stamp_ = 0;
  std::vector<std::uint8_t> on_loop_, pending_;  // on the loop so far; a pick still to come
  std::span<const std::int32_t> picks_;
  std::vector<std::int32_t> loop_;
  std::vector<std::array<std::int32_t, 2>> gap_edges_;
  std::vector<std::vector<std::uint32_t>> mesh_tris_;  // per mesh: its triangles (3 nodes each), at the first jump
  std::vector<std::unique_ptr<TriangleBvh>> bvh_;     // per mesh, built when first a jump target
  std::vector<glm::dvec3> safe_;                      // node positions, non-finite ones at the origin
  SpatialGrid grid_;
};

}  // namespace

SemanticHoleResult semantic_hole(const FeModel& model, std::span<const std::int32_t> picked_nodes, const SemanticHoleParams& params,
                                 Progress& progress) {
  SemanticHoleResult result;
  result.status = capture_status([&]() -> Status {
    result = Tracer(model, params, progress).run(picked_nodes);
    return Status::success();
  });
  if (!result.status.ok()) result.loop = {}, result.gap_edges.clear(), result.length = 0;
  return result;
}

std::vector<std::int32_t> order_picks_round(const FeModel& model, std::vector<std::int32_t> picks) {
  std::sort(picks.begin(), picks.end());
  picks.erase(std::unique(picks.begin(), picks.end()), picks.end());
  picks.erase(std::remove_if(picks.begin(), picks.end(), [&](std::int32_t v) { return v < 0 || std::size_t(v) >= model.node_count(); }),
              picks.end());
  if (picks.size() < 3) return picks;
  glm::dvec3 c(0.0);
  for (std::int32_t v : picks) c += model.node_position(std::size_t(v));
  c /= double(picks.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::int32_t v : picks) {
    const glm::dvec3 d = model.node_position(std::size_t(v)) - c;
    const Eigen::Vector3d e(d.x, d.y, d.z);
    cov += e * e.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  const Eigen::Vector3d u = es.eigenvectors().col(2), w = es.eigenvectors().col(1);  // the plane's two axes
  std::vector<std::pair<double, std::int32_t>> by_angle;
  for (std::int32_t v : picks) {
    const glm::dvec3 d = model.node_position(std::size_t(v)) - c;
    by_angle.push_back({std::atan2(d.x * w.x() + d.y * w.y() + d.z * w.z(), d.x * u.x() + d.y * u.y() + d.z * u.z()), v});
  }
  std::sort(by_angle.begin(), by_angle.end());
  for (std::size_t i = 0; i < picks.size(); ++i) picks[i] = by_angle[i].second;
  return picks;
}

}  // namespace tessera::fe
