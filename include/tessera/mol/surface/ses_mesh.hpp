#pragma once
// A closed triangle mesh of the solvent excluded surface for other tools (OBJ/PLY export): the
// zero set of f(x) = r_p − dist(x, F), F the free probe centres (outside every atom sphere grown
// by r_p), sampled exactly on a uniform grid and contoured by marching tetrahedra (six per cube,
// Freudenthal split): a closed, consistently oriented 2-manifold by construction, normals
// outward. dist(x, F) comes from the RS: F's boundary is made of grown-sphere patches (radial
// push of x), free circle arcs (the RS-edges) and their end points (the RS-face probes).
// docs/ses.md, "Mesh export".
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/mol/surface/reduced_surface.hpp"

namespace tessera::mol {

struct SesMeshParams {
  double resolution = 2.0;  // grid points per Å (spacing 1/resolution Å); (0, 20]
  int max_threads = 0;      // 0 = all cores; the result does not depend on it
};

struct SesMeshResult {
  std::vector<glm::dvec3> vertices;                    // Å, on grid edges (linear interpolation of exact f)
  std::vector<std::array<std::uint32_t, 3>> triangles; // counter-clockwise seen from the solvent
  double area = 0;                                     // Å², sum of the triangles
  double volume = 0;                                   // Å³ enclosed (divergence theorem; cavities subtract)
  std::array<int, 3> grid{0, 0, 0};                   // grid points per axis
  Status status;                                       // ok, cancelled, invalid_input (bad rs or resolution, grid over 200M points)
};

inline constexpr double ses_mesh_max_grid_points = 200e6;

/// Every component of `rs` (cavities too, when rs has them: build the RS with cavities to get
/// their exact concave parts). Never throws.
SesMeshResult build_ses_mesh(const ReducedSurface& rs, const SesMeshParams& params = {}, Progress& progress = Progress::none());

}  // namespace tessera::mol
