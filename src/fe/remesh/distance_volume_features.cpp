// Feature marks of the distance volume (thesis §2.2.3, "Feature Line Preservation"): the part's
// feature lines from fe::detect_features, and the cells they pass through, so the dual mesh can
// move a node onto the line or the corner in its cell.
#include <algorithm>
#include <cmath>
#include <set>

#include "fe/remesh/distance_volume_surface.hpp"
#include "tessera/fe/features/features.hpp"

namespace tessera::fe::volume_detail {

namespace {

// Slab test of segment a + t (b - a), t in [0, 1], against the box [lo, hi].
bool segment_meets_box(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& lo, const glm::dvec3& hi) {
  double t0 = 0, t1 = 1;
  for (int k = 0; k < 3; ++k) {
    const double d = b[k] - a[k];
    if (d == 0) {
      if (a[k] < lo[k] || a[k] > hi[k]) return false;
      continue;
    }
    double u = (lo[k] - a[k]) / d, w = (hi[k] - a[k]) / d;
    if (u > w) std::swap(u, w);
    t0 = std::max(t0, u);
    t1 = std::min(t1, w);
    if (t0 > t1) return false;
  }
  return true;
}

// Cells (unit cubes in cell coordinates) that segment a-b (cell coordinates) passes through or
// touches: slab by slab along its dominant axis, where it spans at most one cell in the other
// axes, each candidate cell tested exactly against the segment (boxes grown by eps, so a line
// along a cell face marks both sides).
template <class F>
void for_each_cell_on_segment(const glm::dvec3& a, const glm::dvec3& b, const glm::ivec3& cells, F&& f) {
  constexpr double eps = 1e-9;
  const glm::dvec3 d = b - a;
  const glm::dvec3 ad = glm::abs(d);
  const int k = ad.x >= ad.y && ad.x >= ad.z ? 0 : ad.y >= ad.z ? 1 : 2;
  const int s0 = int(std::floor(std::min(a[k], b[k]) - eps)), s1 = int(std::floor(std::max(a[k], b[k]) + eps));
  for (int s = std::max(s0, 0); s <= std::min(s1, cells[k] - 1); ++s) {
    double t0 = 0, t1 = 1;
    if (ad[k] > 0) {
      t0 = (s - eps - a[k]) / d[k];
      t1 = (s + 1 + eps - a[k]) / d[k];
      if (t0 > t1) std::swap(t0, t1);
      t0 = std::max(t0, 0.0);
      t1 = std::min(t1, 1.0);
      if (t0 > t1) continue;
    }
    const glm::dvec3 p0 = a + d * t0, p1 = a + d * t1;
    glm::ivec3 lo(glm::floor(glm::min(p0, p1) - eps)), hi(glm::floor(glm::max(p0, p1) + eps));
    lo[k] = hi[k] = s;
    lo = glm::max(lo, glm::ivec3(0));
    hi = glm::min(hi, cells - 1);
    for (int z = lo.z; z <= hi.z; ++z)
      for (int y = lo.y; y <= hi.y; ++y)
        for (int x = lo.x; x <= hi.x; ++x) {
          const glm::dvec3 c(x, y, z);
          if (segment_meets_box(a, b, c - eps, c + 1.0 + eps)) f(glm::ivec3(x, y, z));
        }
  }
}

}  // namespace

void mark_features(const FeModel& model, std::span<const std::int32_t> shells, std::span<const std::int32_t> feature_shells,
                   const VolumeParams& params, DistanceVolume& volume) {
  FeatureParams fp;
  fp.crease_angle = params.feature_angle;
  fp.only_shells = feature_shells.empty() ? shells : feature_shells;
  fp.sliver_width = params.sliver_width * volume.voxel_size();
  const FeatureResult fr = detect_features(model, fp);
  throw_if_failed(fr.status);
  // A sheet of a larger part: its own edges and nodes only (a line of another sheet near it
  // must not pull its nodes).
  std::set<std::pair<std::int32_t, std::int32_t>> own_edges;
  std::set<std::int32_t> own_nodes;
  if (!feature_shells.empty())
    for (std::int32_t sh : shells) {
      const auto c = model.shell_corners(std::size_t(sh));
      const int n = model.shell_corner_count(std::size_t(sh));
      for (int k = 0; k < n; ++k) own_nodes.insert(c[k]), own_edges.insert({std::min(c[k], c[(k + 1) % n]), std::max(c[k], c[(k + 1) % n])});
    }
  const auto own_edge = [&](std::int32_t a, std::int32_t b) { return feature_shells.empty() || own_edges.count({std::min(a, b), std::max(a, b)}); };
  const auto own_node = [&](std::int32_t v) { return feature_shells.empty() || own_nodes.count(v); };
  const auto cell_coords = [&](const glm::dvec3& p) { return (p - volume.origin()) / volume.voxel_size(); };
  const glm::ivec3 cells = volume.dims() - 1;
  // Boundary edges are the dual mesh's boundary repair (volume.boundary_segments), not lines to snap to.
  for (std::size_t e = 0; e < fr.feature_edges.size(); ++e) {
    if (!(fr.feature_edge_kinds[e] & (feature_crease | feature_part_border | feature_t_joint))) continue;
    if (!own_edge(fr.feature_edges[e][0], fr.feature_edges[e][1])) continue;
    const auto seg = std::uint32_t(volume.feature_segments.size());
    const glm::dvec3 a = model.node_position(fr.feature_edges[e][0]), b = model.node_position(fr.feature_edges[e][1]);
    volume.feature_segments.push_back({a, b});
    volume.feature_segment_joins.push_back((fr.feature_edge_kinds[e] & (feature_t_joint | feature_part_border)) != 0);
    for_each_cell_on_segment(cell_coords(a), cell_coords(b), cells, [&](const glm::ivec3& c) { volume.mark_feature(c, seg); });
  }
  // Corners on the part's boundary are the rim trim's (dual_rim.cpp): on a jagged rim most are
  // noise at the voxel's scale, and the trim keeps those where the rim really turns.
  std::set<std::array<double, 3>> rim_points;
  for (const auto& sg : volume.boundary_segments)
    for (const glm::dvec3& p : sg) rim_points.insert({p.x, p.y, p.z});
  for (const auto n : fr.corner_nodes) {
    if (!own_node(n)) continue;
    const glm::dvec3 p = model.node_position(n);
    const glm::ivec3 c(glm::floor(cell_coords(p)));
    if (!rim_points.count({p.x, p.y, p.z}) && glm::all(glm::greaterThanEqual(c, glm::ivec3(0))) && glm::all(glm::lessThan(c, cells)))
      volume.mark_corner(c, std::int32_t(volume.feature_corners.size()));
    volume.feature_corners.push_back(p);
  }
}

}  // namespace tessera::fe::volume_detail
