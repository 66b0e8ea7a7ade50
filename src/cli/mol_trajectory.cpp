// tessera mol rmsd TOP TRAJ / tessera mol rmsf TOP TRAJ: Kabsch-fitted RMSD over time and per-atom
// RMSF, streamed frame by frame (the trajectory is never held in memory).
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "mol_frames.hpp"
#include "param_options.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/mol/structure.hpp"
#include "tessera/io/traj/open_trajectory.hpp"
#include "tessera/mol/analysis/rmsd.hpp"
#include "tessera/mol/analysis/rmsf.hpp"
#include "tessera/mol/selection/selection.hpp"

namespace tessera::cli {
namespace {

struct TrajArgs {
  std::string top, traj, sel, fit;
  bool json = false;
  bool skip_bad_frames = false, drop_nonfinite = false;
  mol::RmsdParams rmsd;  // the table's flags write here (param_options.hpp)
  mol::RmsfParams rmsf;
};

// A file frame number as an index among the frames kept (the first kept frame at or after it).
std::size_t kept_index(const UsedFrames& used, std::size_t file_frame) {
  if (used.file_frames.empty()) return file_frame;
  return std::size_t(std::lower_bound(used.file_frames.begin(), used.file_frames.end(), file_frame) -
                     used.file_frames.begin());
}

struct Loaded {
  mol::Molecule mol;
  std::unique_ptr<mol::TrajectoryReader> reader;
};

Loaded load(const TrajArgs& a) {
  Loaded l;
  io::StructureReadParams p;
  p.detect_bonds = false;
  p.compute_secondary = false;
  l.mol = read_topology(a.top, p, a.drop_nonfinite);
  l.reader = io::open_trajectory(a.traj, l.mol.atom_count());
  return l;
}

std::vector<std::uint32_t> select_or_fail(const mol::Molecule& m, const std::string& text) {
  auto idx = mol::select(m, text);
  if (idx.empty()) throw Error(StatusCode::invalid_input, "selection \"" + text + "\" matches no atoms");
  return idx;
}

// Nothing is printed unless the whole analysis succeeded: an error leaves stdout empty.
void put_frames(nlohmann::json& j, const UsedFrames& used) {
  if (used.skipped.empty() && used.damage.empty()) return;
  j["skipped_frames"] = used.skipped;
  j["damage"] = used.damage;
  j["file_frames"] = used.file_frames;
}

nlohmann::json inputs_json(const TrajArgs& a) { return {{"topology", a.top}, {"trajectory", a.traj}, {"selection", a.sel}}; }

void run_rmsd(const TrajArgs& a, CommandContext& ctx) {
  Loaded l = load(a);
  mol::RmsdParams p = a.rmsd;
  p.selection = select_or_fail(l.mol, a.sel);
  UsedFrames used;
  mol::RmsdResult r = analyse_frames(l.reader, a.skip_bad_frames, a.rmsd.reference_frame, used,
                                     [&](mol::TrajectoryReader& t, std::size_t ref) {
    p.reference_frame = ref;
    return mol::rmsd_over_time(t, p, Progress::none());
  });
  fail_unless_ok(r.status);
  if (a.json) {
    nlohmann::json j = inputs_json(a);
    j["atoms"] = r.atom_count;
    j["reference_frame"] = a.rmsd.reference_frame;
    j["superimposed"] = p.superimpose;
    j["frames"] = r.rmsd_angstrom.size();
    j["time_ps"] = r.time_ps;
    j["rmsd_angstrom"] = r.rmsd_angstrom;
    put_frames(j, used);
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("# frame time_ps rmsd_A  (%zu atoms, reference frame %zu)\n", r.atom_count, a.rmsd.reference_frame);
    for (std::size_t i = 0; i < r.rmsd_angstrom.size(); ++i)
      std::printf("%zu %.4f %.4f\n", used.file_frame(i), r.time_ps[i], r.rmsd_angstrom[i]);
  }
  ctx.exit_code = 0;
}

void run_rmsf(const TrajArgs& a, CommandContext& ctx) {
  if (a.rmsf.fit_to_average && a.fit.empty()) throw Error(StatusCode::invalid_input, "--average needs --fit SELECTION");
  Loaded l = load(a);
  mol::RmsfParams p = a.rmsf;
  p.atoms = select_or_fail(l.mol, a.sel);
  if (!a.fit.empty()) p.fit_selection = select_or_fail(l.mol, a.fit);
  if (p.fit_to_average && a.fit.empty()) throw Error(StatusCode::invalid_input, "--average needs --fit SELECTION");
  UsedFrames used;
  mol::RmsfResult r = analyse_frames(l.reader, a.skip_bad_frames, a.rmsf.reference_frame, used,
                                     [&](mol::TrajectoryReader& t, std::size_t ref) {
    p.reference_frame = ref;
    // first_frame / last_frame are file frame numbers; count them among the frames kept.
    p.first_frame = kept_index(used, a.rmsf.first_frame);
    p.last_frame = a.rmsf.last_frame == 0 ? 0 : kept_index(used, a.rmsf.last_frame);
    if (a.rmsf.last_frame != 0 && p.last_frame == 0)
      throw Error(StatusCode::invalid_input, "no readable frame before last_frame " + std::to_string(a.rmsf.last_frame));
    return mol::rmsf(t, p, Progress::none());
  });
  fail_unless_ok(r.status);
  if (r.rmsf_angstrom.size() != r.atoms.size())
    throw Error(StatusCode::internal, "RMSF returned " + std::to_string(r.rmsf_angstrom.size()) + " values for " +
                                          std::to_string(r.atoms.size()) + " atoms");
  const auto& m = l.mol;
  if (a.json) {
    nlohmann::json j = inputs_json(a), atoms = nlohmann::json::array();
    j["fit_selection"] = a.fit;
    j["fit_to_average"] = p.fit_to_average;
    j["frames"] = r.frame_count;
    for (std::size_t k = 0; k < r.atoms.size(); ++k) {
      const std::uint32_t i = r.atoms[k];
      atoms.push_back({{"index", i}, {"name", m.name[i]}, {"resname", m.resname(i)}, {"resid", m.resid(i)},
                       {"rmsf_angstrom", r.rmsf_angstrom[k]}});
    }
    j["atoms"] = atoms;
    put_frames(j, used);
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("# index name resname resid rmsf_A  (%zu frames%s)\n", r.frame_count, a.fit.empty() ? ", no fit" : "");
    for (std::size_t k = 0; k < r.atoms.size(); ++k) {
      const std::uint32_t i = r.atoms[k];
      std::printf("%u %s %s %d %.4f\n", i, m.name[i].c_str(), m.resname(i).c_str(), m.resid(i), r.rmsf_angstrom[k]);
    }
  }
  ctx.exit_code = 0;
}

void add_common(CLI::App* c, TrajArgs& a) {
  c->add_option("topology", a.top, "Structure with the atom names: .pdb .gro .psf .pqr .cif")->required();
  c->add_option("trajectory", a.traj, "Trajectory: .xtc .dcd .trr .pdb (multi-model) .gro (multi-frame)")->required();
  c->add_flag("--json", a.json, "Print JSON");
  c->add_flag("--skip-bad-frames", a.skip_bad_frames,
              "Analyse the readable frames of a damaged trajectory and say which were left out (default: error)");
  c->add_flag("--drop-nonfinite", a.drop_nonfinite,
              "Leave out topology atoms with a NaN/inf coordinate and say how many (default: error)");
}

}  // namespace

void register_mol_trajectory(CLI::App& mol, CommandContext& ctx) {
  auto ra = std::make_shared<TrajArgs>();
  auto* rmsd = mol.add_subcommand("rmsd", "RMSD per frame after Kabsch fit to a reference frame (Å)");
  add_common(rmsd, *ra);
  rmsd->add_option("--sel", ra->sel, "Atoms fitted and measured")->default_val("backbone");
  add_field_options(*rmsd, mol::rmsd_fields, ra->rmsd);
  rmsd->callback([ra, &ctx] { run_guarded(ra->traj, [&] { run_rmsd(*ra, ctx); }); });

  auto fa = std::make_shared<TrajArgs>();
  auto* rmsf = mol.add_subcommand("rmsf", "RMSF per atom over the trajectory (Å), one streaming pass");
  add_common(rmsf, *fa);
  rmsf->add_option("--sel", fa->sel, "Atoms reported")->default_val("name CA");
  rmsf->add_option("--fit", fa->fit, "Fit every frame on these atoms first (e.g. backbone); default: no fit");
  add_field_options(*rmsf, mol::rmsf_fields, fa->rmsf);
  rmsf->callback([fa, &ctx] { run_guarded(fa->traj, [&] { run_rmsf(*fa, ctx); }); });
}

}  // namespace tessera::cli
