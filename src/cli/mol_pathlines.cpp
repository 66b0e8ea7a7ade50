// tessera mol pathlines TOP TRAJ --roi SPEC: solvent molecules entering a region of interest, their
// visits and unwrapped paths (thesis §3.6.2), streamed in one pass over the trajectory.
#include <chrono>
#include <thread>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "mol_frames.hpp"
#include "mol_pathlines_ranks.hpp"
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

  if (!a.csv.empty()) {
    std::ostringstream csv;
    csv << "resid,resname,first_frame,last_frame,residence_ps,path_length\n";
    for (const auto& s : r.molecules)
      for (const auto& v : s.visits)
        csv << s.resid << "," << s.resname << "," << used.file_frame(v.first_frame) << "," << used.file_frame(v.last_frame)
            << "," << double(v.frames()) * r.frame_dt_ps << "," << v.length_angstrom << "\n";
    io::write_file_atomic(a.csv, csv.str());
  }
  if (a.json) {
    nlohmann::json j = {{"topology", a.top}, {"trajectory", a.traj}, {"roi", roi.describe()}, {"persist", p.persist},
                        {"frames", r.frames}, {"frame_dt_ps", r.frame_dt_ps}, {"solvent_molecules", r.solvent_molecules},
                        {"molecule_count", r.molecule_count}, {"path_count", r.path_count}, {"entries", r.entries},
                        {"exits", r.exits}, {"mean_residence_ps", r.mean_residence_ps}, {"seconds", seconds}, {"pass_seconds", pass_seconds},
                        {"warnings", r.warnings}};
    nlohmann::json mols = nlohmann::json::array();
    for (const auto& s : r.molecules) {
      nlohmann::json visits = nlohmann::json::array();
      for (const auto& v : s.visits) visits.push_back({used.file_frame(v.first_frame), used.file_frame(v.last_frame)});
      mols.push_back({{"resid", s.resid}, {"resname", s.resname}, {"visits", visits}, {"residence_ps", s.residence_ps},
                      {"path_length_angstrom", s.path_length_angstrom}});
    }
    j["molecules"] = mols;
    if (!used.skipped.empty() || !used.damage.empty()) {
      j["skipped_frames"] = used.skipped;
      j["damage"] = used.damage;
    }
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("# %zu frames, ROI %s: %zu molecules, %zu paths, %zu entries, %zu exits, mean residence %.3f ps (%.3f s)\n",
                r.frames, roi.describe().c_str(), r.molecule_count, r.path_count, r.entries, r.exits, r.mean_residence_ps, seconds);
    std::printf("# resid resname first_frame last_frame residence_ps path_length_A\n");
    for (const auto& s : r.molecules)
      for (const auto& v : s.visits)
        std::printf("%d %s %zu %zu %.3f %.3f\n", s.resid, s.resname.c_str(), used.file_frame(v.first_frame),
                    used.file_frame(v.last_frame), double(v.frames()) * r.frame_dt_ps, v.length_angstrom);
  }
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
  cmd->callback([a, &ctx] { run_on_ranks(process_group(), ctx.exit_code, [&] { run_guarded(a->traj, [&] { run_pathlines(*a, ctx); }); }); });
}

}  // namespace tessera::cli
