#pragma once
// Internal to build_distance_volume: the part's shells oriented consistently and split into
// triangles, with the normals the sign and the boundary test read at the closest point (face,
// edge or vertex), and the feature marks of the volume's cells.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/core/progress.hpp"
#include "tessera/fe/model/model.hpp"
#include "tessera/fe/remesh/distance_volume.hpp"

namespace tessera::fe::volume_detail {

struct PartSurface {
  std::vector<std::int32_t> shells;          // the part: sorted, distinct
  std::vector<std::int32_t> surface_shells;  // those with an area, which are voxelized
  int flipped = 0;                   // shells turned to agree with their neighbours
  // Triangles of the surface shells (quads split along corners 0-2), oriented; zero-area
  // halves are left out.
  std::vector<std::uint32_t> triangles;            // 3 node indices each
  std::vector<glm::dvec3> triangle_normals;        // unit
  std::vector<std::array<std::int32_t, 3>> triangle_edges;  // edges (v0 v1), (v1 v2), (v2 v0)
  // Edges of the triangles: element edges shared by every triangle on them, and one edge per
  // quad diagonal (inside its element). Normal: the normalised sum of the adjacent triangles'.
  std::vector<glm::dvec3> edge_normals;
  std::vector<std::uint8_t> edge_on_boundary;  // an element edge of one shell of the part
  // Per model node: the angle-weighted normal of its triangles (the pseudonormal, whose sign
  // test is exact on closed surfaces), and whether it ends a boundary edge.
  std::vector<glm::dvec3> vertex_normals;
  std::vector<std::uint8_t> vertex_on_boundary;
  std::vector<std::array<glm::dvec3, 2>> boundary_segments;  // as the oriented shell runs along them
  double shortest_edge = 0;  // shortest element edge of non-zero length
  double median_edge = 0;    // median element edge of non-zero length
  double area = 0;
  glm::dvec3 lo{0.0}, hi{0.0};  // bounding box of the shells' nodes
};

/// Orients and triangulates `shells` (all when empty). Throws Error(invalid_input) for no
/// shells, a bad index, nothing but degenerate shells, or a non-orientable part.
PartSurface prepare_surface(const FeModel& model, std::span<const std::int32_t> shells);

/// Fills volume.feature_segments / feature_corners from fe::detect_features over
/// `feature_shells` (empty: `shells`), the edges of `shells` only, and marks the cells each
/// segment passes through and the cells holding a corner.
void mark_features(const FeModel& model, std::span<const std::int32_t> shells, std::span<const std::int32_t> feature_shells,
                   const VolumeParams& params, DistanceVolume& volume);

}  // namespace tessera::fe::volume_detail
