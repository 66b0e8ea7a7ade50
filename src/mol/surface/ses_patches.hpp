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

struct TorusWork {
  SesTorusPatch patch;
  double flux = 0;                   // ∫ (x − origin)·ν dA, ν the normal out of the molecule; Å³
  std::array<double, 2> atom_area{};  // shares of patch.atoms[0], [1]; Å²
  std::array<CircleArc, 2> contact;   // the contact arcs on the atoms' unit spheres, run with the convex patch on their left
  std::array<double, 2> cap_h{};      // cos of the angular radius of the cap each contact circle cuts off its atom (towards the other)
};
TorusWork torus_patch(const ReducedSurface& rs, std::uint32_t edge, const glm::dvec3& origin);

struct ConvexWork {
  SesConvexPatch patch;
  double flux = 0;
};
/// The atom's sphere left of `arcs` (its contact arcs in one component); `pole` a direction from
/// the atom centre that no probe reaches (the centre of the largest contact cap). No arcs: the
/// whole sphere (an isolated atom).
ConvexWork convex_patch(const ReducedSurface& rs, std::uint32_t atom, std::uint32_t component,
                        std::span<const CircleArc> arcs, const glm::dvec3& pole, const glm::dvec3& origin);

/// Face probes near a point: a uniform grid of cell 2 r_p.
class ProbeGrid {
 public:
  explicit ProbeGrid(const ReducedSurface& rs);
  /// The faces whose probe lies within `radius` (<= 2 r_p) of p, ascending.
  void near(const glm::dvec3& p, double radius, std::vector<std::uint32_t>& out) const;

 private:
  const ReducedSurface& rs_;
  glm::dvec3 lo_{0.0};
  double cell_ = 1;
  std::array<std::int64_t, 3> dims_{1, 1, 1};
  std::vector<std::pair<std::int64_t, std::uint32_t>> sorted_;  // (cell key, face)
};

struct ConcaveWork {
  SesConcavePatch patch;
  double flux = 0;
  std::array<double, 3> atom_area{};    // shares of patch.atoms[0..2]
  std::vector<glm::dvec4> cutting;      // the probes that take a part away
};
ConcaveWork concave_patch(const ReducedSurface& rs, std::uint32_t face, const ProbeGrid& grid, const glm::dvec3& origin);

}  // namespace tessera::mol::ses_detail
