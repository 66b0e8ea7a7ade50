#pragma once
// The van der Waals surface as a contact surface: the boundary of the union of atom spheres
// (centre xyz, radius w; Å). A uniform grid over the centres, built once, finds the atoms near a
// query. Distances are exact outside the union (min over atoms of |x − a_i| − R_i) and, inside it,
// that same minimum: a lower bound of the depth, which is all the proxy needs (it never goes in).
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/core/spatial_grid.hpp"
#include "tessera/mol/haptics/contact_surface.hpp"

namespace tessera::mol::haptics {

class SphereUnionSurface final : public ContactSurface {
 public:
  /// Atoms with radius <= 0 or a non-finite coordinate are left out (never touched).
  explicit SphereUnionSurface(std::span<const glm::dvec4> atoms);

  bool closest(const glm::dvec3& x, double search_radius, SurfacePoint& out) const override;
  /// One tangent plane per atom sphere within search_radius, nearest first; when more spheres
  /// are in reach than out holds, complete_within is the distance of the nearest one left out.
  ConstraintQuery constraints(const glm::dvec3& x, double search_radius, std::span<SurfacePoint> out) const override;
  bool conservative_planes() const override { return true; }

  std::span<const glm::dvec4> atoms() const { return atoms_; }
  double max_radius() const { return max_radius_; }

 private:
  SurfacePoint point_on(std::uint32_t atom, const glm::dvec3& x) const;

  std::vector<glm::dvec4> atoms_;
  SpatialGrid grid_;
  double max_radius_ = 0.0;
};

/// The point of sphere (c, r) nearest x, its outward normal and x's signed distance; at the centre
/// the normal is +z (any direction is nearest; this one keeps the answer deterministic).
SurfacePoint sphere_point(const glm::dvec4& sphere, const glm::dvec3& x, std::uint32_t atom);

}  // namespace tessera::mol::haptics
