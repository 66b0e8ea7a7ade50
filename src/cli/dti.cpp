// tessera dti info|fit|track: diffusion tensor volumes, tensor fits from scanner data and
// deterministic fibre tracking (thesis §3.7.2). docs/dti.md.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "param_options.hpp"
#include "tessera/app/dti_loading.hpp"
#include "tessera/core/status.hpp"
#include "tessera/dti/tensor_field.hpp"
#include "tessera/dti/tensor_fit.hpp"
#include "tessera/dti/tracking.hpp"
#include "tessera/dti/tracking_fields.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/dti/dti_formats.hpp"
#include "tessera/io/dti/dwi_reader.hpp"
#include "tessera/io/dti/scalar_reader.hpp"
#include "tessera/io/dti/tensor_reader.hpp"
#include "tessera/io/dti/trk.hpp"
#include "tessera/io/dti/trx.hpp"

namespace tessera::cli {
namespace {

namespace fs = std::filesystem;

struct VolumeArgs {
  std::string file, bval, bvec, mask;
};

bool has_suffix(const std::string& s, const char* suffix) {
  const std::string x(suffix);
  return s.size() >= x.size() && s.compare(s.size() - x.size(), x.size(), x) == 0;
}

app::LoadedTensors load_tensors(const VolumeArgs& a) { return app::load_tensors(a.file, a.bval, a.bvec, a.mask); }

nlohmann::json grid_json(const dti::VolumeGrid& g) {
  nlohmann::json j;
  j["dims"] = {g.dims[0], g.dims[1], g.dims[2]};
  const Eigen::Vector3d s = g.spacing();
  j["spacing_mm"] = {s[0], s[1], s[2]};
  nlohmann::json m = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) m.push_back({g.voxel_to_world(r, 0), g.voxel_to_world(r, 1), g.voxel_to_world(r, 2), g.voxel_to_world(r, 3)});
  j["voxel_to_world"] = m;
  return j;
}

double track_length(const dti::Tracks& t, std::size_t k) {
  double len = 0;
  for (std::uint64_t p = t.offsets[k] + 1; p < t.offsets[k + 1]; ++p) len += double((t.points[p] - t.points[p - 1]).norm());
  return len;
}

nlohmann::json tracks_json(const dti::Tracks& t) {
  double total = 0;
  for (std::size_t k = 0; k < t.track_count(); ++k) total += track_length(t, k);
  nlohmann::json j;
  j["tracks"] = t.track_count();
  j["points"] = t.points.size();
  j["mean_length_mm"] = t.track_count() ? total / double(t.track_count()) : 0.0;
  return j;
}

void info_tracks(const std::string& file, bool json) {
  const dti::Tracks t = has_suffix(file, ".trx") ? io::dti::read_trx(file) : io::dti::read_trk(file);
  nlohmann::json j = tracks_json(t);
  j["file"] = file;
  j["kind"] = "tracks";
  j["grid"] = grid_json(t.grid);
  if (json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("%s: %zu tracks, %zu points, mean length %.2f mm\n", file.c_str(), t.track_count(), t.points.size(),
              j["mean_length_mm"].get<double>());
}

void run_info(const VolumeArgs& a, bool json) {
  if (io::dti::is_track_file(a.file)) return info_tracks(a.file, json);
  const app::LoadedTensors lv = load_tensors(a);
  const dti::TensorVolume& v = lv.volume;
  std::size_t inside = 0;
  for (std::uint8_t m : v.mask) inside += m != 0;
  const auto [fa_lo, fa_hi] = dti::fa_range(v);
  const dti::ScalarVolume md = dti::md_volume(v);
  double md_lo = INFINITY, md_hi = -INFINITY;
  for (std::size_t i = 0; i < md.values.size(); ++i)
    if (v.mask[i]) md_lo = std::min(md_lo, double(md.values[i])), md_hi = std::max(md_hi, double(md.values[i]));
  if (!inside) md_lo = md_hi = 0;
  nlohmann::json j;
  j["file"] = a.file;
  j["kind"] = lv.fitted ? "dwi" : "tensors";
  j["grid"] = grid_json(v.grid);
  j["dims"] = j["grid"]["dims"];
  j["spacing_mm"] = j["grid"]["spacing_mm"];
  j["masked_in_voxels"] = inside;
  j["rejected_voxels"] = v.rejected_voxels;
  j["fa_range"] = {fa_lo, fa_hi};
  j["md_range_mm2_per_s"] = {md_lo, md_hi};
  if (lv.fitted) {
    j["fit"] = {{"masked_in_voxels", lv.fit.masked_in_voxels}, {"fitted_voxels", lv.fit.fitted_voxels},
                {"rejected_voxels", lv.fit.rejected_voxels}, {"rejected_signal", lv.fit.rejected_signal}};
  }
  if (json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  const Eigen::Vector3d s = v.grid.spacing();
  std::printf("%s: %s %dx%dx%d voxels of %.3gx%.3gx%.3g mm, %zu inside the mask, %zu rejected; FA %.3f..%.3f\n", a.file.c_str(),
              lv.fitted ? "DWI fitted to" : "tensors", v.grid.dims[0], v.grid.dims[1], v.grid.dims[2], s[0], s[1], s[2], inside,
              v.rejected_voxels, fa_lo, fa_hi);
}

nlohmann::json stats_json(const dti::TrackingStats& s) {
  return {{"seeds_tried", s.seeds_tried},           {"seeds_outside", s.seeds_outside},
          {"accepted", s.accepted},                 {"rejected_short", s.rejected_short},
          {"dropped_max_tracks", s.dropped_max_tracks}, {"stopped_by_fa", s.stopped_by_fa},
          {"stopped_by_angle", s.stopped_by_angle}, {"stopped_by_mask", s.stopped_by_mask},
          {"stopped_by_outside", s.stopped_by_outside}, {"stopped_by_length", s.stopped_by_length},
          {"stopped_by_no_direction", s.stopped_by_no_direction}};
}

struct TrackArgs {
  VolumeArgs volume;
  std::string seeds = "fa 0.2", out, stats;
  bool json = false, dipy = false;
  dti::TrackingParams params;
};

void run_track(TrackArgs& a) {
  if (!a.out.empty() && !has_suffix(a.out, ".trk") && !has_suffix(a.out, ".trx"))
    throw Error(StatusCode::invalid_input, "-o " + a.out + ": expected a .trk or .trx file");
  if (!a.out.empty()) io::refuse_overwriting_input(a.out, std::vector<fs::path>{a.volume.file});
  const app::LoadedTensors lv = load_tensors(a.volume);
  dti::ScalarVolume mask_storage;
  const dti::SeedSpec seeds = app::parse_seed_spec(a.seeds, mask_storage);
  dti::TrackingParams p = a.params;
  if (a.dipy) {
    const dti::TrackingParams d = dti::dipy_compatible_params(p.step_mm, p.fa_threshold, p.max_angle_deg);
    p.integrator = d.integrator, p.interpolation = d.interpolation, p.direction = d.direction, p.fa_stop = d.fa_stop;
    p.keep_stopping_point = d.keep_stopping_point;
  }
  const dti::TrackingResult r = dti::track_streamlines(lv.volume, seeds, p);
  fail_unless_ok(r.status);
  if (!a.out.empty()) {
    if (has_suffix(a.out, ".trx"))
      io::dti::write_trx(a.out, r.tracks);
    else
      io::dti::write_trk(a.out, r.tracks);
  }
  nlohmann::json j = tracks_json(r.tracks);
  j["seconds"] = r.seconds;
  j["stats"] = stats_json(r.stats);
  if (lv.fitted) j["fitted_voxels"] = lv.fit.fitted_voxels;
  j["rejected_voxels"] = lv.volume.rejected_voxels;
  if (!a.stats.empty()) {
    nlohmann::json s = j;
    s["file"] = a.volume.file;
    s["seeds"] = a.seeds;
    io::write_file_atomic(a.stats, s.dump(2) + "\n");
  }
  if (a.json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("%zu tracks (%zu points, mean %.2f mm) from %zu seeds (%zu outside the volume) in %.3f s\n", r.tracks.track_count(),
              r.tracks.points.size(), j["mean_length_mm"].get<double>(), r.stats.seeds_tried, r.stats.seeds_outside, r.seconds);
  std::printf("ends: FA %zu, angle %zu, mask %zu, outside %zu, length %zu; %zu tracks shorter than %.3g mm dropped\n", r.stats.stopped_by_fa,
              r.stats.stopped_by_angle, r.stats.stopped_by_mask, r.stats.stopped_by_outside, r.stats.stopped_by_length,
              r.stats.rejected_short, p.min_length_mm);
}

void add_volume_options(CLI::App& c, VolumeArgs& a) {
  c.add_option("file", a.file, "Tensor volume (.nhdr .nrrd .nii .nii.gz), DWI (.nii[.gz] with bvals/bvecs) or tracks (.trk .trx)")
      ->required();
  c.add_option("--bval", a.bval, "b-values of a DWI (default FILE.bval)");
  c.add_option("--bvec", a.bvec, "gradient directions of a DWI (default FILE.bvec)");
  c.add_option("--mask", a.mask, "fit only inside this mask (NIfTI or NRRD, same grid)");
}

}  // namespace

void register_dti_commands(CLI::App& dti, CommandContext& ctx) {
  static VolumeArgs info_args;
  static bool info_json = false;
  auto* info = dti.add_subcommand("info", "Grid, spacing, mask and FA range of a tensor volume or DWI; counts of a track file");
  add_volume_options(*info, info_args);
  info->add_flag("--json", info_json, "JSON output");
  info->callback([&ctx] {
    run_info(info_args, info_json);
    ctx.exit_code = 0;
  });

  static std::string fit_out;
  static VolumeArgs fit_args;
  static bool fit_json = false;
  auto* fit = dti.add_subcommand("fit", "Weighted least squares tensor fit of a DWI (dipy's WLS), written as NRRD or NIfTI");
  add_volume_options(*fit, fit_args);
  fit->add_option("-o,--output", fit_out, "tensor volume to write (.nhdr .nrrd .nii .nii.gz)")->required();
  fit->add_flag("--json", fit_json, "JSON output");
  fit->callback([&ctx] {
    io::refuse_overwriting_input(fit_out, std::vector<fs::path>{fit_args.file});
    const app::LoadedTensors lv = load_tensors(fit_args);
    if (!lv.fitted) throw Error(StatusCode::invalid_input, fit_args.file + " already holds tensors; nothing to fit");
    io::dti::write_tensor_volume(fit_out, lv.volume);
    nlohmann::json j = {{"file", fit_args.file}, {"output", fit_out}, {"masked_in_voxels", lv.fit.masked_in_voxels},
                        {"fitted_voxels", lv.fit.fitted_voxels}, {"rejected_voxels", lv.fit.rejected_voxels}};
    if (fit_json)
      std::cout << j.dump(2) << "\n";
    else
      std::printf("%s: %zu voxels fitted, %zu rejected -> %s\n", fit_args.file.c_str(), lv.fit.fitted_voxels, lv.fit.rejected_voxels,
                  fit_out.c_str());
    ctx.exit_code = 0;
  });

  static TrackArgs track_args;
  auto* track = dti.add_subcommand("track", "Deterministic fibre tracking along e1 (RK4 default), written as .trk or .trx");
  add_volume_options(*track, track_args.volume);
  track->add_option("--seeds", track_args.seeds, "sphere X Y Z R | box X0 Y0 Z0 X1 Y1 Z1 | mask FILE | fa T (world mm; default fa 0.2)");
  track->add_option("-o,--output", track_args.out, "tracks to write (.trk TrackVis or .trx)");
  track->add_option("--stats", track_args.stats, "statistics JSON: seeds tried, accepted, ends by FA / angle / mask / length");
  track->add_flag("--dipy", track_args.dipy, "dipy 1.6 LocalTracking conventions (Euler, EuDX direction vote, FA map stop)");
  track->add_flag("--json", track_args.json, "JSON output: tracks, points, mean_length_mm, seconds, stats");
  add_field_options(*track, dti::tracking_fields, track_args.params);
  track->callback([&ctx] {
    run_track(track_args);
    ctx.exit_code = 0;
  });
}

}  // namespace tessera::cli
