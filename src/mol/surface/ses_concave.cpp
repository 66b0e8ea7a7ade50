// Concave patches: the spherical triangle of a face's probe between its three contact points
// (sides on great circles), less what other free probes' balls cover. docs/ses.md "Concave patches".
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "mol/surface/ses_patches.hpp"

namespace tessera::mol::ses_detail {

ProbeGrid::ProbeGrid(const ReducedSurface& rs) : cell_(std::max(1e-6, 2 * rs.probe_radius)) {
  if (rs.faces.empty()) return;
  glm::dvec3 hi = rs.faces[0].probe;
  lo_ = hi;
  for (const auto& f : rs.faces) lo_ = glm::min(lo_, f.probe), hi = glm::max(hi, f.probe);
  for (int k = 0; k < 3; ++k) dims_[k] = std::int64_t((hi[k] - lo_[k]) / cell_) + 1;
  sorted_.reserve(rs.faces.size());
  for (std::uint32_t f = 0; f < rs.faces.size(); ++f) {
    const glm::dvec3 c = (rs.faces[f].probe - lo_) / cell_;
    const std::int64_t ix = std::int64_t(c.x), iy = std::int64_t(c.y), iz = std::int64_t(c.z);
    sorted_.push_back({(ix * dims_[1] + iy) * dims_[2] + iz, f, rs.faces[f].probe});
  }
  std::sort(sorted_.begin(), sorted_.end(), [](const Entry& a, const Entry& b) { return a.key != b.key ? a.key < b.key : a.face < b.face; });
  // A dense cell table spares a binary search per query column; sparse inputs (far apart
  // pieces) keep the searches rather than a table mostly empty.
  const std::int64_t n_cells = dims_[0] * dims_[1] * dims_[2];
  if (n_cells > 8 * std::int64_t(sorted_.size()) + 4096) return;
  cell_begin_.assign(std::size_t(n_cells) + 1, 0);
  for (const auto& e : sorted_) ++cell_begin_[std::size_t(e.key) + 1];
  for (std::size_t c = 0; c < std::size_t(n_cells); ++c) cell_begin_[c + 1] += cell_begin_[c];
}

void ProbeGrid::near(const glm::dvec3& p, double radius, std::vector<Hit>& out) const {
  out.clear();
  const glm::dvec3 c = (p - lo_) / cell_;
  const std::int64_t i0 = std::int64_t(std::floor(c.x)), j0 = std::int64_t(std::floor(c.y)), k0 = std::int64_t(std::floor(c.z));
  const std::int64_t k_lo = std::max<std::int64_t>(0, k0 - 1), k_hi = std::min(dims_[2] - 1, k0 + 1);
  if (k_lo > k_hi) return;
  const double r2 = radius * radius;  // squared: a probe at the rim has a cap of zero area anyway
  // The cells k_lo..k_hi of one (i, j) column are consecutive keys: one search per column.
  for (std::int64_t i = std::max<std::int64_t>(0, i0 - 1); i <= std::min(dims_[0] - 1, i0 + 1); ++i)
    for (std::int64_t j = std::max<std::int64_t>(0, j0 - 1); j <= std::min(dims_[1] - 1, j0 + 1); ++j) {
      const std::int64_t first = (i * dims_[1] + j) * dims_[2] + k_lo, last = first + (k_hi - k_lo);
      auto it = cell_begin_.empty()
                    ? std::lower_bound(sorted_.begin(), sorted_.end(), first, [](const Entry& e, std::int64_t key) { return e.key < key; })
                    : sorted_.begin() + cell_begin_[std::size_t(first)];
      const auto end = cell_begin_.empty() ? sorted_.end() : sorted_.begin() + cell_begin_[std::size_t(last) + 1];
      for (; it != end && it->key <= last; ++it) {
        const glm::dvec3 d = it->probe - p;
        if (glm::dot(d, d) < r2) out.push_back({it->face, it->probe});
      }
    }
  std::sort(out.begin(), out.end(), [](const Hit& a, const Hit& b) { return a.face < b.face; });
}

ConcaveWork concave_patch(const ReducedSurface& rs, std::uint32_t f, const ProbeGrid& grid, const glm::dvec3& origin,
                          SesConcavePatch& patch) {
  const RsFace& face = rs.faces[f];
  const double rp = rs.probe_radius;
  ConcaveWork out;
  patch.face = f;
  patch.atoms = face.atoms;
  patch.component = face.component;
  patch.probe = face.probe;
  std::array<glm::dvec3, 3> u;
  for (int k = 0; k < 3; ++k) {
    u[k] = glm::normalize(glm::dvec3(rs.atoms[face.atoms[k]]) - face.probe);
    patch.vertices[k] = face.probe + rp * u[k];
  }
  // Seen from outside the probe sphere the atoms run clockwise (they are counter-clockwise seen
  // from the probe): swap two so the triangle is on the left of its sides.
  std::array<int, 3> order{0, 1, 2};
  if (glm::dot(u[0], glm::cross(u[1], u[2])) < 0) order = {0, 2, 1};
  const std::array<glm::dvec3, 3> tri{u[order[0]], u[order[1]], u[order[2]]};

  // Every other free probe's ball that reaches into the triangle takes its part away (probes at
  // the same position are the other halves of one triangulated degenerate face).
  // Per-thread scratch: one patch after another, no allocation once warm.
  thread_local std::vector<ProbeGrid::Hit> near;
  thread_local std::vector<Cap> caps;
  caps.clear();
  grid.near(face.probe, 2 * rp, near);
  const TriangleSides sides = triangle_sides(tri);
  // Bounding cap of the triangle (centre mid, cos of its angular radius cos_r): a cheap first
  // rejection of caps clearly apart from it (most of the ~10 neighbours).
  const glm::dvec3 mid = glm::normalize(tri[0] + tri[1] + tri[2]);
  const double cos_r = std::min({glm::dot(mid, tri[0]), glm::dot(mid, tri[1]), glm::dot(mid, tri[2])});
  const double sin_r = std::sqrt(std::max(0.0, 1 - cos_r * cos_r));
  for (const auto& [g, q] : near) {
    const double dist = glm::distance(q, face.probe);
    if (g == f || dist < 1e-9 * (1 + rp)) continue;
    bool seen = false;
    for (const auto& c : out.cutting) seen = seen || glm::distance(glm::dvec3(c), q) < 1e-9 * (1 + rp);
    if (seen) continue;
    const Cap cap{(q - face.probe) / dist, dist / (2 * rp)};
    if (cos_r > 0) {
      // Apart when the angle from mid to the cap axis exceeds r + acos h (each below π/2).
      const double sin_h = std::sqrt(std::max(0.0, 1 - cap.h * cap.h));
      if (glm::dot(mid, cap.axis) < cos_r * cap.h - sin_r * sin_h - 1e-9) continue;
    }
    // Most caps are decided by the triangle's nearest point to the cap axis; only near-tangent
    // ones (within 1e-9, far above the rounding of either test) need the arc splitting.
    const double reach = triangle_max_dot(sides, tri, cap.axis);
    if (reach < cap.h - 1e-9) continue;
    if (reach <= cap.h + 1e-9 && !cap_cuts_triangle(sides, tri, cap)) continue;
    caps.push_back(cap);
    out.cutting.push_back(glm::dvec4(q, rp));
  }
  patch.singular = !caps.empty();

  std::array<double, 3> angles{};
  RegionMeasure m;
  m.area = triangle_excess(tri, &angles);
  if (caps.empty()) {
    for (int k = 0; k < 3; ++k) m.vector_area += arc_vector_area(sides[k]);
  } else {
    const std::vector<CircleArc> boundary = cut_triangle_boundary(tri, caps);
    m = region_measure(boundary, -mid);  // the far side of the probe: never in the triangle
  }
  patch.area = rp * rp * m.area;
  // ν = −n (the solvent is inside the probe): ∫ (x − o)·ν dA = −((p − o)·∫ n dA + r A).
  out.flux = -(glm::dot(face.probe - origin, rp * rp * m.vector_area) + rp * patch.area);
  // Atoms share the patch as the triangle's corner angles (docs/ses.md "Per-atom area").
  const double angle_sum = angles[0] + angles[1] + angles[2];
  for (int k = 0; k < 3; ++k) out.atom_area[order[k]] = angle_sum > 0 ? patch.area * angles[k] / angle_sum : patch.area / 3;
  return out;
}

}  // namespace tessera::mol::ses_detail
