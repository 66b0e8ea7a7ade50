#pragma once
// Private to src/fe/remesh: the dual mesh's boundary repair and the small helpers it shares with
// dual_mesh.cpp.
#include <algorithm>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "segment_grid.hpp"
#include "tessera/fe/remesh/dual_mesh.hpp"

namespace tessera::fe {

inline std::uint64_t cell_key(const glm::ivec3& c) {
  return (std::uint64_t(std::uint32_t(c.x) & 0x1fffff) << 42) | (std::uint64_t(std::uint32_t(c.y) & 0x1fffff) << 21) |
         std::uint64_t(std::uint32_t(c.z) & 0x1fffff);
}

/// Thesis §2.2.3: cubes touching an invalid voxel give no polygon, so the dual mesh ends short of
/// the part's open boundary. The volume runs the surface on past the rim (rim_extension), so the
/// mesh overshoots it, and this trims it on the rim: nodes beyond the rim (by the volume's
/// voxels beyond it, round the node: cube_of_node) or within half a voxel
/// of it go onto their nearest rim point, elements with no node left inside are dropped, nodes
/// that land on one spot merge and the flat corners this leaves on the rim go; then rim corners
/// of the part take the nearest rim node. In place of the thesis's split and merge of the rim's
/// polygons: the new boundary lies on the old one.
/// With `keep_strips`, elements across a strip about a voxel wide stay (extract_dual_mesh).
void trim_to_rim(const DistanceVolume& vol, const std::vector<glm::ivec3>& cube_of_node, QuadMesh& mesh, DualMeshResult& out,
                 std::vector<char>& corner_used, bool keep_strips = false);

}  // namespace tessera::fe
