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

/// True when triangle a b c has an angle under 10 degrees and is narrower than `width` over its
/// longest edge: a node moved by its width turns its normal by anything, so it marks no crease.
bool is_sliver(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, double width) {
  const double area2 = glm::length(glm::cross(b - a, c - a));
  const double longest = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
  if (!(longest > 0)) return true;
  const double height = area2 / longest;
  // Its smallest angle is opposite its shortest edge; sin of it = height over the longest / the other.
  const double shortest = std::min({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
  const double other = glm::length(b - a) + glm::length(c - b) + glm::length(a - c) - longest - shortest;
  const double sin_min = other > 0 ? std::min(1.0, area2 / (longest * other)) : 0.0;
  return height < width && sin_min < std::sin(10.0 * std::numbers::pi / 180.0);
}

/// Unit normal of a shell (quads: cross of the diagonals, the mean plane); zero when degenerate,
/// not finite or a sliver narrower than `sliver_width`, so such a shell never makes a crease.
glm::dvec3 shell_normal(const FeModel& m, std::int32_t s, double sliver_width) {
  std::array<std::int32_t, 4> c{};
  const int k = distinct_corners(m, s, c);
  glm::dvec3 n{0.0};
  if (k == 4) n = glm::cross(m.node_position(c[2]) - m.node_position(c[0]), m.node_position(c[3]) - m.node_position(c[1]));
  else if (k == 3) {
    const glm::dvec3 a = m.node_position(c[0]), b = m.node_position(c[1]), d = m.node_position(c[2]);
    if (sliver_width > 0 && is_sliver(a, b, d, sliver_width)) return glm::dvec3(0.0);
    n = glm::cross(b - a, d - a);
  }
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
    cos_crease_ = std::cos(p_.crease_angle * std::numbers::pi / 180.0);
    normals_.assign(m_.shell_count(), glm::dvec3(0.0));
    sliver_.assign(m_.shell_count(), 0);
    for (const auto& u : uses)
      if (normals_[u.shell] == glm::dvec3(0.0)) {
        normals_[u.shell] = shell_normal(m_, u.shell, 0.0);
        sliver_[u.shell] = p_.sliver_width > 0 && normals_[u.shell] != glm::dvec3(0.0) && shell_normal(m_, u.shell, p_.sliver_width) == glm::dvec3(0.0);
      }
    const auto flipped = [&](std::size_t i) {
      const auto lo = uses[i].lo(), hi = uses[i].hi();
      return runs_forward(m_, uses[i].shell, lo, hi) == runs_forward(m_, uses[i + 1].shell, lo, hi);
    };
    const auto for_each_edge = [&](auto&& f) {
      for (std::size_t i = 0; i < uses.size();) {
        std::size_t j = i + 1;
        while (j < uses.size() && uses[j].key == uses[i].key) ++j;
        f(i, j - i);
        i = j;
      }
    };
    if (p_.sliver_width > 0) {
      for_each_edge([&](std::size_t i, std::size_t n) {
        if (n == 2 && (sliver_[uses[i].shell] || sliver_[uses[i + 1].shell])) {
          const bool f = flipped(i);
          sliver_links_.push_back({uses[i].shell, uses[i + 1].shell, f});
          sliver_links_.push_back({uses[i + 1].shell, uses[i].shell, f});
        }
      });
      std::sort(sliver_links_.begin(), sliver_links_.end(), [](const Link& a, const Link& b) { return a.from < b.from; });
    }
    for_each_edge([&](std::size_t i, std::size_t n) {
      std::uint8_t kind = 0;
      if (n == 1) kind = feature_boundary;
      else if (n >= 3) kind = feature_t_joint;
      else {
        const auto s1 = uses[i].shell, s2 = uses[i + 1].shell;
        const bool f = flipped(i);
        if (p_.part_borders && m_.shell_part(s1) != m_.shell_part(s2)) kind |= feature_part_border;
        const bool raw = creased(normals_[s1], normals_[s2], f);
        if (!sliver_[s1] && !sliver_[s2] ? raw : !sliver_[s1] || !sliver_[s2] ? creased_across(s1, s2, f) : false) kind |= feature_crease;
        else if (raw) ++r_.sliver_crease_count;
      }
      if (kind) { edges_.push_back({uses[i].lo(), uses[i].hi()}); kinds_.push_back(kind); }
    });
  }

  bool creased(const glm::dvec3& n1, glm::dvec3 n2, bool flipped) const {
    if (flipped) n2 = -n2;
    return glm::dot(n2, n2) > 0 && glm::dot(n1, n1) > 0 && glm::dot(n1, n2) < cos_crease_;
  }

  // Between an element and a sliver, whose own normal is noise: a crease where the surface
  // turns across the sliver, between the element and those beyond it (through at most three
  // slivers, oriented as the element is). A sliver fan or flap the surface does not turn over
  // makes none.
  bool creased_across(std::int32_t s1, std::int32_t s2, bool flipped) const {
    const std::int32_t solid = sliver_[s1] ? s2 : s1, thin = sliver_[s1] ? s1 : s2;
    std::vector<std::pair<std::int32_t, bool>> front{{thin, flipped}}, seen{{thin, flipped}};
    for (int depth = 0; depth < 3 && !front.empty(); ++depth) {
      std::vector<std::pair<std::int32_t, bool>> next;
      for (const auto& [s, flip] : front) {
        const auto at = std::lower_bound(sliver_links_.begin(), sliver_links_.end(), s, [](const Link& l, std::int32_t v) { return l.from < v; });
        for (auto l = at; l != sliver_links_.end() && l->from == s; ++l) {
          if (l->to == solid && s == thin) continue;  // back over the edge itself
          if (std::any_of(seen.begin(), seen.end(), [&](const auto& x) { return x.first == l->to; })) continue;
          const bool f = flip != l->flipped;
          seen.push_back({l->to, f});
          if (sliver_[l->to]) next.push_back({l->to, f});
          else if (creased(normals_[solid], normals_[l->to], f)) return true;
        }
      }
      front = std::move(next);
    }
    return false;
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
  double cos_crease_ = 1;
  std::vector<glm::dvec3> normals_;  // unit, zero for degenerate shells
  std::vector<std::uint8_t> sliver_;  // narrower than sliver_width with an angle under 10 deg
  struct Link { std::int32_t from, to; bool flipped; };
  std::vector<Link> sliver_links_;  // element pairs across an edge, one a sliver, both ways, by `from`
  std::unique_ptr<NodeEdges> adj_;
};

}  // namespace

FeatureResult detect_features(const FeModel& model, const FeatureParams& params, Progress& progress) {
  FeatureResult r;
  r.status = capture_status([&] { r = Detector(model, params, progress).run(); });
  return r;
}

}  // namespace tessera::fe
