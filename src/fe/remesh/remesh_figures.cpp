#include "tessera/fe/remesh/remesh_figures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <map>

#include "tessera/fe/deviation/deviation.hpp"
#include "tessera/fe/features/features.hpp"
#include "tessera/fe/quality/quality_metrics.hpp"
#include "tessera/fe/remesh/remesh.hpp"
#include "segment_grid.hpp"

namespace tessera::fe {

namespace {

TriangleSurface surface_of(const QuadMesh& mesh) {
  TriangleSurface s;
  s.positions = mesh.nodes;
  s.used.assign(mesh.nodes.size(), 1);
  for (const auto& f : mesh.faces) {
    s.triangles.insert(s.triangles.end(), {std::uint32_t(f[0]), std::uint32_t(f[1]), std::uint32_t(f[2])});
    if (f[3] >= 0) s.triangles.insert(s.triangles.end(), {std::uint32_t(f[0]), std::uint32_t(f[2]), std::uint32_t(f[3])});
  }
  return s;
}

TriangleSurface surface_of(const FeModel& model, std::span<const std::int32_t> shells) {
  TriangleSurface s;
  s.positions.resize(model.node_count());
  s.used.assign(model.node_count(), 0);
  for (std::size_t v = 0; v < model.node_count(); ++v) s.positions[v] = model.node_position(v);
  for (std::int32_t sh : shells) {
    const auto c = model.shell_corners(std::size_t(sh));
    const int n = model.shell_corner_count(std::size_t(sh));
    for (int k = 0; k < n; ++k) s.used[std::size_t(c[k])] = 1;
    s.triangles.insert(s.triangles.end(), {std::uint32_t(c[0]), std::uint32_t(c[1]), std::uint32_t(c[2])});
    if (n == 4) s.triangles.insert(s.triangles.end(), {std::uint32_t(c[0]), std::uint32_t(c[2]), std::uint32_t(c[3])});
  }
  return s;
}

double corner_angle_deg(const glm::dvec3& prev, const glm::dvec3& at, const glm::dvec3& next) {
  const glm::dvec3 a = prev - at, b = next - at;
  const double la = glm::length(a), lb = glm::length(b);
  if (la <= 0 || lb <= 0) return 0;
  return glm::degrees(std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0)));
}

// Creases kept (the issue: every original feature edge within half a voxel of a new one): the
// creases of the original part, sampled at their ends and middle, against the new mesh's.
void measure_features(const QuadMesh& mesh, const FeModel& model, std::span<const std::int32_t> shells, double feature_angle,
                      double sliver_width, RemeshFigures& r) {
  FeatureParams fp;
  fp.crease_angle = feature_angle;
  fp.sliver_width = sliver_width;
  fp.only_shells = shells;
  const FeatureResult old_f = detect_features(model, fp);
  if (!old_f.status.ok()) return;
  std::vector<std::array<glm::dvec3, 2>> old_creases, new_creases;
  for (std::size_t e = 0; e < old_f.feature_edges.size(); ++e)
    if (old_f.feature_edge_kinds[e] & (feature_crease | feature_t_joint))
      old_creases.push_back({model.node_position(std::size_t(old_f.feature_edges[e][0])), model.node_position(std::size_t(old_f.feature_edges[e][1]))});
  r.feature_edges = int(old_creases.size());
  r.sliver_creases = old_f.sliver_crease_count;
  if (old_creases.empty()) return;
  const FeModel fresh = quad_mesh_model(mesh);
  FeatureParams np;
  np.crease_angle = feature_angle;
  const FeatureResult new_f = detect_features(fresh, np);
  // A crease closer to the rim than about half a voxel (a lip) has no room for an element row
  // beside it: the new mesh keeps it on its boundary, which is a feature line too.
  for (std::size_t e = 0; e < new_f.feature_edges.size(); ++e)
    if (new_f.feature_edge_kinds[e] & (feature_crease | feature_boundary | feature_t_joint))
      new_creases.push_back({fresh.node_position(std::size_t(new_f.feature_edges[e][0])), fresh.node_position(std::size_t(new_f.feature_edges[e][1]))});
  const SegmentGrid grid(std::move(new_creases));
  for (const auto& c : old_creases)
    for (double t : {0.0, 0.5, 1.0}) {
      const glm::dvec3 p = glm::mix(c[0], c[1], t);
      const double best = grid.distance(p);
      if (std::isfinite(best) && best > r.feature_distance) r.feature_distance = best, r.feature_distance_at = p;
    }
}

// How many of `shells` use each edge (node pair, smaller first).
std::map<std::pair<std::int32_t, std::int32_t>, int> edge_uses(const FeModel& model, std::span<const std::int32_t> shells) {
  std::map<std::pair<std::int32_t, std::int32_t>, int> uses;
  for (std::int32_t sh : shells) {
    const auto c = model.shell_corners(std::size_t(sh));
    const int n = model.shell_corner_count(std::size_t(sh));
    for (int k = 0; k < n; ++k) ++uses[{std::min(c[k], c[(k + 1) % n]), std::max(c[k], c[(k + 1) % n])}];
  }
  return uses;
}

// The rim corners of the part sharper than 30 degrees (the angles of its elements at a boundary
// node add up to less): no mesh that keeps the rim has its angles within 30..150 there.
std::vector<glm::dvec3> sharp_rim_corners(const FeModel& model, std::span<const std::int32_t> shells) {
  std::map<std::int32_t, double> angle;
  for (std::int32_t sh : shells) {
    const auto c = model.shell_corners(std::size_t(sh));
    const int n = model.shell_corner_count(std::size_t(sh));
    for (int k = 0; k < n; ++k)
      angle[c[k]] += corner_angle_deg(model.node_position(std::size_t(c[(k + n - 1) % n])), model.node_position(std::size_t(c[k])),
                                      model.node_position(std::size_t(c[(k + 1) % n])));
  }
  std::vector<glm::dvec3> out;
  std::map<std::int32_t, char> on_rim;
  for (const auto& [e, n] : edge_uses(model, shells))
    if (n == 1) on_rim[e.first] = on_rim[e.second] = 1;
  for (const auto& [v, yes] : on_rim)
    if (angle[v] < 30) out.push_back(model.node_position(std::size_t(v)));
  return out;
}

// Whether the element's angle below 30 degrees lies on one of `corners` (within a hundredth of
// its mean edge).
bool at_sharp_corner(const std::array<glm::dvec3, 4>& p, int n, std::span<const glm::dvec3> corners) {
  double mean = 0;
  for (int k = 0; k < n; ++k) mean += glm::length(p[std::size_t((k + 1) % n)] - p[std::size_t(k)]) / n;
  for (int k = 0; k < n; ++k) {
    if (corner_angle_deg(p[std::size_t((k + n - 1) % n)], p[std::size_t(k)], p[std::size_t((k + 1) % n)]) >= 30) continue;
    const bool on = std::any_of(corners.begin(), corners.end(), [&](const glm::dvec3& c) { return glm::length(c - p[std::size_t(k)]) <= 0.01 * mean; });
    if (!on) return false;
  }
  return true;
}

}  // namespace

std::vector<std::array<glm::dvec3, 2>> part_boundary_segments(const FeModel& model, std::span<const std::int32_t> shells) {
  std::vector<std::array<glm::dvec3, 2>> out;
  for (const auto& [e, n] : edge_uses(model, shells))
    if (n == 1) out.push_back({model.node_position(std::size_t(e.first)), model.node_position(std::size_t(e.second))});
  return out;
}

RemeshFigures measure_remesh(const QuadMesh& mesh, const FeModel& model, std::span<const std::int32_t> shells_in,
                             Progress& progress, double feature_angle, double sliver_width) {
  RemeshFigures r;
  std::vector<std::int32_t> shells(shells_in.begin(), shells_in.end());
  if (shells.empty())
    for (std::size_t s = 0; s < model.shell_count(); ++s) shells.push_back(std::int32_t(s));
  r.min_angle_deg = mesh.faces.empty() ? 0 : 180;
  const std::vector<glm::dvec3> sharp = sharp_rim_corners(model, shells);
  for (const auto& f : mesh.faces) {
    const int n = f[3] < 0 ? 3 : 4;
    std::array<glm::dvec3, 4> p{};
    for (int k = 0; k < n; ++k) p[std::size_t(k)] = mesh.nodes[std::size_t(f[std::size_t(k)])];
    const ElementQuality q = n == 3 ? tria_quality({p[0], p[1], p[2]}) : quad_quality({p[0], p[1], p[2], p[3]});
    (n == 3 ? r.trias : r.quads) += 1;
    r.min_angle_deg = std::min(r.min_angle_deg, q.min_angle_deg);
    r.max_angle_deg = std::max(r.max_angle_deg, q.max_angle_deg);
    r.max_warping_deg = std::max(r.max_warping_deg, q.warping_deg);
    if (q.min_angle_deg < 30 || q.max_angle_deg > 150) {
      ++r.out_of_range;
      if (q.min_angle_deg < 5 || q.max_angle_deg > 175) ++r.degenerate;
      if (q.max_angle_deg <= 150 && !sharp.empty() && at_sharp_corner(p, n, sharp)) ++r.out_of_range_at_sharp_corners;
    }
    for (int k = 0; k < n; ++k) {
      const double a = corner_angle_deg(p[std::size_t((k + n - 1) % n)], p[std::size_t(k)], p[std::size_t((k + 1) % n)]);
      ++r.angle_histogram[std::size_t(std::clamp(int(a / 10), 0, 17))];
    }
  }
  const DeviationResult dev = deviation(surface_of(mesh), surface_of(model, shells), {}, progress);
  if (dev.status.ok()) r.hausdorff_to_original = dev.hausdorff_forward, r.hausdorff_from_original = dev.hausdorff_backward;
  const SegmentGrid rim(part_boundary_segments(model, shells));
  for (const auto& e : boundary_edges(mesh)) {
    ++r.boundary_edges;
    const glm::dvec3 a = mesh.nodes[std::size_t(e[0])], b = mesh.nodes[std::size_t(e[1])];
    for (const glm::dvec3& p : {a, 0.5 * (a + b), b}) {
      const double best = rim.distance(p);
      if (std::isfinite(best) && best > r.boundary_distance) r.boundary_distance = best, r.boundary_distance_at = p;
    }
  }
  measure_features(mesh, model, shells, feature_angle, sliver_width, r);
  return r;
}

std::vector<std::string> bars_missed(const RemeshFigures& f, double voxel, const RemeshBars& bars) {
  std::vector<std::string> out;
  char line[128];
  const auto say = [&](auto... args) { std::snprintf(line, sizeof line, args...), out.emplace_back(line); };
  const int elements = f.quads + f.trias;
  if (elements == 0) return {"no elements"};
  const double share = double(f.quads) / elements;
  if (share < bars.quad_share) say("quads %.1f%% < %.0f%%", 100 * share, 100 * bars.quad_share);
  if (const int off = f.out_of_range - f.out_of_range_at_sharp_corners; off > 0)
    say("%d element%s outside 30..150 deg", off, off == 1 ? "" : "s");
  const double h = voxel > 0 ? voxel : 1.0;
  if (f.hausdorff_to_original > bars.hausdorff * h) say("Hausdorff new->old %.2f > %.2g voxel", f.hausdorff_to_original / h, bars.hausdorff);
  if (f.hausdorff_from_original > bars.hausdorff * h) say("Hausdorff old->new %.2f > %.2g voxel", f.hausdorff_from_original / h, bars.hausdorff);
  if (f.boundary_distance > bars.boundary * h) say("boundary %.2f > %.2g voxel", f.boundary_distance / h, bars.boundary);
  if (f.feature_edges > 0 && f.feature_distance > bars.feature * h) say("creases %.2f > %.2g voxel", f.feature_distance / h, bars.feature);
  return out;
}

}  // namespace tessera::fe
