#include "tessera/fe/relax/surface_constraint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tessera::fe {

const char* to_string(ConstraintKind kind) {
  switch (kind) {
    case ConstraintKind::fixed: return "fixed";
    case ConstraintKind::surface: return "surface";
    case ConstraintKind::line: return "line";
  }
  return "?";
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Segments searched either side of a line node's last segment: a node moves a fraction of an
// edge per step, so the nearest segment is always within a few of the last one.
constexpr int kLineWindow = 6;

bool finite(const glm::dvec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

glm::dvec3 closest_on_segment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, glm::dvec3* dir) {
  const glm::dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  if (dir) *dir = len2 > 0 ? ab / std::sqrt(len2) : glm::dvec3(0);
  if (!(len2 > 0)) return a;
  const double t = std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0);
  return a + ab * t;
}

}  // namespace

SurfaceConstraint::SurfaceConstraint(const FeModel& model, const FeatureResult& features,
                                     std::span<const std::int32_t> nodes, std::span<const std::int32_t> surface_shells)
    : nodes_(nodes.begin(), nodes.end()) {
  const auto pos = model.node_positions();
  if (features.node_roles.size() != model.node_count())
    throw Error(StatusCode::invalid_input, "surface constraint: feature roles do not match the model's nodes");

  // Original surface: the first split of every usable quad, the triangles as they are.
  std::vector<std::int32_t> local(model.node_count(), -1);
  auto add_tri = [&](std::int32_t a, std::int32_t b, std::int32_t c) {
    const glm::dvec3 n = glm::cross(pos[b] - pos[a], pos[c] - pos[a]);
    if (!(glm::dot(n, n) > 0)) return;  // zero area or not finite
    for (std::int32_t v : {a, b, c}) {
      if (local[v] < 0) {
        local[v] = std::int32_t(surface_points_.size());
        surface_points_.push_back(pos[v]);
      }
      tri_.push_back(std::uint32_t(local[v]));
    }
  };
  auto add_shell = [&](std::size_t s) {
    const auto c = model.shell_corners(s);
    for (int k = 0; k < model.shell_corner_count(s); ++k)
      if (c[k] < 0 || std::size_t(c[k]) >= pos.size() || !finite(pos[c[k]])) return;
    add_tri(c[0], c[1], c[2]);
    if (c[3] >= 0) add_tri(c[0], c[2], c[3]);
  };
  if (surface_shells.empty())
    for (std::size_t s = 0; s < model.shell_count(); ++s) add_shell(s);
  else
    for (std::int32_t s : surface_shells) add_shell(std::size_t(s));
  if (!tri_.empty()) bvh_ = std::make_unique<TriangleBvh>(surface_points_, tri_);

  // Lines: which line each non-corner feature node lies on.
  for (const auto& walk : features.feature_lines) {
    Line line;
    line.closed = walk.size() > 2 && walk.front() == walk.back();
    for (std::int32_t v : walk) line.points.push_back(pos[v]);
    lines_.push_back(std::move(line));
  }
  std::vector<std::int32_t> line_index(model.node_count(), -1), line_pos(model.node_count(), -1);
  std::vector<std::uint8_t> many(model.node_count(), 0);
  for (std::size_t l = 0; l < features.feature_lines.size(); ++l) {
    const auto& walk = features.feature_lines[l];
    for (std::size_t k = 0; k < walk.size(); ++k) {
      const std::int32_t v = walk[k];
      if (line_index[v] >= 0 && line_index[v] != std::int32_t(l)) many[v] = 1;
      if (line_index[v] < 0) line_index[v] = std::int32_t(l), line_pos[v] = std::int32_t(k);
    }
  }

  kinds_.resize(nodes_.size(), ConstraintKind::fixed);
  original_.resize(nodes_.size());
  line_of_.assign(nodes_.size(), -1);
  hint_.assign(nodes_.size(), -1);
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const std::int32_t v = nodes_[i];
    if (v < 0 || std::size_t(v) >= pos.size())
      throw Error(StatusCode::invalid_input, "surface constraint: node index out of range");
    original_[i] = pos[v];
    if (!finite(pos[v])) continue;
    switch (features.node_roles[v]) {
      case NodeRole::free:
        if (bvh_) kinds_[i] = ConstraintKind::surface;
        break;
      case NodeRole::feature:
      case NodeRole::boundary:
        if (line_index[v] >= 0 && !many[v] && lines_[line_index[v]].points.size() >= 2) {
          kinds_[i] = ConstraintKind::line;
          line_of_[i] = line_index[v];
          hint_[i] = std::min<std::int32_t>(line_pos[v], std::int32_t(lines_[line_index[v]].points.size()) - 2);
        }
        break;
      default: break;
    }
  }
}

SurfaceConstraint::~SurfaceConstraint() = default;

glm::dvec3 SurfaceConstraint::closest_on_surface_triangle(std::uint32_t t, const glm::dvec3& p) const {
  const std::uint32_t* c = &tri_[std::size_t(t) * 3];
  return closest_point_on_triangle(p, surface_points_[c[0]], surface_points_[c[1]], surface_points_[c[2]]);
}

glm::dvec3 SurfaceConstraint::project(std::size_t i, const glm::dvec3& p, glm::dvec3* velocity) {
  if (!finite(p)) {  // never hand back a non-finite position
    if (velocity) *velocity = glm::dvec3(0);
    return original_[i];
  }
  switch (kinds_[i]) {
    case ConstraintKind::surface: return project_surface(i, p, velocity);
    case ConstraintKind::line: return project_line(i, p, velocity);
    case ConstraintKind::fixed: break;
  }
  if (velocity) *velocity = glm::dvec3(0);
  return original_[i];
}

glm::dvec3 SurfaceConstraint::project_surface(std::size_t i, const glm::dvec3& p, glm::dvec3* velocity) {
  // The last triangle bounds the search radius; the BVH then finds anything nearer.
  std::int32_t best_t = hint_[i];
  glm::dvec3 best = original_[i];
  double best_d = kInf;
  if (best_t >= 0) {
    best = closest_on_surface_triangle(std::uint32_t(best_t), p);
    best_d = glm::length(best - p);
  }
  const double radius = std::isfinite(best_d) ? best_d * (1 + 1e-6) + 1e-12 : kInf;
  if (auto hit = bvh_->closest_point(p, radius)) {
    const glm::dvec3 q = closest_on_surface_triangle(hit->triangle, p);
    const double d = glm::length(q - p);
    if (d < best_d || best_t < 0) best = q, best_d = d, best_t = std::int32_t(hit->triangle);
  }
  if (best_t < 0) {  // nothing within reach (cannot happen for a node of the surface): stay
    if (velocity) *velocity = glm::dvec3(0);
    return original_[i];
  }
  hint_[i] = best_t;
  if (velocity) {
    const std::uint32_t* c = &tri_[std::size_t(best_t) * 3];
    glm::dvec3 n = glm::cross(surface_points_[c[1]] - surface_points_[c[0]], surface_points_[c[2]] - surface_points_[c[0]]);
    const double len = glm::length(n);
    if (len > 0) n /= len;
    *velocity -= n * glm::dot(*velocity, n);
  }
  return best;
}

glm::dvec3 SurfaceConstraint::project_line(std::size_t i, const glm::dvec3& p, glm::dvec3* velocity) {
  const Line& line = lines_[line_of_[i]];
  const int segs = int(line.points.size()) - 1;
  int lo = 0, hi = segs - 1;
  if (segs > 2 * kLineWindow + 1) lo = hint_[i] - kLineWindow, hi = hint_[i] + kLineWindow;
  double best_d = kInf;
  glm::dvec3 best = original_[i], best_dir(0);
  int best_s = hint_[i];
  for (int k = lo; k <= hi; ++k) {
    int s = k;
    if (line.closed) s = ((k % segs) + segs) % segs;
    else if (s < 0 || s >= segs) continue;
    glm::dvec3 dir;
    const glm::dvec3 q = closest_on_segment(p, line.points[s], line.points[s + 1], &dir);
    const double d = glm::length(q - p);
    if (d < best_d) best_d = d, best = q, best_s = s, best_dir = dir;
  }
  hint_[i] = best_s;
  if (velocity) *velocity = best_dir * glm::dot(*velocity, best_dir);
  return best;
}

double SurfaceConstraint::surface_distance(const glm::dvec3& p) const {
  if (!bvh_ || !finite(p)) return kInf;
  const auto hit = bvh_->closest_point(p);
  return hit ? glm::length(closest_on_surface_triangle(hit->triangle, p) - p) : kInf;
}

double SurfaceConstraint::line_distance(std::size_t i, const glm::dvec3& p) const {
  if (kinds_[i] != ConstraintKind::line) return 0;
  const Line& line = lines_[line_of_[i]];
  double best = kInf;
  for (std::size_t s = 0; s + 1 < line.points.size(); ++s)
    best = std::min(best, glm::length(closest_on_segment(p, line.points[s], line.points[s + 1], nullptr) - p));
  return best;
}

}  // namespace tessera::fe
