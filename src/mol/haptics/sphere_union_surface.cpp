#include "tessera/mol/haptics/sphere_union_surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tessera::mol::haptics {

SurfacePoint sphere_point(const glm::dvec4& sphere, const glm::dvec3& x, std::uint32_t atom) {
  const glm::dvec3 c(sphere);
  const glm::dvec3 v = x - c;
  const double r = glm::length(v);
  const glm::dvec3 n = r > 0.0 ? v / r : glm::dvec3(0, 0, 1);
  return {r - sphere.w, c + sphere.w * n, n, atom};
}

namespace {
std::vector<glm::vec3> centres(std::span<const glm::dvec4> atoms) {
  std::vector<glm::vec3> c;
  c.reserve(atoms.size());
  for (const auto& a : atoms) c.emplace_back(a);
  return c;
}
bool usable(const glm::dvec4& a) {
  return a.w > 0.0 && std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z) && std::isfinite(a.w);
}
// The grid holds float centres; widen the query by this so rounding never loses an atom.
constexpr double grid_slack = 1e-3;
}  // namespace

SphereUnionSurface::SphereUnionSurface(std::span<const glm::dvec4> atoms) : atoms_(atoms.begin(), atoms.end()) {
  std::vector<glm::vec3> c = centres(atoms_);
  for (std::size_t i = 0; i < atoms_.size(); ++i) {
    if (usable(atoms_[i])) max_radius_ = std::max(max_radius_, atoms_[i].w);
    else c[i] = glm::vec3(std::numeric_limits<float>::quiet_NaN());  // the grid leaves these out
  }
  grid_ = SpatialGrid(c, float(std::max(1.0, 2.0 * max_radius_)));
}

SurfacePoint SphereUnionSurface::point_on(std::uint32_t atom, const glm::dvec3& x) const {
  return sphere_point(atoms_[atom], x, atom);
}

bool SphereUnionSurface::closest(const glm::dvec3& x, double search_radius, SurfacePoint& out) const {
  if (!(search_radius >= 0.0)) return false;
  double best = std::numeric_limits<double>::infinity();
  std::uint32_t best_atom = no_atom;
  grid_.for_each_within(glm::vec3(x), float(search_radius + max_radius_ + grid_slack), [&](std::uint32_t i, float) {
    const double d = glm::length(x - glm::dvec3(atoms_[i])) - atoms_[i].w;
    if (d < best) best = d, best_atom = i;
  });
  if (best_atom == no_atom || !(std::abs(best) <= search_radius)) return false;
  out = point_on(best_atom, x);
  return true;
}

ConstraintQuery SphereUnionSurface::constraints(const glm::dvec3& x, double search_radius, std::span<SurfacePoint> out) const {
  ConstraintQuery q;
  q.complete_within = search_radius;
  if (out.empty() || !(search_radius >= 0.0)) return q;
  // Keep the nearest out.size() by insertion: out is small (the solver's stack buffer).
  grid_.for_each_within(glm::vec3(x), float(search_radius + max_radius_ + grid_slack), [&](std::uint32_t i, float) {
    const double d = glm::length(x - glm::dvec3(atoms_[i])) - atoms_[i].w;
    if (d > search_radius) return;
    std::size_t k = q.count;
    if (k == out.size()) {
      if (d >= out[k - 1].distance) {
        q.complete_within = std::min(q.complete_within, d);
        return;
      }
      q.complete_within = std::min(q.complete_within, out[k - 1].distance);
      --k;
    } else {
      ++q.count;
    }
    while (k > 0 && out[k - 1].distance > d) {
      out[k] = out[k - 1];
      --k;
    }
    out[k] = point_on(i, x);
  });
  return q;
}

}  // namespace tessera::mol::haptics
