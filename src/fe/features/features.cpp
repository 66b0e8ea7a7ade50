// Feature detection over the whole-model edge use of fe/topology: one sorted pass over the edge
// uses classifies every edge, a second pass drops creases no edge continues in line, and the
// feature graph (CSR, node -> feature edges) gives corners and the corner-to-corner walks.
// Everything runs in a fixed order, so the result is the same on every run and machine.
#include "tessera/fe/features/features.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <memory>
#include <numeric>

#include "tessera/fe/topology/topology.hpp"

namespace tessera::fe {

const char* to_string(NodeRole role) {
  switch (role) {
    case NodeRole::free: return "free";
    case NodeRole::feature: return "feature";
    case NodeRole::boundary: return "boundary";
    case NodeRole::corner: return "corner";
    case NodeRole::unused: return "unused";
  }
  return "?";
}

double turn_angle_deg(const glm::dvec3& a, const glm::dvec3& v, const glm::dvec3& b) {
  const glm::dvec3 d1 = v - a, d2 = b - v;
  const double l = glm::length(d1) * glm::length(d2);
  if (!(l > 0) || !std::isfinite(l)) return NAN;
  return std::acos(std::clamp(glm::dot(d1, d2) / l, -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

namespace {

/// Unit normal of a shell (quads: cross of the diagonals, the mean plane); zero when degenerate
/// or not finite, so such a shell never makes a crease.
glm::dvec3 shell_normal(const FeModel& m, std::int32_t s) {
  std::array<std::int32_t, 4> c{};
  const int k = distinct_corners(m, s, c);
  glm::dvec3 n{0.0};
  if (k == 4) n = glm::cross(m.node_position(c[2]) - m.node_position(c[0]), m.node_position(c[3]) - m.node_position(c[1]));
  else if (k == 3) n = glm::cross(m.node_position(c[1]) - m.node_position(c[0]), m.node_position(c[2]) - m.node_position(c[0]));
  const double l = glm::length(n);
  return l > 0 && std::isfinite(l) ? n / l : glm::dvec3(0.0);
}

/// True when shell `s` runs along its edge from `lo` to `hi` (false: hi to lo).
bool runs_forward(const FeModel& m, std::int32_t s, std::int32_t lo, std::int32_t hi) {
  std::array<std::int32_t, 4> c{};
  const int k = distinct_corners(m, s, c);
  for (int i = 0; i < k; ++i)
    if (c[i] == lo) return c[(i + 1) % k] == hi;
  return false;
}

/// Node -> incident edges, compressed rows.
struct NodeEdges {
  std::vector<std::int32_t> first, edges;
  NodeEdges(std::size_t node_count, std::span<const std::array<std::int32_t, 2>> e) : first(node_count + 1, 0), edges(2 * e.size()) {
    for (const auto& x : e) { ++first[x[0] + 1]; ++first[x[1] + 1]; }
    for (std::size_t i = 1; i < first.size(); ++i) first[i] += first[i - 1];
    std::vector<std::int32_t> fill(first.begin(), first.end() - 1);
    for (std::size_t i = 0; i < e.size(); ++i) { edges[fill[e[i][0]]++] = std::int32_t(i); edges[fill[e[i][1]]++] = std::int32_t(i); }
  }
  int degree(std::int32_t v) const { return first[v + 1] - first[v]; }
  std::span<const std::int32_t> at(std::int32_t v) const { return {edges.data() + first[v], edges.data() + first[v + 1]}; }
};

std::int32_t other_end(const std::array<std::int32_t, 2>& e, std::int32_t v) { return e[0] == v ? e[1] : e[0]; }

class Detector {
 public:
  Detector(const FeModel& m, const FeatureParams& p, Progress& progress) : m_(m), p_(p), progress_(progress) {}

  FeatureResult run() {
    classify_edges();
    progress_.report(0.5);
    progress_.check();
    drop_isolated_creases();
    progress_.check();
    find_corners();
    walk_lines();
    count();
    progress_.report(1.0);
    return std::move(r_);
  }

 private:
  // Every edge of the considered shells: boundary, T-joint, part border by use count and parts;
  // a crease candidate where the consistently oriented normals differ by more than crease_angle.
  void classify_edges() {
    std::vector<std::int32_t> shells(p_.only_shells.begin(), p_.only_shells.end());
    for (auto s : shells)
      if (s < 0 || std::size_t(s) >= m_.shell_count()) throw Error(StatusCode::invalid_input, "features: shell index out of range");
    const auto uses = sorted_edge_uses(m_, shells);
    progress_.report(0.25);
    progress_.check();
    referenced_.assign(m_.node_count(), 0);
    for (const auto& u : uses) referenced_[u.lo()] = referenced_[u.hi()] = 1;
    normals_.assign(m_.shell_count(), glm::dvec3(0.0));
    std::vector<std::uint8_t> have(m_.shell_count(), 0);
    const double cos_crease = std::cos(p_.crease_angle * std::numbers::pi / 180.0);
    for (std::size_t i = 0; i < uses.size();) {
      std::size_t j = i + 1;
      while (j < uses.size() && uses[j].key == uses[i].key) ++j;
      const auto lo = uses[i].lo(), hi = uses[i].hi();
      std::uint8_t kind = 0;
      if (j - i == 1) kind = feature_boundary;
      else if (j - i >= 3) kind = feature_t_joint;
      else {
        const auto s1 = uses[i].shell, s2 = uses[i + 1].shell;
        if (p_.part_borders && m_.shell_part(s1) != m_.shell_part(s2)) kind |= feature_part_border;
        for (auto s : {s1, s2})
          if (!have[s]) { normals_[s] = shell_normal(m_, s); have[s] = 1; }
        glm::dvec3 n2 = normals_[s2];
        if (runs_forward(m_, s1, lo, hi) == runs_forward(m_, s2, lo, hi)) n2 = -n2;  // flipped neighbour
        const double c = glm::dot(normals_[s1], n2);
        if (glm::dot(n2, n2) > 0 && glm::dot(normals_[s1], normals_[s1]) > 0 && c < cos_crease) kind |= feature_crease;
      }
      if (kind) { edges_.push_back({lo, hi}); kinds_.push_back(kind); }
      i = j;
    }
  }

  // A crease with no candidate edge continuing it in line at either end is a kink, not a line.
  void drop_isolated_creases() {
    const NodeEdges adj(m_.node_count(), edges_);
    std::vector<std::uint8_t> keep(edges_.size(), 1);
    for (std::size_t e = 0; e < edges_.size(); ++e) {
      if (!(kinds_[e] & feature_crease)) continue;
      bool in_line = false;
      for (int side = 0; side < 2 && !in_line; ++side) {
        const auto v = edges_[e][side], from = edges_[e][1 - side];
        for (auto f : adj.at(v)) {
          if (std::size_t(f) == e) continue;
          const double t = turn_angle_deg(m_.node_position(from), m_.node_position(v), m_.node_position(other_end(edges_[f], v)));
          if (t <= p_.in_line_angle) { in_line = true; break; }
        }
      }
      if (in_line) continue;
      ++r_.isolated_crease_count;
      kinds_[e] &= std::uint8_t(~feature_crease);
      if (!kinds_[e]) keep[e] = 0;
    }
    std::size_t k = 0;
    for (std::size_t e = 0; e < edges_.size(); ++e)
      if (keep[e]) { edges_[k] = edges_[e]; kinds_[k] = kinds_[e]; ++k; }
    edges_.resize(k);
    kinds_.resize(k);
  }

  void find_corners() {
    adj_ = std::make_unique<NodeEdges>(m_.node_count(), edges_);
    r_.node_roles.assign(m_.node_count(), NodeRole::unused);
    for (std::size_t v = 0; v < m_.node_count(); ++v) {
      if (!referenced_[v]) continue;
      const auto vi = std::int32_t(v);
      const int d = adj_->degree(vi);
      NodeRole role = NodeRole::free;
      if (d > 0 && d != 2) role = NodeRole::corner;
      else if (d == 2) {
        const auto inc = adj_->at(vi);
        const auto a = other_end(edges_[inc[0]], vi), b = other_end(edges_[inc[1]], vi);
        const double t = turn_angle_deg(m_.node_position(a), m_.node_position(v), m_.node_position(b));
        const bool on_boundary = (kinds_[inc[0]] | kinds_[inc[1]]) & feature_boundary;
        role = t > p_.corner_angle ? NodeRole::corner : on_boundary ? NodeRole::boundary : NodeRole::feature;
      }
      r_.node_roles[v] = role;
      if (role == NodeRole::corner) r_.corner_nodes.push_back(vi);
    }
  }

  // Lines from each corner along each unwalked edge to the next corner; what is left are closed
  // loops through degree-2 nodes only, walked from their lowest edge.
  void walk_lines() {
    r_.feature_edge_lines.assign(edges_.size(), -1);
    auto walk = [&](std::int32_t start, std::int32_t edge) {
      const auto line = std::int32_t(r_.feature_lines.size());
      std::vector<std::int32_t> nodes{start};
      std::int32_t v = start;
      for (std::size_t guard = 0; guard <= edges_.size() && edge >= 0; ++guard) {
        r_.feature_edge_lines[edge] = line;
        v = other_end(edges_[edge], v);
        nodes.push_back(v);
        if (v == start || r_.node_roles[v] == NodeRole::corner) break;
        std::int32_t next = -1;
        for (auto f : adj_->at(v))
          if (r_.feature_edge_lines[f] < 0) { next = f; break; }
        edge = next;
      }
      r_.feature_lines.push_back(std::move(nodes));
    };
    for (auto c : r_.corner_nodes)
      for (auto e : adj_->at(c))
        if (r_.feature_edge_lines[e] < 0) walk(c, e);
    for (std::size_t e = 0; e < edges_.size(); ++e)
      if (r_.feature_edge_lines[e] < 0) walk(edges_[e][0], std::int32_t(e));
  }

  void count() {
    for (auto k : kinds_) {
      r_.crease_edge_count += (k & feature_crease) != 0;
      r_.boundary_edge_count += (k & feature_boundary) != 0;
      r_.part_border_edge_count += (k & feature_part_border) != 0;
      r_.t_joint_edge_count += (k & feature_t_joint) != 0;
    }
    r_.corner_count = int(r_.corner_nodes.size());
    r_.line_count = int(r_.feature_lines.size());
    r_.feature_edges = std::move(edges_);
    r_.feature_edge_kinds = std::move(kinds_);
  }

  const FeModel& m_;
  const FeatureParams& p_;
  Progress& progress_;
  FeatureResult r_;
  std::vector<std::array<std::int32_t, 2>> edges_;
  std::vector<std::uint8_t> kinds_;
  std::vector<std::uint8_t> referenced_;
  std::vector<glm::dvec3> normals_;
  std::unique_ptr<NodeEdges> adj_;
};

}  // namespace

FeatureResult detect_features(const FeModel& model, const FeatureParams& params, Progress& progress) {
  FeatureResult r;
  r.status = capture_status([&] { r = Detector(model, params, progress).run(); });
  return r;
}

}  // namespace tessera::fe
