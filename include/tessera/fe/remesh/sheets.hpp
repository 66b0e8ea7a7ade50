#pragma once
// A part with T-joints (a bracket standing on a wall: edges of three or more elements) is no one
// sheet a signed distance can describe: the wall's two sides differ in sign, and the bracket's
// sheet runs into the wall. It is split into sheets that are each a surface with a rim, remeshed
// one by one with the T-joint lines kept as feature lines, and the new sheets are joined again
// along those lines (stitch_sheets). docs/remesh.md, "T-joints".
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/fe/model/model.hpp"
#include "tessera/fe/remesh/distance_volume.hpp"
#include "tessera/fe/remesh/dual_mesh.hpp"

namespace tessera::fe {

struct SheetSplit {
  std::vector<std::vector<std::int32_t>> sheets;        // shells of each sheet (one sheet: no T-joints)
  std::vector<std::array<glm::dvec3, 2>> t_joint_lines;  // the edges of three or more elements, as segments (and fold cuts: split_at_folds)
  int folds = 0;  // fold edges the sheets were cut at (split_at_folds)
};

/// Splits `shells` of `model` at its T-joint edges. At such an edge the elements are paired
/// where one continues the other (their directions away from the edge within 60 degrees of
/// straight on), most nearly straight first; the elements left over end at the edge. Sheets are
/// the elements connected through edges of two elements and through those pairs.
SheetSplit split_sheets(const FeModel& model, std::span<const std::int32_t> shells);

/// Cuts each sheet of `split` that folds back onto itself (a wedge: two elements at an edge whose
/// normals differ by more than `fold_angle`, the wingbox's trailing edge) into its two sides:
/// each element goes to the side of the fold it is nearer to over the sheet (element middles),
/// so the sides part where they meet half way round. A signed distance cannot tell two sides
/// closer than a voxel apart; one volume per side can. The fold and the line where the sides
/// meet join t_joint_lines, to be stitched along like T-joints. Sheets without folds stay.
SheetSplit split_at_folds(const FeModel& model, const SheetSplit& split, double fold_angle);

/// The voxel size build_distance_volume chooses for all of `shells`, so every sheet of a part
/// is remeshed at the part's size: params.voxel_size, else the median (or the shortest, at least
/// a 2048th of the extent) element edge of non-zero length.
double part_voxel_size(const FeModel& model, std::span<const std::int32_t> shells, const VolumeParams& params);

struct StitchResult {
  int merged = 0;    // nodes of one sheet merged with a node of another on a T-joint line
  int inserted = 0;  // times a node of a line went into an element edge along it (no hanging nodes)
  int dropped = 0;   // elements that collapsed in the merge
  int rim_splits = 0;  // quads with one node put in split in two by a node on their opposite edge, a rim edge
  int crossed = 0;     // elements running across another sheet's line split along it at a node of that line
};

/// Joins the sheets of `mesh` (face f belongs to sheet face_sheet[f]; sheets share no nodes)
/// along `lines`: the nodes of each sheet within a twentieth of `size` of a line merge with the
/// nearest such node of a sheet taken before (sheets running on through the line first) within
/// 0.6 `size`, one to one where they can; a node of a line left inside the edge of another
/// sheet's element along the line is put into that element (a triangle becomes a quad, a quad a
/// quad and a triangle), so the mesh is conforming.
StitchResult stitch_sheets(QuadMesh& mesh, std::span<const int> face_sheet, std::span<const std::array<glm::dvec3, 2>> lines, double size);

}  // namespace tessera::fe
