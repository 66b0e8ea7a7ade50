// tessera mol rmsd TOP TRAJ / tessera mol rmsf TOP TRAJ: Kabsch-fitted RMSD over time and per-atom
// RMSF, streamed frame by frame (the trajectory is never held in memory).
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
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
  mol::RmsdParams rmsd;  // the table's flags write here (param_options.hpp)
  mol::RmsfParams rmsf;
};

struct Loaded {
  mol::Molecule mol;
  std::unique_ptr<mol::TrajectoryReader> reader;
};

Loaded load(const TrajArgs& a) {
  Loaded l;
  io::StructureReadParams p;
  p.detect_bonds = false;
  p.compute_secondary = false;
  l.mol = io::read_structure(a.top, p);
  l.reader = io::open_trajectory(a.traj, l.mol.atom_count());
  if (l.reader->damage().damaged) std::fprintf(stderr, "tessera: warning: %s\n", l.reader->damage().message.c_str());
  return l;
}

std::vector<std::uint32_t> select_or_fail(const mol::Molecule& m, const std::string& text) {
  auto idx = mol::select(m, text);
  if (idx.empty()) throw Error(StatusCode::invalid_input, "selection \"" + text + "\" matches no atoms");
  return idx;
}

int finish(const Status& s) {
  if (s.ok()) return 0;
  if (s.code == StatusCode::parse_error) return 0;  // damage warning already printed; good frames used
  std::fprintf(stderr, "tessera: error: %s\n", s.message.c_str());
  return 1;
}

void run_rmsd(const TrajArgs& a, CommandContext& ctx) {
  Loaded l = load(a);
  mol::RmsdParams p = a.rmsd;
  p.selection = select_or_fail(l.mol, a.sel);
  mol::RmsdResult r = mol::rmsd_over_time(*l.reader, p, Progress::none());
  if (!r.status.ok() && r.status.code != StatusCode::parse_error) {
    ctx.exit_code = finish(r.status);
    return;
  }
  if (a.json) {
    nlohmann::json j;
    j["topology"] = a.top;
    j["trajectory"] = a.traj;
    j["selection"] = a.sel;
    j["atoms"] = r.atoms;
    j["reference_frame"] = p.reference_frame;
    j["superimposed"] = p.superimpose;
    j["frames"] = r.rmsd_angstrom.size();
    j["time_ps"] = r.time_ps;
    j["rmsd_angstrom"] = r.rmsd_angstrom;
    if (!r.status.ok()) j["warning"] = r.status.message;
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("# frame time_ps rmsd_A  (%zu atoms, reference frame %zu)\n", r.atoms, p.reference_frame);
    for (std::size_t i = 0; i < r.rmsd_angstrom.size(); ++i) std::printf("%zu %.4f %.4f\n", i, r.time_ps[i], r.rmsd_angstrom[i]);
  }
  ctx.exit_code = finish(r.status);
}

void run_rmsf(const TrajArgs& a, CommandContext& ctx) {
  Loaded l = load(a);
  mol::RmsfParams p = a.rmsf;
  p.atoms = select_or_fail(l.mol, a.sel);
  if (!a.fit.empty()) p.fit_selection = select_or_fail(l.mol, a.fit);
  if (p.fit_to_average && a.fit.empty()) throw Error(StatusCode::invalid_input, "--average needs --fit SELECTION");
  mol::RmsfResult r = mol::rmsf(*l.reader, p, Progress::none());
  if (!r.status.ok() && r.status.code != StatusCode::parse_error) {
    ctx.exit_code = finish(r.status);
    return;
  }
  const auto& m = l.mol;
  if (a.json) {
    nlohmann::json j, atoms = nlohmann::json::array();
    j["topology"] = a.top;
    j["trajectory"] = a.traj;
    j["selection"] = a.sel;
    j["fit_selection"] = a.fit;
    j["fit_to_average"] = p.fit_to_average;
    j["frames"] = r.frames;
    for (std::size_t k = 0; k < r.atoms.size(); ++k) {
      const std::uint32_t i = r.atoms[k];
      atoms.push_back({{"index", i}, {"name", m.name[i]}, {"resname", m.resname(i)}, {"resid", m.resid(i)},
                       {"rmsf_angstrom", r.rmsf_angstrom[k]}});
    }
    j["atoms"] = atoms;
    if (!r.status.ok()) j["warning"] = r.status.message;
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("# index name resname resid rmsf_A  (%zu frames%s)\n", r.frames, a.fit.empty() ? ", no fit" : "");
    for (std::size_t k = 0; k < r.atoms.size(); ++k) {
      const std::uint32_t i = r.atoms[k];
      std::printf("%u %s %s %d %.4f\n", i, m.name[i].c_str(), m.resname(i).c_str(), m.resid(i), r.rmsf_angstrom[k]);
    }
  }
  ctx.exit_code = finish(r.status);
}

void add_common(CLI::App* c, TrajArgs& a) {
  c->add_option("topology", a.top, "Structure with the atom names: .pdb .gro .psf .pqr .cif")->required();
  c->add_option("trajectory", a.traj, "Trajectory: .xtc .dcd .trr .pdb (multi-model) .gro (multi-frame)")->required();
  c->add_flag("--json", a.json, "Print JSON");
}

}  // namespace

void register_mol_trajectory(CLI::App& mol, CommandContext& ctx) {
  auto ra = std::make_shared<TrajArgs>();
  auto* rmsd = mol.add_subcommand("rmsd", "RMSD per frame after Kabsch fit to a reference frame (Å)");
  add_common(rmsd, *ra);
  rmsd->add_option("--sel", ra->sel, "Atoms fitted and measured")->default_val("backbone");
  add_field_options(*rmsd, mol::rmsd_fields, ra->rmsd);
  rmsd->callback([ra, &ctx] { run_rmsd(*ra, ctx); });

  auto fa = std::make_shared<TrajArgs>();
  auto* rmsf = mol.add_subcommand("rmsf", "RMSF per atom over the trajectory (Å), one streaming pass");
  add_common(rmsf, *fa);
  rmsf->add_option("--sel", fa->sel, "Atoms reported")->default_val("name CA");
  rmsf->add_option("--fit", fa->fit, "Fit every frame on these atoms first (e.g. backbone); default: no fit");
  add_field_options(*rmsf, mol::rmsf_fields, fa->rmsf);
  rmsf->callback([fa, &ctx] { run_rmsf(*fa, ctx); });
}

}  // namespace tessera::cli
