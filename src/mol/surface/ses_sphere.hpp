#pragma once
// Regions on a sphere bounded by circle arcs: the measures every SES sphere patch needs (convex
// patches on atoms, concave triangles on probes, with cuts). Everything is on the unit sphere; the
// caller scales by r² (area) and r² (vector area). Private to src/mol/surface. docs/ses.md.
#include <array>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace tessera::mol::ses_detail {

/// An oriented arc of the circle {y : |y| = 1, y·axis = h} on the unit sphere:
/// y(t) = h·axis + rho·(cos t·e1 + sin t·e2) for t from t0 to t0 + dt (dt < 0 runs backwards).
struct CircleArc {
  glm::dvec3 axis{0, 0, 1}, e1{1, 0, 0}, e2{0, 1, 0};  // right-handed: e1 × e2 = axis
  double h = 0, rho = 1;                                // rho = sqrt(1 − h²)
  double t0 = 0, dt = 0;                                // radians
  glm::dvec3 at(double t) const;
  double param(const glm::dvec3& y) const;              // t of a point on the circle, in (−π, π]
};

/// The full circle y·axis = h with a frame, t0 = 0, dt = 2π (counter-clockwise about axis).
CircleArc full_circle(const glm::dvec3& axis, double h);
/// The shorter great-circle arc from a to b (unit, not antipodal).
CircleArc great_arc(const glm::dvec3& a, const glm::dvec3& b);

struct RegionMeasure {
  double area = 0;               // unit sphere: solid angle, sr
  glm::dvec3 vector_area{0.0};   // ∫ n dA over the region, unit sphere
};

/// ∫ n dA of a region from its boundary: ½ ∮ y × dy, closed form per arc.
glm::dvec3 arc_vector_area(const CircleArc& arc);

/// The region left of `arcs` (seen from outside the sphere), which must be its whole oriented
/// boundary. `pole` is any point not in the region: the area is ∮ (1 − cos θ) dφ about −pole
/// (Stokes; the 1-form is smooth away from `pole`), so no loop topology is needed. Closed form
/// per arc (a few ulp of 4π); ill-conditioned only for arcs passing close to −pole.
RegionMeasure region_measure(std::span<const CircleArc> arcs, const glm::dvec3& pole);

/// The points of both circles y·m1 = h1 and y·m2 = h2 on the unit sphere; returns 0 or 2.
int circle_intersections(const glm::dvec3& m1, double h1, const glm::dvec3& m2, double h2, glm::dvec3 out[2]);

/// A cap {y·axis > h} of the unit sphere: another probe's ball seen on this probe's sphere.
struct Cap {
  glm::dvec3 axis{0, 0, 1};
  double h = 1;
};

/// The spherical triangle u[0], u[1], u[2] (counter-clockwise seen from outside, smaller than a
/// hemisphere) minus the union of `caps`: the boundary arcs of what is left.
std::vector<CircleArc> cut_triangle_boundary(const std::array<glm::dvec3, 3>& u, std::span<const Cap> caps);

/// The great-circle sides u[k] → u[k+1] of a triangle, computed once for many caps.
using TriangleSides = std::array<CircleArc, 3>;
TriangleSides triangle_sides(const std::array<glm::dvec3, 3>& u);

/// Whether the cap takes away a part of positive area from the triangle.
bool cap_cuts_triangle(const std::array<glm::dvec3, 3>& u, const Cap& cap);
bool cap_cuts_triangle(const TriangleSides& sides, const std::array<glm::dvec3, 3>& u, const Cap& cap);

/// max y·q over the triangle (its sides from triangle_sides(u)): the cap {y·q > h} takes away a
/// part of positive area exactly when this exceeds h.
double triangle_max_dot(const TriangleSides& sides, const std::array<glm::dvec3, 3>& u, const glm::dvec3& q);

/// Spherical excess of the triangle (Girard), sr; the corner angles in `angles`.
double triangle_excess(const std::array<glm::dvec3, 3>& u, std::array<double, 3>* angles = nullptr);

}  // namespace tessera::mol::ses_detail
