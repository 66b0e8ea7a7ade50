#pragma once
// The last step of the remesh: elements still outside the angle limits after the relaxation (the
// spring-mass model evens edge lengths, it does not aim at angles) are mended locally. The nodes
// of such an element and of its neighbours move, one at a time, to where the worst element at
// the node is best: a free node on the original part, a boundary node along the part's boundary,
// a crease node along the crease, corners fixed; a move that turns an element over or warps it
// further is not taken. Where moving nodes is not enough, the element and a neighbour are split
// anew (the polygon of the two, along another diagonal: two triangles, a triangle and a quad, or
// two quads, never more triangles than before). Elements within the limits stay as they are.
// Last, two triangles side by side or up to two quads apart become quads (their polygon split
// anew) where the node moves can bring those within the limits: the pairing before the repair
// refuses quads out of the limits as they lie (a corner near 180 deg at a curved rim).
#include <cstdint>
#include <span>

#include "tessera/fe/model/model.hpp"
#include "tessera/fe/remesh/dual_mesh.hpp"

namespace tessera::fe {

struct ShapeRepairParams {
  double min_angle = 30;    // element corner angles below are mended, deg
  double max_angle = 150;   // and above, deg
  double max_warping = 15;  // a move may warp an element up to this, or as far as it was, deg
  double feature_angle = 30;  // creases of the mesh (element normals differing more) slide along the part's, deg
  double rim_reach = 0.4;   // a boundary edge whose middle lies farther from the part's boundary gets a node there [element sizes]
  int rounds = 4;           // of node moves then splits
  bool merge_triangles = true;  // then, where none is out of the limits, triangle pairs made quads with node moves (shape_mender_merge.cpp)
};

struct ShapeRepairResult {
  int out_of_range_before = 0, out_of_range_after = 0;  // elements outside the angle limits
  int nodes_moved = 0;
  int pairs_resplit = 0;  // element pairs split anew
  int triangles_merged = 0;  // triangle pairs made quads once the nodes round them moved
  int rim_nodes_added = 0;  // on boundary edges cutting across the part's boundary
  int overhangs_removed = 0;  // boundary elements lying off the part
  int coincident_merged = 0;  // corners of one element at one spot, made one node first
  std::size_t evaluations = 0;  // element shapes measured: the work done, which grows with the elements out of range
};

/// Mends the elements of `mesh` outside the angle limits, against `shells` of `model` (the part
/// it remeshes; empty: every shell); `size` is the element size (the voxel), the scale of the moves.
ShapeRepairResult repair_shapes(QuadMesh& mesh, const FeModel& model, std::span<const std::int32_t> shells, double size,
                                const ShapeRepairParams& params = {});

}  // namespace tessera::fe
