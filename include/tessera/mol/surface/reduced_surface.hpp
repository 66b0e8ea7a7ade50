#pragma once
// The reduced surface (RS) of Sanner (thesis §3.3.3, eqs. 3.1–3.2): for a probe sphere of radius
// r_p rolling over atom spheres, an RS-face is a probe position touching three atoms and
// intersecting none, its RS-vertices are those atoms' centres and its RS-edges join them. Every
// RS-edge has exactly two faces (or none: a free edge, the probe rolls all the way round its two
// atoms without meeting a third). The solvent excluded surface (mol/surface/ses.hpp) is built
// from it: a convex sphere patch per RS-vertex, a torus patch per RS-edge, a concave spherical
// triangle per RS-face. docs/ses.md.
//
// Conventions every consumer relies on:
// - Atoms are spheres (xyz centre, w radius; Å), indexed as given. Atoms with radius <= 0 or a
//   non-finite coordinate are left out (counted in `ignored_atoms`).
// - A face's atoms are ordered so that (a1 − a0) × (a2 − a0) points from the atoms' plane to the
//   face's probe centre (counter-clockwise seen from the probe). edges[k] joins atoms[k] and
//   atoms[(k + 1) % 3].
// - An edge's atoms are ordered atoms[0] < atoms[1]; its axis is a1 − a0. Rotating right-handed
//   about that axis, the probe sweeps from faces[0]'s probe to faces[1]'s probe through free
//   positions only (the torus patch). The sweep angle is in (0, 2π).
// - Several edges may join the same two atoms (their torus has several free arcs), and two faces
//   may touch the same three atoms (from both sides of a thin layer).
// - Degenerate input (four or more atoms on one probe sphere) is triangulated so that the faces
//   at one probe position do not overlap; each component still closes. The triangulation's
//   diagonals are RS-edges whose two faces have the same probe (sweep 0: no torus patch).
//   Four atoms count as on one probe sphere when some triple's probe lies within ~4e-9 of the
//   coordinates' scale of the fourth atom's sphere (decided per quadruple, the same for every pair
//   that meets it); the polygon is the hull of their contacts seen from the probe, an atom inside
//   it is taken as just off the sphere (no vertex of those faces).
// - Faces are sorted by (sorted atoms, probe), edges by (atoms, faces): two builds of the same
//   input compare equal whatever max_threads.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "tessera/core/params.hpp"
#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"

namespace tessera::mol {

inline constexpr std::uint32_t rs_none = ~0u;
/// Largest coordinate accepted, Å (PDB files stop at 9999.999; crambin still closes with an atom at
/// 1e5, not at 2e5, where the relative tolerances get too coarse); beyond it the
/// build returns invalid_input rather than a surface its relative tolerances cannot resolve.
inline constexpr double rs_max_coordinate = 1e5;

struct ReducedSurfaceParams {
  double probe_radius = 1.4;  // Å (water)
  bool cavities = true;       // also find the components enclosing internal cavities
  int max_threads = 0;        // 0 = all cores; the result does not depend on it
};

inline const FieldTable<ReducedSurfaceParams> reduced_surface_fields{"reduced_surface", "Reduced surface (Sanner; thesis §3.3.3)", {
    field<&ReducedSurfaceParams::probe_radius>("probe_radius", range(0.0, 20.0), "Å", "solvent probe radius (1.4 = water)"),
    field<&ReducedSurfaceParams::cavities>("cavities", "", "also find the surfaces of internal cavities"),
    field<&ReducedSurfaceParams::max_threads>("max_threads", range(0, 64), "", "threads; 0 = all cores (the result is the same)"),
}};

struct RsFace {
  std::array<std::uint32_t, 3> atoms{rs_none, rs_none, rs_none};  // counter-clockwise seen from the probe
  glm::dvec3 probe{0.0};                                           // probe centre touching the three
  std::array<std::uint32_t, 3> edges{rs_none, rs_none, rs_none};  // edges[k]: atoms[k]–atoms[(k+1)%3]
  std::uint32_t component = rs_none;
  bool operator==(const RsFace&) const = default;
};

struct RsEdge {
  std::array<std::uint32_t, 2> atoms{rs_none, rs_none};  // atoms[0] < atoms[1]
  std::array<std::uint32_t, 2> faces{rs_none, rs_none};  // both rs_none: a free edge (full revolution)
  std::uint32_t component = rs_none;
  bool operator==(const RsEdge&) const = default;
};

/// One closed piece of the RS: the outer surface of a molecule, an internal cavity, a free pair
/// or chain (free edges whose atoms have no face) or an isolated atom (a vertex alone). A free edge
/// whose atom is a vertex of faces belongs to that component (a side chain's tip the probe rolls
/// all the way round is part of the protein's surface).
struct RsComponent {
  bool outer = true;           // false: encloses an internal cavity (its probes lie inside another component)
  int vertices = 0, edges = 0, faces = 0;
  int euler() const { return vertices - edges + faces; }  // 2 for a sphere-like piece, 2 - 2g with g handles
  bool operator==(const RsComponent&) const = default;
};

struct ReducedSurface {
  double probe_radius = 1.4;
  std::vector<glm::dvec4> atoms;          // the input spheres the surface was built on
  std::vector<RsFace> faces;
  std::vector<RsEdge> edges;
  /// Per component, its RS-vertices (atom indices, ascending). An atom lining two components (the
  /// outside and a cavity) is a vertex of both; an isolated atom is a component with one vertex.
  std::vector<std::vector<std::uint32_t>> component_vertices;
  std::vector<RsComponent> components;
  int ignored_atoms = 0;                  // radius <= 0 or non-finite
  int buried_atoms = 0;                   // valid atoms that are no RS-vertex
  Status status;                          // ok, cancelled, invalid_input
};

/// The full reduced surface of `atoms`. Never throws; progress.check() between units of work.
ReducedSurface build_reduced_surface(std::span<const glm::dvec4> atoms, const ReducedSurfaceParams& params = {},
                                     Progress& progress = Progress::none());

struct RsUpdateParams {
  double motion_threshold = 0.0;  // Å: atoms that moved less than this since the surface was built keep their old position (0 = exact)
  double rebuild_fraction = 0.3;  // more moved atoms than this share: rebuild from scratch instead (cheaper)
};

struct RsUpdateResult {
  int moved_atoms = 0;            // atoms taken as moved (over the threshold)
  int faces_removed = 0, faces_added = 0;
  bool rebuilt = false;           // the piecewise update was skipped for a full build
  Status status;
};

/// Updates `rs` to the atom positions `atoms` (same count, same radii as rs.atoms) piecewise (thesis
/// "Dynamic Data Processing", Sanner & Olson 1997): removes the faces and edges of moved atoms and the
/// faces whose probe a moved atom now intersects, then treats the open edges again. With
/// motion_threshold 0 the result is the same surface as build_reduced_surface(atoms) (faces may be
/// listed in another order). Atoms under the threshold keep their old position in rs.atoms.
/// A full build instead when more than rebuild_fraction of the atoms moved, when rs reports a
/// defect or another probe radius, and with params.cavities false.
RsUpdateResult update_reduced_surface(ReducedSurface& rs, std::span<const glm::dvec4> atoms,
                                      const ReducedSurfaceParams& params = {}, const RsUpdateParams& update = {},
                                      Progress& progress = Progress::none());

}  // namespace tessera::mol
