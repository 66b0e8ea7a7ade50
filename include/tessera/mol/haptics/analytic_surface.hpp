#pragma once
// Analytic contact surfaces for tests and demos: a half-space bounded by a plane, a solid ball.
#include <glm/glm.hpp>

#include "tessera/mol/haptics/contact_surface.hpp"

namespace tessera::mol::haptics {

/// The solid normal·(x − origin) < 0; the outside is where the normal points.
class PlaneSurface final : public ContactSurface {
 public:
  PlaneSurface(const glm::dvec3& origin, const glm::dvec3& normal);
  bool closest(const glm::dvec3& x, double search_radius, SurfacePoint& out) const override;
  bool conservative_planes() const override { return true; }

 private:
  glm::dvec3 origin_, normal_;
};

/// A solid ball.
class SphereSurface final : public ContactSurface {
 public:
  SphereSurface(const glm::dvec3& centre, double radius);
  bool closest(const glm::dvec3& x, double search_radius, SurfacePoint& out) const override;
  bool conservative_planes() const override { return true; }

 private:
  glm::dvec3 centre_;
  double radius_;
};

}  // namespace tessera::mol::haptics
