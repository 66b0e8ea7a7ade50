// tessera mol pathlines TOP TRAJ --roi SPEC: solvent molecules entering a region of interest, their
// visits and unwrapped paths (thesis §3.6.2), streamed in one pass over the trajectory.
#include <chrono>
#include <thread>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "mol_frames.hpp"
#include "mol_pathlines_output.hpp"
#include "mol_pathlines_ranks.hpp"
#include "param_options.hpp"
#include "tessera/app/process_group.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/mol/structure.hpp"
#include "tessera/io/traj/open_trajectory.hpp"
#include "tessera/mol/traj/read_ahead.hpp"
#include "tessera/mol/solvent/pathlines.hpp"
#include "tessera/mol/solvent/roi.hpp"

namespace tessera::cli {
namespace {

struct PathlineArgs {
  std::string top, traj, roi, csv, solvent = "water";
  long long persist = 1, extend_frames = 0;
  double extend = 0.0;
  bool json = false, skip_bad_frames = false, drop_nonfinite = false;
  int threads = 0;  // decoding threads; 0 = all cores
  PathlineOutputOptions out;  // clustering, openings and the output files
};

void run_pathlines(const PathlineArgs& a, CommandContext& ctx) {
  if (a.persist < 1) throw Error(StatusCode::invalid_input, "--persist must be at least 1 frame (got " + std::to_string(a.persist) + ")");
  if (a.extend_frames < 0) throw Error(StatusCode::invalid_input, "--extend-frames must be ≥ 0");
  if (!(a.extend >= 0.0)) throw Error(StatusCode::invalid_input, "--extend must be ≥ 0 Å");
  const mol::Roi roi = mol::parse_roi(a.roi, [](const std::string& path) { return io::read_file(path); });  // bad specs fail before the trajectory is read
  mol::PathlineParams p;
  p.persist = std::size_t(a.persist);
  p.extend_frames = std::size_t(a.extend_frames);
  p.extend_angstrom = a.extend;
  p.solvent = a.solvent;

  const auto t0 = std::chrono::steady_clock::now();
  io::StructureReadParams sp;
  sp.detect_bonds = false;
  sp.compute_secondary = false;
  const mol::Molecule m = read_topology(a.top, sp, a.drop_nonfinite);
  // Under mpirun the ranks track frame blocks on readers of their own; rank 0 stitches and writes (docs/pathlines_mpi.md).
  ProcessGroup* ranks = process_group();
  const bool on_ranks = ranks && ranks->size() > 1;
  std::unique_ptr<mol::TrajectoryReader> reader = on_ranks ? nullptr : io::open_trajectory(a.traj, m.atom_count());
  // Decoding is most of the pass: readers of their own decode ahead on every core (an intact
  // file only; a damaged one goes through analyse_frames' frame check on one reader).
  const unsigned threads = a.threads > 0 ? unsigned(a.threads) : std::max(1u, std::thread::hardware_concurrency());
  if (!on_ranks && threads > 1 && !reader->damage().damaged && reader->frame_count() > 1) {
    std::vector<std::unique_ptr<mol::TrajectoryReader>> readers;
    readers.push_back(std::move(reader));
    for (unsigned k = 1; k < threads; ++k) readers.push_back(io::open_trajectory(a.traj, m.atom_count()));
    reader = std::make_unique<mol::ReadAheadReader>(std::move(readers), 4 * threads);
  }
  UsedFrames used;
  const auto t_pass = std::chrono::steady_clock::now();
  mol::PathlineResult r = on_ranks ? pathlines_on_ranks(*ranks, m, a.traj, roi, p, a.threads, a.skip_bad_frames)
                                    : analyse_frames(reader, a.skip_bad_frames, 0, used, [&](mol::TrajectoryReader& t, std::size_t) {
    return mol::extract_pathlines(m, t, roi, p, Progress::none());
  });
  if (on_ranks && ranks->rank() != 0) return;
  if (!r.status.ok()) throw Error(r.status.code, r.status.message);
  const auto t1 = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(t1 - t0).count();  // topology + trajectory
  const double pass_seconds = std::chrono::duration<double>(t1 - t_pass).count();  // the streaming pass
  for (const std::string& w : r.warnings) std::fprintf(stderr, "tessera: warning: %s\n", w.c_str());

  PathlineOutputOptions out = a.out;
  out.top = a.top;
  out.traj = a.traj;
  out.roi = roi.describe();
  out.persist = p.persist;
  out.csv = a.csv;
  out.json = a.json;
  out.seconds = seconds;
  out.pass_seconds = pass_seconds;
  write_pathline_outputs(r, used, out);
  ctx.exit_code = 0;
}

}  // namespace

void register_mol_pathlines(CLI::App& mol, CommandContext& ctx) {
  auto a = std::make_shared<PathlineArgs>();
  auto* cmd = mol.add_subcommand("pathlines", "Solvent molecules entering a region of interest: visits and paths (thesis §3.6.2)");
  cmd->add_option("topology", a->top, "Structure with the atom names: .pdb .gro .psf .pqr .cif")->required();
  cmd->add_option("trajectory", a->traj, "Trajectory: .xtc .dcd .trr .pdb (multi-model) .gro (multi-frame)")->required();
  cmd->add_option("--roi", a->roi,
                  "Region: \"sphere x y z r\", \"box x0 y0 z0 x1 y1 z1\", \"cylinder x0 y0 z0 x1 y1 z1 r\", "
                  "\"points FILE r\" or a selection (Å)")->required();
  cmd->add_option("--persist", a->persist, "Keep only visits at least N frames long")->default_val(1);
  cmd->add_option("--extend", a->extend, "Extend each path before entry / after exit by this path length, Å")->default_val(0.0);
  cmd->add_option("--extend-frames", a->extend_frames, "Extend each path before entry / after exit by N frames")->default_val(0);
  cmd->add_option("--solvent", a->solvent, "Solvent atoms (one molecule per residue)")->default_val("water");
  cmd->add_option("--csv", a->csv, "Write one row per visit to this CSV file");
  cmd->add_option("--threads", a->threads, "Decoding threads (each with a reader of its own); 0 = all cores (under mpirun: shared by the ranks on a machine)")
      ->default_val(0)->check(CLI::Range(0, 64));
  cmd->add_flag("--json", a->json, "Print JSON");
  cmd->add_flag("--skip-bad-frames", a->skip_bad_frames,
                "Analyse the readable frames of a damaged trajectory and say which were left out (default: error)");
  cmd->add_flag("--drop-nonfinite", a->drop_nonfinite, "Leave out topology atoms with a NaN/inf coordinate (default: error)");
  cmd->add_flag("--cluster", a->out.run_clustering, "Cluster the paths into slow clusters and weighted edges (thesis §3.6.2; options below)");
  add_field_options(*cmd, mol::pathline_cluster_fields, a->out.cluster);
  add_field_options(*cmd, mol::pathline_opening_fields, a->out.openings);
  cmd->add_option("--paths", a->out.paths_json, "Write the paths with their positions to this JSON file");
  cmd->add_option("--pymol", a->out.pymol, "Write a PyMOL script (CGO pathlines, clusters, edges, openings): pymol -cq OUT.py");
  cmd->callback([a, cmd, &ctx] {
    // --smooth H also smooths the written paths; without it they are written as recorded.
    a->out.smooth_paths = cmd->count("--smooth-half-width") > 0;
    run_on_ranks(process_group(), ctx.exit_code, [&] { run_guarded(a->traj, [&] { run_pathlines(*a, ctx); }); });
  });
}

}  // namespace tessera::cli
