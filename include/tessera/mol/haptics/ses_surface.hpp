#pragma once
// The solvent excluded surface (SES) as a contact surface, from its exact definition rather than
// a mesh: let F be the set of free probe centres, the complement of the union U of the inflated
// balls B(a_i, R_i + r_p). A point x is outside the SES solid iff d(x, F) < r_p, so
//   inside U:   s(x) = r_p − d(x, F), and d(x, F) is the distance to the boundary of U, whose
//               nearest point c* is a radial projection onto one inflated sphere, the nearest
//               point of a pairwise intersection circle or a triple intersection point; each
//               candidate counts only if no other inflated ball contains it, and the minimum over
//               those is exact;
//   outside U:  s(x) = min_i |x − a_i| − R_i (x is a free probe centre; the nearest atom's contact
//               point is on the SES, so this is exact too).
// The nearest surface point is q = c* + r_p (x − c*)/|x − c*| and the outward normal
// n = (c* − x)/|x − c*| points from the contact towards the free probe centre. On and inside the
// SES s is the exact signed distance; outside it, within U, it is a lower bound (the probe ball
// B(c*, r_p) is free, a second probe may reach farther), which is what a proxy needs.
// docs/haptics.md "Surface feel". Only atoms with ||x − a_i| − (R_i + r_p)| < r_p + search matter; a grid
// over the centres finds them. Per-query scratch is reserved up front: one querying thread.
//
// Candidates: the exposed parts of the boundary of U are exactly what the reduced surface lists
// (mol/surface/reduced_surface.hpp): its vertices are the atoms with an exposed inflated sphere,
// its edges the pairs with an exposed circle arc, its faces' probes the exposed triple points.
// Built once, it turns the O(n³) triple search of a query into a grid look-up and leaves only the
// spheres and circles of RS vertices and edges to test. brute_force tests every sphere, pair and
// triple near x (the oracle the tests compare with).
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/core/spatial_grid.hpp"
#include "tessera/mol/haptics/contact_surface.hpp"

namespace tessera::mol::haptics {

enum class SesCandidates : std::uint8_t { reduced_surface, brute_force };

class SesSurface final : public ContactSurface {
 public:
  /// Atoms (centre, vdW radius; Å) with radius <= 0 or a non-finite coordinate are left out.
  /// The reduced surface is built here (TEM-1: ~45 ms on 2 cores, BM_SesBuildTem1); should it fail, the
  /// surface falls back to brute_force.
  explicit SesSurface(std::span<const glm::dvec4> atoms, double probe_radius = 1.4,
                      SesCandidates candidates = SesCandidates::reduced_surface);

  bool closest(const glm::dvec3& x, double search_radius, SurfacePoint& out) const override;

  /// The free probe centre nearest x (c* above; x itself when x is free), if within max_distance.
  bool nearest_free_centre(const glm::dvec3& x, double max_distance, glm::dvec3& centre) const;

  double probe_radius() const { return probe_; }
  SesCandidates candidates() const { return candidates_; }
  std::span<const glm::dvec4> atoms() const { return atoms_; }

 private:
  struct Near {
    glm::dvec3 centre;
    double rho = 0.0;  // inflated radius R + r_p
    double gap = 0.0;  // ||x − a| − rho|: distance from x to this inflated sphere
    std::uint32_t atom = 0;
  };
  struct FreeCentre {
    glm::dvec3 centre{0.0};
    glm::dvec3 fallback_normal{0, 0, 1};  // outward when x sits on the boundary of U itself
    double distance = 0.0;
    bool inside_u = false;
  };
  bool free_centre(const glm::dvec3& x, double max_distance, FreeCentre& out) const;
  void gather(const glm::dvec3& x, double reach) const;
  /// No inflated ball in near_ other than those of atoms a, b, c holds p.
  bool exposed(const glm::dvec3& p, std::uint32_t a, std::uint32_t b, std::uint32_t c) const;
  void radial_candidates(const glm::dvec3& x, bool rs_only, double& best, bool& found, FreeCentre& out) const;
  void brute_candidates(const glm::dvec3& x, double& best, bool& found, FreeCentre& out) const;
  void rs_candidates(const glm::dvec3& x, double& best, bool& found, FreeCentre& out) const;
  std::uint32_t nearest_vdw(const glm::dvec3& q) const;
  /// The point of the intersection circle of inflated atoms i and j nearest x; false: no circle.
  bool circle_point(std::uint32_t i, std::uint32_t j, const glm::dvec3& x, glm::dvec3& p) const;

  std::vector<glm::dvec4> atoms_;
  SpatialGrid grid_;
  double probe_ = 1.4;
  double max_radius_ = 0.0;
  SesCandidates candidates_ = SesCandidates::reduced_surface;
  std::vector<std::uint8_t> rs_vertex_;        // per atom: 1 when its inflated sphere is exposed somewhere
  std::vector<std::uint32_t> pair_start_;      // CSR per atom: partners j > i with an exposed arc
  std::vector<std::uint32_t> pair_partner_;
  std::vector<glm::dvec3> triple_points_;      // RS face probes: the exposed triple points
  std::vector<glm::dvec3> triple_normals_;     // outward at each (away from its three atoms)
  SpatialGrid triple_grid_;
  mutable std::vector<Near> near_;  // scratch, capacity = atom count: never reallocates
  // The last free centre found: a known point of the boundary of U, an upper bound for the next
  // query (the servo queries near where it queried last). It never changes an answer's value.
  mutable glm::dvec3 hint_{0.0}, hint_normal_{0, 0, 1};
  mutable bool has_hint_ = false;
};

}  // namespace tessera::mol::haptics
