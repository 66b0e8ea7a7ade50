#include "tessera/fe/remesh/remesh.hpp"
#include "tessera/fe/topology/topology.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <unordered_map>

#include "shape_mender.hpp"
#include "tessera/fe/quality/quality_metrics.hpp"
#include "tessera/fe/relax/relax.hpp"
#include "tessera/fe/remesh/quad_adjust.hpp"
#include "tessera/fe/remesh/sheets.hpp"

namespace tessera::fe {

FeModel quad_mesh_model(const QuadMesh& mesh) {
  FeModel m;
  const int part = m.push_part({.id = 1, .name = "remesh"});
  for (std::size_t v = 0; v < mesh.nodes.size(); ++v) m.push_node(std::int64_t(v + 1), mesh.nodes[v]);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    m.push_shell(std::int64_t(f + 1), part, mesh.faces[f], mesh.faces[f][3] < 0 ? "CTRIA3" : "CQUAD4");
  m.finish_read(nullptr);
  return m;
}

namespace {

constexpr double kShortEdge = 0.1;  // voxels: an element edge shorter than this is collapsed
constexpr int kRimTrials = 64;      // triangles tried for pairing with the rim, per remesh
constexpr std::size_t kRimWork = 60000;   // elements copied and repaired over those tries
constexpr double kFoldAngle = 150;  // deg: elements whose normals differ more fold back onto each other (a wedge under 30 deg)
constexpr int kHoleNodes = 8;       // boundary loops of up to this many nodes inside the part are holes to close
// The grids of grid_tries: the unmoved one first, then every other corner of a half-voxel cube.
constexpr std::array<glm::dvec3, 8> kGridShifts{{{0, 0, 0}, {0.5, 0.5, 0.5}, {0.5, 0, 0}, {0, 0.5, 0}, {0, 0, 0.5}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}}};
// The work of the grid tries at most, the first remesh's included, in elements remeshed (about
// 0.1 ms each on two cores, so about a second): a try is made only while another as costly as the
// first fits.
constexpr double kGridWork = 10000;

// The work of a remesh in elements: those made, and the shape repair's element measurements,
// which cost about 1/500 of an element each and grow with the elements out of range.
double remesh_work(const RemeshResult& r) { return double(r.mesh.faces.size()) + double(r.shape_repair.evaluations) / 500; }

// `finer`, a remesh at half the voxel `from`, marked as such: why, and the warning first.
void mark_refined(RemeshResult& finer, double from, const char* because, const char* warning) {
  finer.warnings.insert(finer.warnings.begin(), warning);
  finer.refined_from = from;
  finer.refined_because = because;
}

// The warning for parts of the original the new mesh leaves uncovered, `voxels` away at most.
std::string uncovered_warning(double voxels) {
  char line[256];
  std::snprintf(line, sizeof line,
                "parts of the original lie up to %.1f voxels from the new mesh (strips narrower than about a voxel are lost): "
                "a smaller voxel size keeps them (or keep_strips, with elements out of shape)",
                voxels);
  return line;
}

// The element's angle range as (smallest, largest), degrees.
std::pair<double, double> angle_range(const QuadMesh& mesh, const std::array<std::int32_t, 4>& f) {
  const ElementQuality q = f[3] < 0 ? tria_quality({mesh.nodes[std::size_t(f[0])], mesh.nodes[std::size_t(f[1])], mesh.nodes[std::size_t(f[2])]})
                                    : quad_quality({mesh.nodes[std::size_t(f[0])], mesh.nodes[std::size_t(f[1])], mesh.nodes[std::size_t(f[2])],
                                                    mesh.nodes[std::size_t(f[3])]});
  return {q.min_angle_deg, q.max_angle_deg};
}

// Puts the nodes of `mesh` on their closest points of the part (within `reach`): the dual mesh's
// nodes are means of edge crossings and the relaxation keeps them on the dual mesh's own
// surface, off a curved part by up to half a voxel. Nodes on the rim and on feature lines lie on
// the part already. The nodes of an element the move would take out of 30..150 degrees (or
// further out, by more than a degree) stay, so the projection does not cost shape.
void project_onto_part(QuadMesh& mesh, const mend::PartGeometry& part, double reach) {
  if (!part.has_surface()) return;
  std::vector<std::pair<double, double>> before(mesh.faces.size());
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) before[f] = angle_range(mesh, mesh.faces[f]);
  const std::vector<glm::dvec3> was = mesh.nodes;
  for (glm::dvec3& p : mesh.nodes)
    if (const auto on = part.on_surface(p, reach)) p = *on;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto [lo, hi] = angle_range(mesh, mesh.faces[f]);
    const bool worse = (lo < 30 && lo < before[f].first - 1) || (hi > 150 && hi > before[f].second + 1);
    if (!worse) continue;
    for (std::int32_t v : mesh.faces[f])
      if (v >= 0) mesh.nodes[std::size_t(v)] = was[std::size_t(v)];
  }
}

// The elements of `shells` as they are, for a sheet the volume cannot resolve.
QuadMesh original_mesh(const FeModel& model, std::span<const std::int32_t> shells) {
  QuadMesh m;
  std::unordered_map<std::int32_t, std::int32_t> index;
  for (std::int32_t sh : shells) {
    auto c = model.shell_corners(std::size_t(sh));
    for (auto& v : c) {
      if (v < 0) continue;
      const auto [it, fresh] = index.emplace(v, std::int32_t(m.nodes.size()));
      if (fresh) m.nodes.push_back(model.node_position(std::size_t(v)));
      v = it->second;
    }
    m.faces.push_back(c);
  }
  return m;
}

// Degrees the worst element of `mesh` lies outside 30..150.
double worst_excess(const QuadMesh& mesh) {
  double worst = 0;
  for (const auto& f : mesh.faces) {
    const auto [lo, hi] = angle_range(mesh, f);
    worst = std::max({worst, 30 - lo, hi - 150});
  }
  return worst;
}

// The triangles left pair with the rim (quad_adjust.hpp), each tried on a copy and kept where
// the repair then leaves no more elements out of range than before, the worst no worse.
void pair_with_rim(QuadMesh& mesh, const mend::PartGeometry& part, RemeshResult& r, ShapeRepairParams sp, Progress& progress) {
  sp.merge_triangles = false;  // the repair before merged what it could; each try repairs the whole mesh again
  std::vector<glm::dvec3> tried;  // centroids: face indices change as the repair splits and drops elements
  double excess = worst_excess(mesh);
  // Each try copies and repairs the whole mesh: the elements tried add up to at most kRimWork.
  std::size_t work = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (int t : triangles_with_strip_to_rim(mesh)) {
      if (tried.size() >= std::size_t(kRimTrials) || work >= kRimWork) return;
      progress.check();
      const auto& f = mesh.faces[std::size_t(t)];
      const glm::dvec3 c = (mesh.nodes[std::size_t(f[0])] + mesh.nodes[std::size_t(f[1])] + mesh.nodes[std::size_t(f[2])]) / 3.0;
      if (std::any_of(tried.begin(), tried.end(), [&](const glm::dvec3& p) { return glm::length(p - c) < 1e-6 * r.voxel_size; })) continue;
      tried.push_back(c);
      QuadMesh trial = mesh;
      if (!pair_triangle_with_rim(trial, t)) continue;
      work += trial.faces.size();
      const ShapeRepairResult again = mend::repair_shapes(trial, part, r.voxel_size, sp);
      r.shape_repair.evaluations += again.evaluations;
      const double trial_excess = worst_excess(trial);
      if (again.out_of_range_after > r.shape_repair.out_of_range_after ||
          (again.out_of_range_after == r.shape_repair.out_of_range_after && trial_excess > excess + 1e-9))
        continue;
      excess = trial_excess;
      mesh = std::move(trial);
      ++r.triangles_paired_with_rim;
      r.shape_repair.out_of_range_after = again.out_of_range_after;
      r.shape_repair.nodes_moved += again.nodes_moved, r.shape_repair.pairs_resplit += again.pairs_resplit;
      r.shape_repair.triangles_merged += again.triangles_merged;
      changed = true;  // the faces changed: find the candidates again
      break;
    }
  }
}

// Volume, dual mesh and quad adjustment of one sheet (or the whole part) into `out`, which stays
// empty where the volume gives no surface (even as strips, where `strips_if_empty`); the counts
// go into `r`.
Status remesh_sheet(const FeModel& model, std::span<const std::int32_t> shells, std::span<const std::int32_t> feature_shells,
                    const VolumeParams& volume, const RemeshParams& params, bool strips_if_empty, Progress& progress, RemeshResult& r,
                    QuadMesh& out) {
  DistanceVolumeResult vol = build_distance_volume(model, shells, volume, progress, feature_shells);
  if (!vol.status.ok()) return vol.status;
  r.voxel_size = vol.volume.voxel_size();
  r.valid_voxels += vol.volume.valid_count();
  r.memory_bytes = std::max(r.memory_bytes, vol.volume.memory_bytes());
  r.flipped_shells += vol.flipped_shells;
  DualMeshResult dual = extract_dual_mesh(vol.volume, progress, params.keep_strips);
  if (dual.mesh.faces.empty() && !params.keep_strips && strips_if_empty) {
    // A piece that is all strip (a stringer flange one element wide) has nothing but its strips
    // to give: rim-to-rim elements beat losing it or keeping its old elements. (A bracket on a
    // T-joint line is better kept: its strip elements do not stitch into shape.)
    dual = extract_dual_mesh(vol.volume, progress, true);
    if (!dual.mesh.faces.empty()) ++r.strip_sheets;
  }
  r.feature_nodes += dual.feature_nodes, r.corner_nodes += dual.corner_nodes, r.boundary_nodes += dual.boundary_nodes;
  r.second_line_nodes += dual.second_line_nodes;
  r.rim_folds += dual.rim_folds, r.rim_flat_corners += dual.rim_flat_corners, r.rim_gaps_filled += dual.rim_gaps_filled;
  r.strip_elements += dual.strip_elements;
  if (dual.mesh.faces.empty()) return Status::success();  // `out` stays empty: thinner than or as small as a voxel
  if (params.remove_rhombi) r.rhombi_removed += remove_rhombi(dual.mesh);
  if (params.pair_triangles) r.triangles_paired += pair_triangles(dual.mesh) + pair_triangles_through_quads(dual.mesh);
  // After the pairing, which would join the two halves of a flat quad again.
  r.feature_diagonals_split += split_on_feature_diagonals(dual.mesh, vol.volume.feature_segments, 0.05 * r.voxel_size);
  out = std::move(dual.mesh);
  return Status::success();
}

// The remesh at the voxel `volume` gives, without the refinement of remesh_part.
RemeshResult remesh_at(const FeModel& model, std::span<const std::int32_t> shells_in, const VolumeParams& volume,
                       const RemeshParams& params, Progress& progress, bool split_folds = false) {
  RemeshResult r;
  r.status = capture_status([&]() -> Status {
    // A duplicate element (the nodes of another) makes T-joint lines along all its edges, which
    // the sheets would remesh as a bubble: one surface, so one of them is remeshed.
    std::vector<std::int32_t> shells = without_duplicate_shells(model, shells_in);
    const std::size_t given = shells_in.empty() ? model.shell_count() : shells_in.size();
    r.duplicate_shells = int(given - shells.size());
    if (shells.empty()) return Status::error(StatusCode::invalid_input, "remesh: the part has no shells");
    // A part with T-joints is remeshed sheet by sheet at the part's voxel size, the sheets then
    // joined along the T-joint lines (sheets.hpp).
    SheetSplit split = split_sheets(model, shells);
    r.t_joint_edges = int(split.t_joint_lines.size());
    if (split_folds) split = split_at_folds(model, split, kFoldAngle);
    r.fold_edges = split.folds;
    const bool sheets = split.sheets.size() > 1;
    VolumeParams vp = volume;
    if (sheets && !vp.voxel_size) vp.voxel_size = part_voxel_size(model, shells, volume);
    r.sheets = int(split.sheets.size());
    QuadMesh combined;
    std::vector<int> face_sheet;
    for (std::size_t s = 0; s < split.sheets.size(); ++s) {
      const std::vector<std::int32_t>& sheet = sheets ? split.sheets[s] : shells;
      QuadMesh part_mesh;
      const Status made = remesh_sheet(model, sheet, sheets ? std::span<const std::int32_t>(shells) : std::span<const std::int32_t>(), vp,
                                       params, split.t_joint_lines.empty(), progress, r, part_mesh);
      if (!made.ok()) return made;
      if (part_mesh.faces.empty()) {
        // Nothing remeshed at all is no remesh; a sheet too small or thin for the voxel among
        // others is kept as it was.
        if (++r.sheets_kept == r.sheets)
          return Status::error(StatusCode::invalid_input, "remesh: the volume gives no surface (a part thinner than or as small as a voxel of " +
                                                              std::to_string(r.voxel_size) + "?)");
        part_mesh = original_mesh(model, sheet);
      }
      const auto base = std::int32_t(combined.nodes.size());
      combined.nodes.insert(combined.nodes.end(), part_mesh.nodes.begin(), part_mesh.nodes.end());
      for (auto f : part_mesh.faces) {
        for (auto& v : f)
          if (v >= 0) v += base;
        combined.faces.push_back(f), face_sheet.push_back(int(s));
      }
    }
    if (r.strip_sheets > 0)
      r.warnings.push_back(sheets ? std::to_string(r.strip_sheets) + " of " + std::to_string(r.sheets) +
                                        " sheets are only about a voxel wide and are remeshed as strips (one row of elements from rim to rim)"
                                  : std::string("the part is only about a voxel wide and is remeshed as a strip (one row of elements from rim to rim)"));
    if (sheets) {
      const StitchResult st = stitch_sheets(combined, face_sheet, split.t_joint_lines, r.voxel_size);
      r.stitched_nodes = st.merged, r.stitch_insertions = st.inserted, r.stitch_rim_splits = st.rim_splits, r.stitch_crossings = st.crossed;
      // A stitched node can make a sheet's quad have its diagonal on the line the other sheet's edge runs along.
      r.feature_diagonals_split += split_on_feature_diagonals(combined, split.t_joint_lines, 0.05 * r.voxel_size);
      if (r.sheets_kept > 0)
        r.warnings.push_back(std::to_string(r.sheets_kept) + " of " + std::to_string(r.sheets) +
                             " sheets between T-joints are too small or thin for the voxel and are kept as they were");
    }
    QuadMesh& mesh = combined;
    ShapeRepairParams sp;
    sp.feature_angle = volume.feature_angle;
    const mend::PartGeometry part(model, shells, sp.feature_angle, volume.sliver_width * r.voxel_size);  // the surface, boundary and creases the nodes go onto
    // A loop of a few nodes away from the part's rim is a hole of the new mesh (the trim can cut
    // a cube's pieces apart where lines meet at a box corner); a hole of the part has its rim
    // along the loop, within half a voxel. Closed before the relaxation evens the elements out.
    r.holes_closed = close_small_holes(mesh, kHoleNodes, [&](std::span<const glm::dvec3> loop) {
      glm::dvec3 c(0.0);
      for (const glm::dvec3& p : loop) c += p / double(loop.size());
      for (const glm::dvec3& p : loop)
        if (part.rim().distance(p) < 0.5 * r.voxel_size) return false;
      return part.rim().distance(c) > r.voxel_size;
    });
    // Where sheets are joined at the part's rim, one sheet's corner can be cut off: a boundary node
    // on the joint over half a voxel inside, between two on the rim. A triangle fills the notch.
    if (sheets)
      r.notches_filled = fill_rim_notches(mesh, [&](const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
        const double h = r.voxel_size;
        return part.rim().distance(b) > 0.5 * h && part.rim().distance(a) < 0.5 * h && part.rim().distance(c) < 0.5 * h &&
               glm::length(a - c) < 1.5 * h;
      });
    // A neck of the part narrower than about a voxel (between a hole and the rim) has no room for
    // a row of cubes, and the trim cuts the new mesh open across it: a quad bridges the slit where
    // the part lies in its middle, away from the part's rim, and it closes the rim there.
    r.slits_bridged = bridge_rim_slits(mesh, 1.25 * r.voxel_size, [&](const glm::dvec3& b, const glm::dvec3& a, const glm::dvec3& d, const glm::dvec3& c) {
      const double h = r.voxel_size;
      const glm::dvec3 mid = 0.25 * (a + b + c + d);
      if (!part.on_surface(mid, 0.1 * h) || part.rim().distance(mid) < 0.3 * h) return false;
      if (part.rim().distance(0.5 * (a + d)) > 0.25 * h || part.rim().distance(0.5 * (b + c)) > 0.25 * h) return false;
      const ElementQuality q = quad_quality({b, a, d, c});
      return q.min_angle_deg >= 30 && q.max_angle_deg <= 150;
    });
    if (params.relax) {
      const FeModel fresh = quad_mesh_model(mesh);
      RelaxParams rp;
      rp.crease_angle = volume.feature_angle;
      const RelaxResult relaxed = relax(fresh, rp, progress);
      if (relaxed.status.code == StatusCode::cancelled) return relaxed.status;
      for (std::size_t i = 0; i < relaxed.nodes.size(); ++i) mesh.nodes[std::size_t(relaxed.nodes[i])] = relaxed.positions[i];
    }
    project_onto_part(mesh, part, 2 * r.voxel_size);
    if (params.repair_shapes) {
      r.shape_repair = mend::repair_shapes(mesh, part, r.voxel_size, sp);
      // A quad left with a straight corner (three corners in a row along a line the nodes keep
      // to) is two triangles from that corner, which the second round can mend by moving their
      // third node; the moves and splits also leave triangles that now pair into quads.
      // An edge of almost no length (two nodes snapped onto one corner) makes a quad a triangle.
      r.short_edges_collapsed = collapse_short_edges(mesh, kShortEdge * r.voxel_size);
      r.flat_quads_split = split_flat_quads(mesh, 165.0, 5.0);
      const int paired = params.pair_triangles ? pair_triangles(mesh) + pair_triangles_through_quads(mesh, 10) : 0;
      if (paired > 0 || r.flat_quads_split > 0 || r.short_edges_collapsed > 0) {
        r.triangles_paired += paired;
        const ShapeRepairResult again = mend::repair_shapes(mesh, part, r.voxel_size, sp);
        r.shape_repair.evaluations += again.evaluations;
        r.shape_repair.out_of_range_after = again.out_of_range_after;
        r.shape_repair.nodes_moved += again.nodes_moved, r.shape_repair.pairs_resplit += again.pairs_resplit;
        r.shape_repair.triangles_merged += again.triangles_merged;
      }
      if (params.pair_triangles) pair_with_rim(mesh, part, r, sp, progress);
      r.flat_quads_split += split_flat_quads(mesh);
    }
    r.mesh = std::move(combined);
    static_cast<RemeshFigures&>(r) = measure_remesh(r.mesh, model, shells, progress, volume.feature_angle, volume.sliver_width * r.voxel_size);
    // Strips narrower than about a voxel have no room for a row of quads between their rims and
    // are trimmed away: say so rather than leave it to the Hausdorff figure.
    if (r.hausdorff_from_original > r.voxel_size)
      r.warnings.push_back(uncovered_warning(r.hausdorff_from_original / r.voxel_size));
    if (r.degenerate > 0)
      r.warnings.push_back(std::to_string(r.degenerate) + (r.degenerate == 1 ? " element has" : " elements have") +
                           " an angle under 5 or over 175 degrees (nearly no area, or folded), which a solver rejects; they lie where "
                           "T-joint lines or rims come closer together than about a voxel (see the quality layer)");
    if (r.duplicate_shells > 0)
      r.warnings.push_back(std::to_string(r.duplicate_shells) + (r.duplicate_shells == 1 ? " element has" : " elements have") +
                           " the nodes of another element of the part (a duplicate): remeshed as the one surface they share");
    return Status::success();
  });
  return r;
}

// remesh_at, and once more at half the voxel where that loses strips (refine_lost).
RemeshResult remesh_refined(const FeModel& model, std::span<const std::int32_t> shells, const VolumeParams& volume,
                            const RemeshParams& params, Progress& progress) {
  RemeshResult r = remesh_at(model, shells, volume, params, progress);
  // A wedge narrower than a voxel (a trailing edge) is one zero set for the volume, and its tip is
  // lost; its two sides remeshed apart keep it. Only where the part folds and loses something.
  bool folds = false;
  if (params.split_folds && r.status.ok() && r.hausdorff_from_original > r.voxel_size &&
      split_at_folds(model, split_sheets(model, without_duplicate_shells(model, shells)), kFoldAngle).folds > 0) {  // empty: all
    progress.set_stage("remesh the sides of a fold apart: its tip lost");
    RemeshResult apart = remesh_at(model, shells, volume, params, progress, true);
    if (apart.status.code == StatusCode::cancelled) return apart;
    if (apart.status.ok() && bars_missed(apart, apart.voxel_size).size() < bars_missed(r, r.voxel_size).size()) {
      char line[320];
      std::snprintf(line, sizeof line,
                    "the part folds back onto itself at %d edges (a wedge under %.0f deg, closer than a voxel near its tip, which "
                    "the volume loses): its two sides were remeshed apart and joined along the fold (old->new %.2f -> %.2f voxel)",
                    apart.fold_edges, 180 - kFoldAngle, r.hausdorff_from_original / r.voxel_size,
                    apart.hausdorff_from_original / apart.voxel_size);
      apart.warnings.insert(apart.warnings.begin(), line);
      r = std::move(apart);
      folds = true;
    }
  }
  // The median edge's voxel loses strips and tabs about a voxel wide, which the thesis avoids by
  // the shortest edge (often far finer): half the voxel, once, gives them a row of elements. Kept
  // only where it then covers the whole part; a voxel the user chose is never changed.
  if (params.refine_lost && !volume.voxel_size && r.status.ok() && r.hausdorff_from_original > r.voxel_size) {
    VolumeParams finer = volume;
    finer.voxel_size = r.voxel_size / 2;
    progress.set_stage("remesh at half the voxel: strips lost");
    RemeshResult again = remesh_at(model, shells, finer, params, progress, folds);
    if (again.status.code == StatusCode::cancelled) {
      r = std::move(again);
    } else if (again.status.ok() && again.hausdorff_from_original <= again.voxel_size) {
      char line[320];
      std::snprintf(line, sizeof line,
                    "at the median edge's voxel %.4g the new mesh lost strips (parts of the original up to %.1f voxels away): "
                    "remeshed at half that voxel, %.4g, which covers the part (a voxel_size given is kept as it is)",
                    r.voxel_size, r.hausdorff_from_original / r.voxel_size, again.voxel_size);
      mark_refined(again, r.voxel_size, "strips lost", line);
      r = std::move(again);
    }
  }
  return r;
}

}  // namespace

RemeshResult remesh_part(const FeModel& model, std::span<const std::int32_t> shells, const VolumeParams& volume,
                         const RemeshParams& params, Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  RemeshResult best = remesh_refined(model, shells, volume, params, progress);
  best.grid_shift = volume.grid_shift;
  if (best.status.ok()) best.bars_missed = bars_missed(best, best.voxel_size);
  // Where the grid's voxels fall against the part's rim and creases decides which cubes the
  // zero set cuts near them, so a grid moved by half a voxel often meets a bar the first missed
  // (a triangle fewer, a crease a voxel row nearer). Same voxel, same element size.
  const double first = remesh_work(best);
  double work = first;
  for (int t = 1; t < std::min(params.grid_tries, int(kGridShifts.size())) && best.status.ok() && !best.bars_missed.empty() &&
                  work + first <= kGridWork;
       ++t) {
    VolumeParams moved = volume;
    moved.grid_shift = kGridShifts[std::size_t(t)];
    progress.set_stage("remesh on a grid moved by half a voxel: quality bars missed");
    RemeshResult r = remesh_refined(model, shells, moved, params, progress);
    if (r.status.code == StatusCode::cancelled) return r;
    ++best.grids_tried;
    if (!r.status.ok()) continue;
    work += remesh_work(r);
    r.bars_missed = bars_missed(r, r.voxel_size);
    if (r.bars_missed.size() >= best.bars_missed.size()) continue;
    r.grid_shift = moved.grid_shift, r.grids_tried = best.grids_tried;
    best = std::move(r);
  }
  // Two creases, or a crease and the rim, closer than a voxel share one row of nodes, so one of
  // them is off on every grid; half the voxel gives each its own row, as refine_lost does for
  // strips. Creases and rims a few voxels apart (a small part's box corners and pointed fins)
  // split quads into triangles on every grid; half the voxel gives them quads between. Only a
  // part whose finer remesh (about four times the work) fits the grid budget.
  const bool crease_missed = params.refine_creases && best.feature_edges > 0 && best.feature_distance > RemeshBars{}.feature * best.voxel_size;
  const bool quads_missed = params.refine_quads && double(best.quads) < RemeshBars{}.quad_share * double(best.quads + best.trias);
  if ((crease_missed || quads_missed) && !volume.voxel_size && best.status.ok() && best.refined_from == 0 && 4 * first <= kGridWork) {
    VolumeParams finer = volume;
    finer.voxel_size = best.voxel_size / 2;
    progress.set_stage(crease_missed ? "remesh at half the voxel: a crease missed" : "remesh at half the voxel: quads under the bar");
    RemeshResult r = remesh_at(model, shells, finer, params, progress, best.fold_edges > 0);
    if (r.status.code == StatusCode::cancelled) return r;
    if (r.status.ok()) {
      r.bars_missed = bars_missed(r, r.voxel_size);
      if (r.bars_missed.size() < best.bars_missed.size()) {
        char line[320];
        if (crease_missed)
          std::snprintf(line, sizeof line,
                        "at the median edge's voxel %.4g a crease stays %.2f voxel from the new mesh's feature lines on every grid "
                        "tried (creases closer together, or to the rim, than a voxel): remeshed at half that voxel, %.4g (a "
                        "voxel_size given is kept as it is)",
                        best.voxel_size, best.feature_distance / best.voxel_size, r.voxel_size);
        else
          std::snprintf(line, sizeof line,
                        "at the median edge's voxel %.4g every grid tried leaves %.1f%% quads (creases and rims a few voxels apart "
                        "split quads into triangles): remeshed at half that voxel, %.4g (a voxel_size given is kept as it is)",
                        best.voxel_size, 100.0 * best.quads / std::max(1, best.quads + best.trias), r.voxel_size);
        mark_refined(r, best.voxel_size, crease_missed ? "a crease missed" : "quads under the bar", line);
        r.grid_shift = volume.grid_shift, r.grids_tried = best.grids_tried;
        best = std::move(r);
      }
    }
  }
  if (best.grids_tried > 1 && best.grid_shift != volume.grid_shift) {
    char line[200];
    std::snprintf(line, sizeof line, "the voxel grid moved by (%g, %g, %g) voxels misses fewer quality bars than the first grid (%d grids tried)",
                  best.grid_shift.x, best.grid_shift.y, best.grid_shift.z, best.grids_tried);
    best.warnings.push_back(line);
  }
  best.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return best;
}

AppliedRemesh apply_remesh(FeModel& model, std::span<const std::int32_t> shells, std::int32_t part, const RemeshResult& result) {
  AppliedRemesh out;
  out.removed.assign(shells.begin(), shells.end());
  std::vector<std::int32_t> index(result.mesh.nodes.size());
  for (std::size_t v = 0; v < index.size(); ++v) index[v] = model.add_node(result.mesh.nodes[v]), out.nodes.push_back(index[v]);
  model.remove_shells(out.removed);
  for (const auto& f : result.mesh.faces) {
    NewShell s;
    for (int k = 0; k < (f[3] < 0 ? 3 : 4); ++k) s.corners[std::size_t(k)] = index[std::size_t(f[std::size_t(k)])];
    s.part = part;
    out.shells.push_back(model.add_shell(s));
  }
  return out;
}

}  // namespace tessera::fe
