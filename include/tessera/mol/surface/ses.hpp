#pragma once
// The solvent excluded surface (SES, Connolly) from a reduced surface (thesis §3.3.3): a convex
// sphere patch per RS-vertex (the atom sphere's part the probe touches), a toroidal patch per
// RS-edge (the saddle the probe sweeps between its two faces), a concave spherical triangle per
// RS-face (the probe sphere's part between its three contact points). Singularities: spindle tori
// (major radius < probe radius) and concave triangles cut by other probes (the cutting probes of
// each RS-edge, also RS-faces on the same three atoms from both sides). Area and volume are exact,
// from the patches (no triangulation). Every patch carries what its ray-cast impostor needs.
// docs/ses.md.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/mol/surface/reduced_surface.hpp"

namespace tessera::mol {

struct SesParams {
  int max_threads = 0;  // 0 = all cores; the result does not depend on it
};

struct SesConvexPatch {
  std::uint32_t atom = rs_none;       // the sphere is rs.atoms[atom]
  std::uint32_t component = rs_none;  // one patch per (atom, component)
  double area = 0;                    // Å²
};

struct SesTorusPatch {
  std::uint32_t edge = rs_none;            // index into rs.edges
  std::array<std::uint32_t, 2> atoms{rs_none, rs_none};
  std::uint32_t component = rs_none;
  glm::dvec3 center{0.0};                  // torus centre on the axis between the atoms
  glm::dvec3 axis{0.0, 0.0, 1.0};          // unit, from atoms[0] to atoms[1]
  double major_radius = 0;                 // R: torus centre to the probe-centre circle
  double minor_radius = 0;                 // r: the probe radius
  glm::dvec3 visibility_center{0.0};       // eq. 3.4, world coordinates (the thesis gives it relative to center): the patch lies inside this sphere
  double visibility_radius = 0;
  glm::dvec3 start_dir{1.0, 0.0, 0.0};     // unit, perpendicular to axis: centre towards faces[0]'s probe
  glm::dvec3 end_dir{1.0, 0.0, 0.0};       // the same towards faces[1]'s probe; the probe turns right-handed about axis from start to end
  double sweep = 0;                        // the angle from start to end, (0, 2π]; 2π: a free torus; 0: both faces at one probe position (degenerate input), no surface
  bool spindle = false;                    // R < r: the part inside the spindle sphere (radius sqrt(r² − R²)) is cut away
  double area = 0;                         // Å²
};

struct SesConcavePatch {
  std::uint32_t face = rs_none;            // index into rs.faces
  std::array<std::uint32_t, 3> atoms{rs_none, rs_none, rs_none};
  std::uint32_t component = rs_none;
  glm::dvec3 probe{0.0};                   // probe centre; the sphere radius is rs.probe_radius
  std::array<glm::dvec3, 3> vertices{};    // the probe's contact points with atoms[0..2]
  std::uint32_t cutting_begin = 0, cutting_count = 0;  // range of SesResult::cutting_probes that cut this patch
  bool singular = false;                   // cut by another probe
  double area = 0;                         // Å², after the cuts
};

struct SesComponentMeasure {
  bool outer = true;  // false: an internal cavity
  double area = 0;    // Å²
  double volume = 0;  // Å³ enclosed by this component's surface (positive, also for a cavity)
};

struct SesResult {
  std::vector<SesConvexPatch> convex;
  std::vector<SesTorusPatch> tori;
  std::vector<SesConcavePatch> concave;
  std::vector<glm::dvec4> cutting_probes;   // xyz centre, w radius; ranges per concave patch
  std::vector<SesComponentMeasure> components;  // parallel to rs.components
  std::vector<double> atom_area;             // Å² of SES per input atom: its convex patch plus its shares of tori and concave triangles (buried: 0)
  double area = 0;          // Å², every component (outer surfaces and cavities)
  double volume = 0;        // Å³ inside the molecule: outer volumes minus cavity volumes
  double outer_area = 0;    // the outer components alone
  double outer_volume = 0;  // enclosed by the outer components (cavities filled)
  int toroidal_pairs = 0;   // distinct atom pairs with a torus patch (NanoShaper's "toroidal" count)
  int singular = 0;         // concave patches cut by another probe
  int double_sided = 0;     // concave patches whose three atoms another face touches from the other side (NanoShaper's "singular")
  Status status;
};

/// The SES patches of `rs`, their area and volume. Never throws.
SesResult build_ses(const ReducedSurface& rs, const SesParams& params = {}, Progress& progress = Progress::none());

}  // namespace tessera::mol
