#pragma once
// Quad remeshing of an open FE part through a signed distance volume (thesis §2.2): the part
// voxelized (distance_volume.hpp), the quad mesh dual to its zero isosurface (dual_mesh.hpp) with
// feature lines and the boundary put back, rhombic quads removed by collapsing their short
// diagonal (§2.2.4, quad_adjust.hpp), then the spring-mass relaxation with features and boundary
// kept (fe/relax), and the elements still outside 30..150 degrees mended locally (shape_repair.hpp).
// docs/remesh.md has the choices and the figures.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "tessera/core/params.hpp"
#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/fe/model/model.hpp"
#include "tessera/fe/remesh/distance_volume.hpp"
#include "tessera/fe/remesh/dual_mesh.hpp"
#include "tessera/fe/remesh/remesh_figures.hpp"
#include "tessera/fe/remesh/shape_repair.hpp"

namespace tessera::fe {

struct RemeshParams {
  bool remove_rhombi = true;  // collapse rhombic quads (odd-degree nodes, thesis §2.2.4)
  bool pair_triangles = true; // merge neighbouring triangles (the rim trim's) into quads within 30..150 deg
  bool relax = true;          // spring-mass relaxation of the new mesh, features and boundary kept
  bool repair_shapes = true;  // then mend elements outside 30..150 deg locally (shape_repair.hpp)
  bool keep_strips = false;   // keep strips about a voxel wide (elements from rim to rim, often out of shape) instead of losing them
  bool refine_lost = true;    // without a voxel_size: where the default voxel loses strips, remesh once at half of it (kept if that covers the part)
  bool split_folds = true;     // where the part folds back onto itself (a wedge under 30 deg) and loses its tip, remesh its two sides apart
  bool refine_creases = true; // without a voxel_size: where every grid misses a crease, remesh once at half the voxel (kept if it misses fewer bars)
  bool refine_quads = true;   // the same where every grid leaves the quads under 98% (features a few voxels apart on a small part)
  int grid_tries = 8;         // where a bar is missed, remesh on grids moved by half a voxel (up to this many grids in all); the one missing fewest kept
};

inline const FieldTable<RemeshParams> remesh_fields{"remesh", "Quad remeshing through a distance volume (thesis §2.2)", {
    field<&RemeshParams::remove_rhombi>("remove_rhombi", "", "collapse rhombic quads between odd-degree nodes (thesis §2.2.4)"),
    field<&RemeshParams::pair_triangles>("pair_triangles", "", "merge neighbouring triangles into quads whose angles lie within 30..150 deg"),
    field<&RemeshParams::relax>("relax", "", "spring-mass relaxation of the new mesh, features and boundary kept"),
    field<&RemeshParams::repair_shapes>("repair_shapes", "", "then mend elements outside 30..150 deg: node moves on the part, pairs split anew"),
    field<&RemeshParams::keep_strips>("keep_strips", "",
                                      "keep strips about a voxel wide (one row of elements from rim to rim, often out of shape) instead of losing them"),
    field<&RemeshParams::refine_lost>("refine_lost", "",
                                      "without a voxel_size: where the default voxel loses strips (the original over a voxel from the new mesh), "
                                      "remesh once at half that voxel and keep it if it covers the part"),
    field<&RemeshParams::split_folds>("split_folds", "",
                                      "where the part folds back onto itself (elements meeting at a wedge under 30 deg, a trailing edge) and "
                                      "the remesh loses the wedge's tip, remesh the fold's two sides as sheets of their own and join them "
                                      "(kept if it misses fewer bars)"),
    field<&RemeshParams::refine_creases>("refine_creases", "",
                                         "without a voxel_size: where every grid tried misses a crease (two creases, or a crease and the rim, "
                                         "closer than a voxel), remesh once at half the voxel and keep it if it misses fewer bars (parts of up "
                                         "to about 2,500 elements)"),
    field<&RemeshParams::refine_quads>("refine_quads", "",
                                       "without a voxel_size: where every grid tried leaves the quads under 98% (creases and rims a few "
                                       "voxels apart, which split quads into triangles), remesh once at half the voxel and keep it if it "
                                       "misses fewer bars (parts of up to about 2,500 elements)"),
    field<&RemeshParams::grid_tries>("grid_tries", range(1, 8), "",
                                     "where the remesh misses a quality bar, remesh on voxel grids moved by half a voxel (up to this many "
                                     "grids in all, fewer on large parts) and keep the one that misses fewest; 1: the grid at the part's corner only"),
}};

// The figures (remesh_figures.hpp) of the new part against the original, and how it was made.
struct RemeshResult : RemeshFigures {
  QuadMesh mesh;  // the new part (global positions)
  double voxel_size = 0;
  double refined_from = 0;  // the default voxel, where refine_lost, refine_creases or refine_quads halved it (0: not refined)
  std::string refined_because;  // "strips lost" (refine_lost), "a crease missed" (refine_creases) or "quads under the bar" (refine_quads); empty: not refined
  glm::dvec3 grid_shift{0.0};  // voxels: how far the kept grid was moved (grid_tries)
  int grids_tried = 1;         // grids remeshed on (grid_tries)
  std::vector<std::string> bars_missed;  // the quality bars the kept remesh misses (remesh_figures.hpp)
  std::size_t valid_voxels = 0, memory_bytes = 0;
  int rhombi_removed = 0;
  int triangles_paired = 0;  // quads made of two triangles
  int triangles_paired_with_rim = 0;  // triangles made quads by splitting the strip between them and the rim (quad_adjust.hpp)
  int slits_bridged = 0;   // slits where the new mesh was cut open through a neck of the part, bridged by a quad (quad_adjust.hpp)
  int notches_filled = 0;  // notches where sheets meet the rim, filled by a triangle (quad_adjust.hpp)
  int holes_closed = 0;  // loops of a few nodes inside the part, away from its rim, closed (quad_adjust.hpp)
  int short_edges_collapsed = 0;  // edges under a tenth of a voxel (two nodes on one corner) collapsed after the repair
  int flat_quads_split = 0;  // quads left with a corner over 165 degrees, split into two triangles at the end
  int feature_diagonals_split = 0;  // quads folded along a feature line on their diagonal, split in two (quad_adjust.hpp)
  ShapeRepairResult shape_repair;  // of the elements still out of range after the relaxation
  int feature_nodes = 0, corner_nodes = 0, boundary_nodes = 0;
  int second_line_nodes = 0;  // feature nodes beside a cube two lines cross (dual_mesh.hpp)
  int rim_folds = 0, rim_flat_corners = 0, rim_gaps_filled = 0;  // of the rim trim (DualMeshResult)
  int strip_elements = 0;  // elements kept across strips about a voxel wide (keep_strips)
  int flipped_shells = 0;  // of the original part, to orient it for the sign
  int sheets = 1;          // the part split at its T-joints (sheets.hpp), each remeshed alone
  int t_joint_edges = 0;   // edges of three or more elements of the original part
  int fold_edges = 0;        // edges where the part folds back onto itself, its sides remeshed apart (split_folds)
  int duplicate_shells = 0;  // elements of the part with the nodes of an earlier one, left out (one surface)
  int sheets_kept = 0;     // sheets too small or thin for the voxel, kept as they were
  int strip_sheets = 0;    // sheets (or the part) only about a voxel wide, remeshed as strips (keep_strips) rather than lost
  int stitched_nodes = 0, stitch_insertions = 0, stitch_rim_splits = 0, stitch_crossings = 0;  // of joining the sheets (StitchResult)
  double seconds = 0;
  std::vector<std::string> warnings;  // what the user should know of the result (parts of the original left uncovered, ...)
  Status status;
};

/// Remeshes `shells` of `model` (one part, or any set; empty: every shell). The model is only read.
/// Without a voxel_size, a remesh that leaves part of the original over a voxel away (strips lost)
/// is done once more at half the voxel and that one returned if it covers the part (refine_lost).
/// A remesh that misses a quality bar (RemeshBars) is done again on grids moved by half a voxel,
/// and the one missing fewest bars returned, the first on ties (grid_tries). Where every grid
/// misses a crease, or leaves the quads under their bar, the default voxel is halved once more
/// (refine_creases, refine_quads).
RemeshResult remesh_part(const FeModel& model, std::span<const std::int32_t> shells, const VolumeParams& volume = {},
                         const RemeshParams& params = {}, Progress& progress = Progress::none());

/// A face mesh as a one-part model (part 1, ids from 1), to relax, write or view it alone.
FeModel quad_mesh_model(const QuadMesh& mesh);

struct AppliedRemesh {
  std::vector<std::int32_t> removed;  // the old shells (indices before the change)
  std::vector<std::int32_t> shells;   // the new shells
  std::vector<std::int32_t> nodes;    // the new nodes
};

/// Replaces `shells` by the remeshed part in `part` (new node and element ids above the maxima).
AppliedRemesh apply_remesh(FeModel& model, std::span<const std::int32_t> shells, std::int32_t part, const RemeshResult& result);

}  // namespace tessera::fe
