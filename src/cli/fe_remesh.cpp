// tessera fe remesh DECK -o OUT [--part PID] [--size H] [--json]: quad remeshing of a part through
// a signed distance volume (thesis §2.2). The part's shells are replaced by the new quads (node
// and element ids above the maxima); everything else is written as read.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <vector>

#include <sys/resource.h>

#include "commands.hpp"
#include "fe_repair_io.hpp"
#include "param_options.hpp"
#include "tessera/core/status.hpp"
#include "tessera/fe/remesh/remesh.hpp"

namespace tessera::cli {

namespace {

struct RemeshArgs {
  DeckOptions deck;
  fe::VolumeParams volume;
  fe::RemeshParams params;
  std::int64_t part_id = 0;
  std::string new_part;  // also write the new part alone here
  std::vector<double> grid_shift;  // voxels, x y z
};

// The process's peak resident memory (the issue asks for memory to be reported, the volume is only part of it).
double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;  // KiB on Linux
}

}  // namespace

void register_fe_remesh(CLI::App& fe, CommandContext& ctx) {
  auto args = std::make_shared<RemeshArgs>();
  auto* cmd = fe.add_subcommand("remesh", "Quad remeshing of a part through a signed distance volume (thesis 2.2)");
  add_deck_options(*cmd, args->deck, true);
  cmd->add_option("--part", args->part_id, "The part (PID) to remesh; default: the whole model as one part");
  add_field_options(*cmd, fe::volume_fields, args->volume);
  add_field_options(*cmd, fe::remesh_fields, args->params);
  cmd->add_option("--size", args->volume.voxel_size, "Voxel size = new element size (model units); default: from --size-from (the median element edge)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--grid-shift", args->grid_shift,
                  "Move the voxel grid by X Y Z voxels (0..1) from the part's corner, as the JSON's grid_shift says a remesh did "
                  "(with --grid-tries 1 it reproduces that remesh)")
      ->expected(3)
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--new-part", args->new_part, "Also write the new part alone here (format by extension), to inspect or compare it");
  cmd->callback([args, &ctx] {
    run_reporting_errors(args->deck, ctx.exit_code, [&] {
      const auto t0 = std::chrono::steady_clock::now();
      io::FeReadResult read = read_deck(args->deck);
      fe::FeModel& model = read.model;
      std::vector<std::int32_t> shells;
      std::int32_t part = 0;
      if (args->part_id) {
        shells = shells_of_parts(model, std::span(&args->part_id, 1), args->deck);
        part = model.shell_part(std::size_t(shells.front()));
      } else {
        for (std::size_t s = 0; s < model.shell_count(); ++s) shells.push_back(std::int32_t(s));
        if (!shells.empty()) part = model.shell_part(0);
      }
      if (args->grid_shift.size() == 3) args->volume.grid_shift = {args->grid_shift[0], args->grid_shift[1], args->grid_shift[2]};
      const fe::RemeshResult r = fe::remesh_part(model, shells, args->volume, args->params);
      throw_if_failed(r.status);
      for (const auto& w : r.warnings) std::fprintf(stderr, "%s: warning: %s\n", args->deck.input.c_str(), w.c_str());
      if (!args->new_part.empty()) {
        DeckOptions alone;
        alone.output = args->new_part;
        write_deck(fe::quad_mesh_model(r.mesh), alone);
      }
      const fe::AppliedRemesh applied = fe::apply_remesh(model, shells, part, r);
      write_deck(model, args->deck);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const int total = r.quads + r.trias;
      if (args->deck.json) {
        std::cout << nlohmann::json{{"file", args->deck.input},
                                    {"output", args->deck.output},
                                    {"removed_shells", applied.removed.size()},
                                    {"quads", r.quads},
                                    {"trias", r.trias},
                                    {"quad_share", total ? double(r.quads) / total : 0.0},
                                    {"min_angle", r.min_angle_deg},
                                    {"max_angle", r.max_angle_deg},
                                    {"max_warping", r.max_warping_deg},
                                    {"hausdorff", {r.hausdorff_to_original, r.hausdorff_from_original}},
                                    {"boundary_distance", r.boundary_distance},
                                    {"boundary_distance_at", {r.boundary_distance_at.x, r.boundary_distance_at.y, r.boundary_distance_at.z}},
                                    {"out_of_range", r.out_of_range},
                                    {"out_of_range_at_sharp_corners", r.out_of_range_at_sharp_corners},
                                    {"degenerate", r.degenerate},
                                    {"angle_histogram", r.angle_histogram},
                                    {"boundary_edges", r.boundary_edges},
                                    {"feature_edges", r.feature_edges},
                                    {"sliver_creases", r.sliver_creases},
                                    {"feature_distance", r.feature_distance},
                                    {"feature_distance_at", {r.feature_distance_at.x, r.feature_distance_at.y, r.feature_distance_at.z}},
                                    {"warnings", r.warnings},
                                    {"voxel_size", r.voxel_size},
                                    {"valid_voxels", r.valid_voxels},
                                    {"memory_mib", double(r.memory_bytes) / (1024.0 * 1024.0)},
                                    {"peak_rss_mib", peak_rss_mib()},
                                    {"rhombi_removed", r.rhombi_removed},
                                    {"triangles_paired", r.triangles_paired},
                                    {"triangles_paired_with_rim", r.triangles_paired_with_rim},
                                    {"feature_diagonals_split", r.feature_diagonals_split},
                                    {"flat_quads_split", r.flat_quads_split},
                                    {"short_edges_collapsed", r.short_edges_collapsed},
                                    {"holes_closed", r.holes_closed},
                                    {"shape_repair", {{"out_of_range_before", r.shape_repair.out_of_range_before},
                                                      {"out_of_range_after", r.shape_repair.out_of_range_after},
                                                      {"nodes_moved", r.shape_repair.nodes_moved},
                                                      {"pairs_resplit", r.shape_repair.pairs_resplit},
                                                      {"triangles_merged", r.shape_repair.triangles_merged},
                                                      {"evaluations", r.shape_repair.evaluations}}},
                                    {"feature_nodes", r.feature_nodes},
                                    {"second_line_nodes", r.second_line_nodes},
                                    {"corner_nodes", r.corner_nodes},
                                    {"boundary_nodes", r.boundary_nodes},
                                    {"rim_folds", r.rim_folds},
                                    {"rim_flat_corners", r.rim_flat_corners},
                                    {"rim_gaps_filled", r.rim_gaps_filled},
                                    {"strip_elements", r.strip_elements},
                                    {"flipped_shells", r.flipped_shells},
                                    {"sheets", r.sheets},
                                    {"t_joint_edges", r.t_joint_edges},
                                    {"duplicate_shells", r.duplicate_shells},
                                    {"fold_edges", r.fold_edges},
                                    {"notches_filled", r.notches_filled},
                                    {"slits_bridged", r.slits_bridged},
                                    {"sheets_kept", r.sheets_kept},
                                    {"strip_sheets", r.strip_sheets},
                                    {"refined_from", r.refined_from},
                                    {"refined_because", r.refined_because},
                                    {"grid_shift", {r.grid_shift.x, r.grid_shift.y, r.grid_shift.z}},
                                    {"grids_tried", r.grids_tried},
                                    {"bars_missed", r.bars_missed},
                                    {"stitched_nodes", r.stitched_nodes},
                                    {"stitch_insertions", r.stitch_insertions},
                                    {"stitch_rim_splits", r.stitch_rim_splits},
                                    {"stitch_crossings", r.stitch_crossings},
                                    {"remesh_seconds", r.seconds},
                                    {"seconds", seconds}}
                         .dump(2)
                  << "\n";
        return;
      }
      std::printf("%s: %zu shells -> %d quads, %d triangles (voxel %.4g, %zu voxels, %.1f MiB) in %.3f s\n", args->deck.input.c_str(),
                  applied.removed.size(), r.quads, r.trias, r.voxel_size, r.valid_voxels, double(r.memory_bytes) / (1024.0 * 1024.0), seconds);
      std::printf("  angles %.1f .. %.1f deg, warping up to %.1f deg; %d rhombi removed\n", r.min_angle_deg, r.max_angle_deg,
                  r.max_warping_deg, r.rhombi_removed);
      if (r.out_of_range > 0)
        std::printf("  %d element%s with an angle outside 30..150 deg, %d of them on corners of the part sharper than 30 deg\n", r.out_of_range,
                    r.out_of_range == 1 ? "" : "s", r.out_of_range_at_sharp_corners);
      std::printf("  Hausdorff %.4g (new to old) / %.4g (old to new), boundary within %.4g\n", r.hausdorff_to_original,
                  r.hausdorff_from_original, r.boundary_distance);
      if (r.bars_missed.empty()) std::printf("  meets every quality bar\n");
      else {
        std::printf("  misses:");
        for (std::size_t i = 0; i < r.bars_missed.size(); ++i) std::printf("%s %s", i ? "," : "", r.bars_missed[i].c_str());
        std::printf("\n");
      }
      std::printf("  wrote %s\n", args->deck.output.c_str());
    });
  });
}

}  // namespace tessera::cli
