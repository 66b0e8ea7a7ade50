#pragma once
// The quad mesh dual to the isosurface of a distance volume (thesis §2.2.3, "Quad Mesh
// Generation", after Nielson's dual operator): one node per isosurface piece in each cube (the
// mean of its edge points), one quad round every grid edge with a sign change whose four cubes
// are all valid. Past the part's open boundary the volume runs the surface on in its tangent plane
// for a few voxels (then voxels are invalid and cubes give nothing): the mesh overshoots the rim
// and is trimmed on it, its new boundary nodes on the old boundary. Nodes in cubes a feature line crosses move to its closest point, a
// cube holding a feature corner puts its node on the corner.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/core/progress.hpp"
#include "tessera/fe/remesh/distance_volume.hpp"

namespace tessera::fe {

struct QuadMesh {
  std::vector<glm::dvec3> nodes;
  std::vector<std::array<std::int32_t, 4>> faces;  // quads; a triangle has corner 3 = -1; normals towards positive distance
};

/// The corners of a face of a QuadMesh: 3 for a triangle, else 4.
inline int corner_count(const std::array<std::int32_t, 4>& f) { return f[3] < 0 ? 3 : 4; }

struct DualMeshResult {
  QuadMesh mesh;
  int cubes = 0;             // cubes with a piece of the isosurface
  int feature_nodes = 0;     // nodes moved onto a feature line
  int second_line_nodes = 0;  // of those, nodes beside a cube two lines cross, moved onto the line its own node left
  int corner_nodes = 0;      // nodes moved onto a feature corner
  int boundary_nodes = 0;    // nodes put onto the part's boundary by the rim trim
  int rim_skipped = 0;       // elements the trim dropped: beyond the rim, or collapsed onto it
  int strip_elements = 0;    // elements kept across strips about a voxel wide (keep_strips)
  int rim_flat_corners = 0;  // rim quads turned triangles: a corner on the rim flat (over 160 degrees)
  int rim_gaps_filled = 0;   // triangles added where a rim edge cut across a bulge of the part's boundary
  int rim_folds = 0;         // elements the trim turned over (their rim nodes' order reversed)
  double max_boundary_move = 0;  // model units
};

/// The dual quad mesh of `volume`'s zero isosurface (cube pieces by cube_polygons). With
/// `keep_strips`, an element whose nodes all go onto the rim stays where it spans a strip about a
/// voxel wide from rim to rim (it keeps an area there and its middle lies before the rim): the
/// strip is kept, at the cost of elements out of shape.
DualMeshResult extract_dual_mesh(const DistanceVolume& volume, Progress& progress = Progress::none(), bool keep_strips = false);

/// The boundary edges of a face mesh (used by one face), as node pairs.
std::vector<std::array<std::int32_t, 2>> boundary_edges(const QuadMesh& mesh);

}  // namespace tessera::fe
