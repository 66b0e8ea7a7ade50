#include "tessera/mol/haptics/analytic_surface.hpp"

#include <cmath>

namespace tessera::mol::haptics {

ConstraintQuery ContactSurface::constraints(const glm::dvec3& x, double search_radius, std::span<SurfacePoint> out) const {
  ConstraintQuery q;
  q.complete_within = search_radius;  // right for one-piece surfaces; others override
  if (!out.empty() && closest(x, search_radius, out[0])) q.count = 1;
  return q;
}

PlaneSurface::PlaneSurface(const glm::dvec3& origin, const glm::dvec3& normal)
    : origin_(origin), normal_(glm::length(normal) > 0.0 ? glm::normalize(normal) : glm::dvec3(0, 0, 1)) {}

bool PlaneSurface::closest(const glm::dvec3& x, double search_radius, SurfacePoint& out) const {
  const double d = glm::dot(x - origin_, normal_);
  if (!(std::abs(d) <= search_radius)) return false;
  out = {d, x - d * normal_, normal_, no_atom};
  return true;
}

SphereSurface::SphereSurface(const glm::dvec3& centre, double radius) : centre_(centre), radius_(radius) {}

bool SphereSurface::closest(const glm::dvec3& x, double search_radius, SurfacePoint& out) const {
  const glm::dvec3 v = x - centre_;
  const double r = glm::length(v);
  const double d = r - radius_;
  if (!(std::abs(d) <= search_radius)) return false;
  // At the centre every direction is nearest; +z keeps the answer deterministic.
  const glm::dvec3 n = r > 0.0 ? v / r : glm::dvec3(0, 0, 1);
  out = {d, centre_ + radius_ * n, n, no_atom};
  return true;
}

}  // namespace tessera::mol::haptics
