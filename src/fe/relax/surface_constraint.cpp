#include "tessera/fe/relax/surface_constraint.hpp"

#include "tessera/fe/topology/topology.hpp"

#include <algorithm>
#include <array>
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
// How far a line node may slide along each of the two segments at its own vertex of the original
// line, as a fraction of the segment: it can never reach, pass or crowd a neighbour on the line
// (two neighbours keep at least 1 - 2 kLineReach of the edge between them). A node sliding onto
// its neighbour collapses a spring, and the integration then crawls with tiny steps.
constexpr double kLineReach = 0.45;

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
  std::vector<std::int32_t> tri_shell, shells_used;
  std::vector<std::int32_t> surface_node;  // model node of each surface point
  std::size_t shell = 0;
  auto add_tri = [&](std::int32_t a, std::int32_t b, std::int32_t c) {
    const glm::dvec3 n = glm::cross(pos[b] - pos[a], pos[c] - pos[a]);
    if (!(glm::dot(n, n) > 0)) return;  // zero area or not finite
    for (std::int32_t v : {a, b, c}) {
      if (local[v] < 0) {
        local[v] = std::int32_t(surface_points_.size());
        surface_points_.push_back(pos[v]);
        surface_node.push_back(v);
      }
      tri_.push_back(std::uint32_t(local[v]));
    }
    tri_shell.push_back(std::int32_t(shell));
    if (shells_used.empty() || shells_used.back() != std::int32_t(shell)) shells_used.push_back(std::int32_t(shell));
  };
  auto add_shell = [&](std::size_t s) {
    const auto c = model.shell_corners(s);
    for (int k = 0; k < model.shell_corner_count(s); ++k)
      if (c[k] < 0 || std::size_t(c[k]) >= pos.size() || !finite(pos[c[k]])) return;
    shell = s;
    add_tri(c[0], c[1], c[2]);
    if (c[3] >= 0) add_tri(c[0], c[2], c[3]);
  };
  if (surface_shells.empty())
    for (std::size_t s = 0; s < model.shell_count(); ++s) add_shell(s);
  else
    for (std::int32_t s : surface_shells) add_shell(std::size_t(s));
  if (!tri_.empty()) bvh_ = std::make_unique<TriangleBvh>(surface_points_, tri_);
  double edge_sum = 0;
  for (std::size_t t = 0; t < tri_.size(); t += 3)
    for (int k = 0; k < 3; ++k) edge_sum += glm::length(surface_points_[tri_[t + k]] - surface_points_[tri_[t + (k + 1) % 3]]);
  if (!tri_.empty()) interior_reach_ = 0.01 * edge_sum / double(tri_.size());
  const std::vector<std::int32_t> node_patch = build_patches(model, features, shells_used, tri_shell, surface_node);

  // Lines: which line each non-corner feature node lies on.
  for (const auto& walk : features.feature_lines) {
    Line line;
    line.closed = walk.size() > 2 && walk.front() == walk.back();
    for (std::int32_t v : walk) line.points.push_back(pos[v]);
    line.nodes = walk;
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
  line_vertex_.assign(nodes_.size(), -1);
  patch_of_.assign(nodes_.size(), -1);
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
        patch_of_[i] = node_patch[v];
        break;
      case NodeRole::feature:
      case NodeRole::boundary:
        if (line_index[v] >= 0 && !many[v] && lines_[line_index[v]].points.size() >= 2) {
          kinds_[i] = ConstraintKind::line;
          line_of_[i] = line_index[v];
          line_vertex_[i] = line_pos[v];
        }
        break;
      default: break;
    }
  }
}

SurfaceConstraint::~SurfaceConstraint() = default;

// Smooth patches: shells joined across every edge that is not a feature edge. A free node stays
// on its own patch, so a node pushed past a feature line cannot land on whatever surface lies
// nearest (another part's flange a few millimetres away). Triangle edges on a feature edge are
// patch borders: a node held there loses the velocity that points out of the patch.
std::vector<std::int32_t> SurfaceConstraint::build_patches(const FeModel& model, const FeatureResult& features,
                                                           std::span<const std::int32_t> shells,
                                                           std::span<const std::int32_t> tri_shell,
                                                           std::span<const std::int32_t> surface_node) {
  auto is_feature = [&](std::int32_t a, std::int32_t b) {
    const std::array<std::int32_t, 2> e{std::min(a, b), std::max(a, b)};
    return std::binary_search(features.feature_edges.begin(), features.feature_edges.end(), e);
  };
  std::vector<std::int32_t> parent(model.shell_count(), -1);
  for (std::int32_t sh : shells) parent[std::size_t(sh)] = sh;
  auto find = [&](std::int32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  const auto uses = sorted_edge_uses(model, shells);
  for (std::size_t i = 0; i + 1 < uses.size(); ++i)
    if (uses[i].key == uses[i + 1].key && (i + 2 >= uses.size() || uses[i + 2].key != uses[i].key) &&
        (i == 0 || uses[i - 1].key != uses[i].key) && !is_feature(uses[i].lo(), uses[i].hi())) {
      const std::int32_t a = find(uses[i].shell), b = find(uses[i + 1].shell);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  const std::size_t tris = tri_shell.size();
  // Neighbours across each triangle edge (two triangles on the edge, same patch), for the
  // guard's cheap "on the surface" test.
  std::vector<std::uint64_t> edge_uses;  // (lower point << 34 | higher point << 2 | k), per triangle t at index 3t + k
  edge_uses.reserve(3 * tris);
  for (std::size_t t = 0; t < tris; ++t)
    for (std::uint64_t k = 0; k < 3; ++k) {
      const std::uint64_t a = tri_[3 * t + k], b = tri_[3 * t + (k + 1) % 3];
      edge_uses.push_back((std::min(a, b) << 32 | std::max(a, b)) << 2 | k);
    }
  std::vector<std::uint32_t> order(edge_uses.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) {
    return edge_uses[x] >> 2 != edge_uses[y] >> 2 ? edge_uses[x] >> 2 < edge_uses[y] >> 2 : x < y;
  });
  tri_adjacent_.assign(3 * tris, -1);
  for (std::size_t i = 0; i + 1 < order.size(); ++i) {
    const std::uint32_t x = order[i], y = order[i + 1];
    if (edge_uses[x] >> 2 != edge_uses[y] >> 2) continue;
    if (i + 2 < order.size() && edge_uses[order[i + 2]] >> 2 == edge_uses[x] >> 2) continue;  // 3+: no single neighbour
    if (i > 0 && edge_uses[order[i - 1]] >> 2 == edge_uses[x] >> 2) continue;
    tri_adjacent_[x] = std::int32_t(y / 3);
    tri_adjacent_[y] = std::int32_t(x / 3);
  }
  tri_patch_.resize(tris);
  tri_border_.assign(tris, 0);
  std::vector<std::int32_t> node_patch(model.node_count(), -1);
  for (std::size_t t = 0; t < tris; ++t) {
    tri_patch_[t] = find(tri_shell[t]);
    for (int k = 0; k < 3; ++k) {
      const std::int32_t a = surface_node[tri_[3 * t + k]], b = surface_node[tri_[3 * t + (k + 1) % 3]];
      if (is_feature(a, b)) tri_border_[t] |= std::uint8_t(1 << k);
      if (node_patch[a] < 0) node_patch[a] = tri_patch_[t];
    }
  }
  return node_patch;
}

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
  // Nearest inside the last triangle (not on its border) and hardly off it: that is the
  // projection unless the patch folds back within that distance, so no search. A node moves a
  // fraction of an edge per step with its velocity tangent, so this is the common case.
  if (best_t >= 0 && best_d <= interior_reach_ && strictly_inside(std::uint32_t(best_t), best)) {
    project_tangent(std::uint32_t(best_t), p, best, velocity);
    return best;
  }
  const double radius = std::isfinite(best_d) ? best_d * (1 + 1e-6) + 1e-12 : kInf;
  if (auto hit = bvh_->closest_point_in(p, tri_patch_, patch_of_[i], radius)) {
    const glm::dvec3 q = closest_on_surface_triangle(hit->triangle, p);
    const double d = glm::length(q - p);
    if (d < best_d || best_t < 0) best = q, best_d = d, best_t = std::int32_t(hit->triangle);
  }
  if (best_t < 0) {  // nothing within reach (cannot happen for a node of the surface): stay
    if (velocity) *velocity = glm::dvec3(0);
    return original_[i];
  }
  hint_[i] = best_t;
  project_tangent(std::uint32_t(best_t), p, best, velocity);
  return best;
}

bool SurfaceConstraint::strictly_inside(std::uint32_t t, const glm::dvec3& q) const {
  const std::uint32_t* c = &tri_[std::size_t(t) * 3];
  const glm::dvec3 a = surface_points_[c[0]], b = surface_points_[c[1]], d = surface_points_[c[2]];
  const glm::dvec3 n = glm::cross(b - a, d - a);
  const double n2 = glm::dot(n, n);
  if (!(n2 > 0)) return false;
  // Barycentric coordinates of q (on the triangle's plane); a margin keeps edges out.
  const double u = glm::dot(glm::cross(d - b, q - b), n) / n2, v = glm::dot(glm::cross(a - d, q - d), n) / n2;
  constexpr double kMargin = 1e-6;
  return u > kMargin && v > kMargin && 1 - u - v > kMargin;
}

void SurfaceConstraint::project_tangent(std::uint32_t t, const glm::dvec3& p, const glm::dvec3& best, glm::dvec3* velocity) const {
  if (!velocity) return;
  const std::uint32_t* c = &tri_[std::size_t(t) * 3];
  const glm::dvec3 a = surface_points_[c[0]], b = surface_points_[c[1]], d = surface_points_[c[2]];
  glm::dvec3 n = glm::cross(b - a, d - a);
  const double len = glm::length(n);
  if (len > 0) n /= len;
  *velocity -= n * glm::dot(*velocity, n);
  // Held on a patch border: no velocity out of the patch (else the node pushes on for ever).
  const glm::dvec3 r = (p - best) - n * glm::dot(p - best, n);
  const double rl = glm::length(r), tiny = 1e-9 * (glm::length(b - a) + glm::length(d - a));
  const glm::dvec3 corner[3] = {a, b, d};
  bool on_border = false;
  for (int k = 0; k < 3 && !on_border; ++k)
    on_border = (tri_border_[t] >> k & 1) && glm::length(closest_on_segment(best, corner[k], corner[(k + 1) % 3], nullptr) - best) <= tiny;
  if (on_border && rl > tiny) {
    const double out = glm::dot(*velocity, r / rl);
    if (out > 0) *velocity -= (r / rl) * out;
  }
}

glm::dvec3 SurfaceConstraint::project_line(std::size_t i, const glm::dvec3& p, glm::dvec3* velocity) {
  const Line& line = lines_[line_of_[i]];
  const int n = int(line.points.size()), vertices = line.closed ? n - 1 : n;
  const int k = line_vertex_[i];
  const glm::dvec3 v = line.points[std::size_t(k)];
  // The two segments at the node's vertex (one where an open line ends; a corner ends it, so not
  // for a line node), each as far as kLineReach.
  int sides[2] = {k - 1, k + 1};
  for (int& j : sides) {
    if (line.closed) j = ((j % vertices) + vertices) % vertices;
    else if (j < 0 || j >= n) j = -1;
  }
  double best_d = kInf, best_u = 0;
  glm::dvec3 best = v, best_dir(0);
  for (int j : sides) {
    if (j < 0) continue;
    const glm::dvec3 d = line.points[std::size_t(j)] - v;
    const double len2 = glm::dot(d, d);
    if (!(len2 > 0)) continue;
    const double u = std::clamp(glm::dot(p - v, d) / len2, 0.0, kLineReach);
    const glm::dvec3 q = v + d * u;
    const double dist = glm::length(q - p);
    if (dist < best_d) best_d = dist, best = q, best_u = u, best_dir = d / std::sqrt(len2);
  }
  if (velocity) {
    // Only motion the constraint allows: along the segment; at the vertex into either segment;
    // at the reach only back. What pushes past goes, else the node pushes on for ever.
    const double along = glm::dot(*velocity, best_dir);
    if (best_u >= kLineReach) {
      *velocity = best_dir * std::min(along, 0.0);
    } else if (best_u > 0) {
      *velocity = best_dir * along;
    } else {
      glm::dvec3 out(0);
      double out_speed = 0;
      for (int j : sides) {
        if (j < 0) continue;
        const glm::dvec3 d = line.points[std::size_t(j)] - v;
        const double dl = glm::length(d);
        if (!(dl > 0)) continue;
        const double speed = glm::dot(*velocity, d / dl);
        if (speed > out_speed) out_speed = speed, out = d / dl * speed;
      }
      *velocity = out;
    }
  }
  return best;
}

double SurfaceConstraint::surface_distance(const glm::dvec3& p, double within) const {
  if (!bvh_ || !finite(p)) return kInf;
  const auto hit = bvh_->closest_point(p, within);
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
