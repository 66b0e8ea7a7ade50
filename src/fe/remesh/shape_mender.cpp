#include "shape_mender.hpp"

#include <algorithm>
#include <cmath>

#include "tessera/fe/quality/quality_metrics.hpp"
#include "tessera/fe/remesh/remesh.hpp"

namespace tessera::fe::mend {

namespace {

std::vector<std::array<glm::dvec3, 2>> creases_of(const FeModel& model, std::span<const std::int32_t> shells, double angle,
                                                  double sliver_width) {
  FeatureParams fp;
  fp.crease_angle = angle;
  fp.sliver_width = sliver_width;
  fp.only_shells = shells;
  const FeatureResult f = detect_features(model, fp);
  std::vector<std::array<glm::dvec3, 2>> out;
  for (std::size_t e = 0; e < f.feature_edges.size(); ++e)
    if (f.feature_edge_kinds[e] & (feature_crease | feature_t_joint))
      out.push_back({model.node_position(std::size_t(f.feature_edges[e][0])), model.node_position(std::size_t(f.feature_edges[e][1]))});
  return out;
}

}  // namespace

glm::dvec3 newell_normal(const QuadMesh& mesh, const Face& f) {
  glm::dvec3 n(0.0);
  const int k = corner_count(f);
  for (int i = 0; i < k; ++i) n += glm::cross(mesh.nodes[std::size_t(f[std::size_t(i)])], mesh.nodes[std::size_t(f[std::size_t((i + 1) % k)])]);
  return n;
}

PartGeometry::PartGeometry(const FeModel& model, std::span<const std::int32_t> shells, double feature_angle, double sliver_width)
    : rim_(part_boundary_segments(model, shells)), creases_(creases_of(model, shells, feature_angle, sliver_width)) {
  std::vector<std::int32_t> index(model.node_count(), -1);
  const auto at = [&](std::int32_t v) {
    if (index[std::size_t(v)] < 0) index[std::size_t(v)] = std::int32_t(positions_.size()), positions_.push_back(model.node_position(std::size_t(v)));
    return std::uint32_t(index[std::size_t(v)]);
  };
  for (std::int32_t sh : shells) {
    const auto c = model.shell_corners(std::size_t(sh));
    const int n = model.shell_corner_count(std::size_t(sh));
    for (int t = 0; t + 2 < n; ++t) tris_.insert(tris_.end(), {at(c[0]), at(c[t + 1]), at(c[t + 2])});
  }
  if (!tris_.empty()) bvh_.emplace(positions_, tris_);
}

std::optional<glm::dvec3> PartGeometry::on_surface(const glm::dvec3& p, double reach) const {
  if (!bvh_) return std::nullopt;
  const auto hit = bvh_->closest_point(p, reach);
  if (!hit) return std::nullopt;
  const std::uint32_t* t = &tris_[3 * std::size_t(hit->triangle)];
  return closest_point_on_triangle(p, positions_[t[0]], positions_[t[1]], positions_[t[2]]);
}

Mender::Mender(QuadMesh& mesh, const PartGeometry& part, const ShapeRepairParams& params, double size)
    : mesh_(mesh), part_(part), p_(params), size_(size), origin_(mesh.nodes) {
  FeatureParams fp;
  fp.crease_angle = params.feature_angle;
  roles_ = detect_features(quad_mesh_model(mesh), fp).node_roles;
  roles_.resize(mesh.nodes.size(), NodeRole::unused);
  // Creases of the new mesh slide along the part's where they lie on one; elsewhere they are
  // folds of the new mesh (the part is smooth there) and move on the part like any node.
  for (std::size_t v = 0; v < roles_.size(); ++v)
    if (roles_[v] == NodeRole::feature && !part.creases().closest(mesh.nodes[v], 0.05 * size)) roles_[v] = NodeRole::free;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const glm::dvec3 n = newell_normal(mesh, mesh.faces[f]);
    ref_.push_back(glm::length(n) > 0 ? glm::normalize(n) : glm::dvec3(0.0));
    warp_limit_.push_back(std::max(p_.max_warping, evaluate(int(f)).warping + 0.5));
  }
  index_faces();
}

Mender::Eval Mender::evaluate(const Face& f, const glm::dvec3& ref) const {
  ++evaluations_;
  const auto P = [&](int k) { return mesh_.nodes[std::size_t(f[std::size_t(k)])]; };
  const ElementQuality q = f[3] < 0 ? tria_quality({P(0), P(1), P(2)}) : quad_quality({P(0), P(1), P(2), P(3)});
  Eval e{std::min(q.min_angle_deg - p_.min_angle, p_.max_angle - q.max_angle_deg), f[3] < 0 ? 0.0 : q.warping_deg};
  const glm::dvec3 n = newell_normal(mesh_, f);
  // Turned over against its first orientation: worse than any shape.
  if (!std::isfinite(e.score) || glm::dot(n, ref) <= 0.3 * glm::length(n)) e.score = -1000;
  return e;
}

int Mender::out_of_range() const {
  int n = 0;
  for (std::size_t f = 0; f < mesh_.faces.size(); ++f) n += evaluate(int(f)).score < 0;
  return n;
}

// Node moves round the elements out of range until they stop helping; returns nodes moved.
int Mender::move_nodes() {
  std::vector<char> moved(mesh_.nodes.size(), 0);
  for (int sweep = 0; sweep < 12; ++sweep) {
    std::vector<char> active(mesh_.nodes.size(), 0);
    bool any = false;
    for (std::size_t f = 0; f < mesh_.faces.size(); ++f) {
      if (evaluate(int(f)).score >= 0) continue;
      any = true;
      for (std::int32_t v : mesh_.faces[f])
        if (v >= 0)
          for (int g : faces_at_[std::size_t(v)])
            for (std::int32_t w : mesh_.faces[std::size_t(g)])
              if (w >= 0) active[std::size_t(w)] = 1;
    }
    if (!any) break;
    std::vector<std::pair<double, std::int32_t>> order;
    for (std::size_t v = 0; v < active.size(); ++v)
      if (active[v] && roles_[v] != NodeRole::corner && roles_[v] != NodeRole::unused) order.push_back({local(std::int32_t(v)).worst, std::int32_t(v)});
    std::sort(order.begin(), order.end());
    bool changed = false;
    for (const auto& [w, v] : order)
      if (optimize(v)) changed = true, moved[std::size_t(v)] = 1;
    if (!changed) break;
  }
  return int(std::count(moved.begin(), moved.end(), 1));
}

std::unordered_map<std::uint64_t, int> Mender::edge_uses() const {
  std::unordered_map<std::uint64_t, int> uses;
  for (const Face& F : mesh_.faces)
    for (int k = 0; k < corner_count(F); ++k) ++uses[edge_key(F[std::size_t(k)], F[std::size_t((k + 1) % corner_count(F))])];
  return uses;
}

void Mender::remove_face(int f) {
  mesh_.faces[std::size_t(f)] = mesh_.faces.back(), mesh_.faces.pop_back();
  ref_[std::size_t(f)] = ref_.back(), ref_.pop_back();
  warp_limit_[std::size_t(f)] = warp_limit_.back(), warp_limit_.pop_back();
  index_faces();
}

void Mender::restore(const Snapshot& s) {
  mesh_.nodes = s.nodes, origin_ = s.origin, ref_ = s.ref, mesh_.faces = s.faces, roles_ = s.roles, warp_limit_ = s.warp_limit;
  index_faces();
}

// The nodes within `rings` element rings of `seeds`.
std::vector<std::int32_t> Mender::nodes_round(std::vector<std::int32_t> seeds, int rings) const {
  for (int r = 0; r < rings; ++r) {
    std::vector<std::int32_t> next = seeds;
    for (std::int32_t v : seeds)
      for (int f : faces_at_[std::size_t(v)])
        for (std::int32_t w : mesh_.faces[std::size_t(f)])
          if (w >= 0) next.push_back(w);
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    seeds = std::move(next);
  }
  return seeds;
}

// The worst score of the elements at `nodes`.
double Mender::worst_at(const std::vector<std::int32_t>& nodes) const {
  double worst = 1e9;
  for (std::int32_t v : nodes)
    for (int f : faces_at_[std::size_t(v)]) worst = std::min(worst, evaluate(f).score);
  return worst;
}

void Mender::index_faces() {
  faces_at_.assign(mesh_.nodes.size(), {});
  for (std::size_t f = 0; f < mesh_.faces.size(); ++f)
    for (std::int32_t v : mesh_.faces[f])
      if (v >= 0) faces_at_[std::size_t(v)].push_back(int(f));
}

// The elements at v: the worst score, how far all fall short of a margin, and the warping kept.
Mender::Local Mender::local(std::int32_t v) const {
  constexpr double kMargin = 5;
  Local l;
  for (int f : faces_at_[std::size_t(v)]) {
    const Eval e = evaluate(f);
    l.worst = std::min(l.worst, e.score);
    l.deficit += std::pow(std::min(e.score - kMargin, 0.0), 2);
    l.ok = l.ok && e.warping <= warp_limit_[std::size_t(f)];
  }
  return l;
}

bool Mender::better(const Local& a, const Local& b) {
  return a.ok && (a.worst > b.worst + 1e-6 || (a.worst > b.worst - 1e-9 && a.deficit < b.deficit - 1e-6));
}

// The point x where node v's role lets it be: on the part, its boundary or crease.
std::optional<glm::dvec3> Mender::constrain(std::int32_t v, const glm::dvec3& x) const {
  std::optional<glm::dvec3> p;
  switch (roles_[std::size_t(v)]) {
    case NodeRole::free: p = part_.on_surface(x, size_); break;
    case NodeRole::boundary:
      if (const auto h = part_.rim().closest(x, size_)) p = h->point;
      break;
    case NodeRole::feature:
      if (const auto h = part_.creases().closest(x, size_)) p = h->point;
      break;
    default: break;
  }
  if (p && glm::length(*p - origin_[std::size_t(v)]) > size_) return std::nullopt;
  return p;
}

// Directions node v may move in: along its line, or in its tangent plane.
std::vector<glm::dvec3> Mender::directions(std::int32_t v) const {
  const NodeRole role = roles_[std::size_t(v)];
  if (role == NodeRole::boundary || role == NodeRole::feature) {
    const SegmentGrid& g = role == NodeRole::boundary ? part_.rim() : part_.creases();
    const auto h = g.closest(mesh_.nodes[std::size_t(v)], size_);
    if (!h) return {};
    const glm::dvec3 d = g.segment(h->segment)[1] - g.segment(h->segment)[0];
    if (glm::length(d) <= 0) return {};
    return {glm::normalize(d), -glm::normalize(d)};
  }
  glm::dvec3 n(0.0);
  for (int f : faces_at_[std::size_t(v)]) n += ref_[std::size_t(f)];
  if (glm::length(n) <= 0) return {};
  n = glm::normalize(n);
  const glm::dvec3 t1 = glm::normalize(glm::cross(n, std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
  const glm::dvec3 t2 = glm::cross(n, t1);
  std::vector<glm::dvec3> out;
  for (int k = 0; k < 8; ++k) out.push_back(std::cos(k * M_PI / 4) * t1 + std::sin(k * M_PI / 4) * t2);
  return out;
}

// Pattern search for node v: the shape-ideal spots first, then steps halving from a quarter
// element. Returns whether v moved.
bool Mender::optimize(std::int32_t v) {
  glm::dvec3& p = mesh_.nodes[std::size_t(v)];
  const glm::dvec3 start = p;
  Local cur = local(v);
  const auto attempt = [&](const glm::dvec3& x) {
    const auto c = constrain(v, x);
    if (!c) return false;
    const glm::dvec3 old = p;
    p = *c;
    const Local l = local(v);
    if (better(l, cur)) return cur = l, true;
    p = old;
    return false;
  };
  // Where each quad at v would be a parallelogram.
  for (int f : faces_at_[std::size_t(v)]) {
    const Face& F = mesh_.faces[std::size_t(f)];
    if (F[3] < 0) continue;
    const int k = int(std::find(F.begin(), F.end(), v) - F.begin());
    const auto N = [&](int d) { return mesh_.nodes[std::size_t(F[std::size_t((k + d) % 4)])]; };
    attempt(N(1) + N(3) - N(2));
  }
  int evaluations = 0;
  for (double step = 0.25 * size_; step > 0.01 * size_ && evaluations < 80;) {
    bool improved = false;
    for (const glm::dvec3& d : directions(v)) {
      ++evaluations;
      if (attempt(p + step * d)) {
        improved = true;
        break;
      }
    }
    if (!improved) step *= 0.5;
  }
  return p != start;
}

}  // namespace tessera::fe::mend
