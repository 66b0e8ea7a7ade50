#pragma once
// The per-patch work of build_ses: each function computes one patch, its area, its share of the
// divergence-theorem volume and its atoms' area shares, from the reduced surface alone, so the
// patches run in parallel in any order. Private to src/mol/surface. docs/ses.md.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "mol/surface/ses_sphere.hpp"
#include "tessera/mol/surface/ses.hpp"

namespace tessera::mol::ses_detail {

// What the sums and the convex patches need beside the SesTorusPatch, kept small (128k of them on
// 1AON): the contact arcs are rebuilt from the patch's frame and these heights.
struct TorusWork {
  double flux = 0;                    // ∫ (x − origin)·ν dA, ν the normal out of the molecule; Å³
  std::array<double, 2> atom_area{};  // shares of patch.atoms[0], [1]; Å²
  std::array<double, 2> cap_h{};      // cos of the angular radius of the cap each contact circle cuts off its atom (towards the other)
  std::array<double, 2> rho{};        // the contact circles' radii on the unit spheres
  /// The contact arc on atoms[side]'s unit sphere, run with the convex patch on its left.
  CircleArc contact(const SesTorusPatch& p, int side) const;
};
/// Fills `patch` (written in place into the result: no copy of the big struct).
TorusWork torus_patch(const ReducedSurface& rs, std::uint32_t edge, const glm::dvec3& origin, SesTorusPatch& patch);

/// The atom's sphere left of `arcs` (its contact arcs in one component); `pole` a direction from
/// the atom centre that no probe reaches (the centre of the largest contact cap). No arcs: the
/// whole sphere (an isolated atom). Fills `patch`, returns its flux (Å³).
double convex_patch(const ReducedSurface& rs, std::uint32_t atom, std::uint32_t component,
                    std::span<const CircleArc> arcs, const glm::dvec3& pole, const glm::dvec3& origin, SesConvexPatch& patch);

/// Face probes near a point: a uniform grid of cell 2 r_p.
class ProbeGrid {
 public:
  explicit ProbeGrid(const ReducedSurface& rs);
  struct Hit {
    std::uint32_t face;
    glm::dvec3 probe;
  };
  /// The faces whose probe lies within `radius` (<= 2 r_p) of p, ascending.
  void near(const glm::dvec3& p, double radius, std::vector<Hit>& out) const;

 private:
  glm::dvec3 lo_{0.0};
  double cell_ = 1;
  std::array<std::int64_t, 3> dims_{1, 1, 1};
  struct Entry {
    std::int64_t key;  // cell
    std::uint32_t face;
    glm::dvec3 probe;  // copied: the query reads it without touching rs.faces
  };
  std::vector<Entry> sorted_;  // by (key, face)
  std::vector<std::uint32_t> cell_begin_;  // sorted_ range of each cell (dims_ product + 1); empty when too many cells
};

struct ConcaveWork {
  double flux = 0;
  std::array<double, 3> atom_area{};    // shares of patch.atoms[0..2]
  std::vector<glm::dvec4> cutting;      // the probes that take a part away
};
/// Fills `patch` but its cutting range (set when the cutting probes are gathered in face order).
ConcaveWork concave_patch(const ReducedSurface& rs, std::uint32_t face, const ProbeGrid& grid, const glm::dvec3& origin,
                          SesConcavePatch& patch);

}  // namespace tessera::mol::ses_detail
