// tessera mol filter TOP [TRAJ]: the solvent filters of thesis §3.6.1 (radius, charge, distance to
// the protein's vdW surface, speed; and/or; a selection), per frame with a trajectory.
// docs/solvent_filters.md.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "mol_frames.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/mol/structure.hpp"
#include "tessera/io/traj/open_trajectory.hpp"
#include "tessera/mol/solvent/filters.hpp"

namespace tessera::cli {
namespace {

struct FilterArgs {
  std::string file, traj, sel, combine = "and", colour_by = "none";
  std::vector<double> radius, charge, speed;
  double distance = -1.0;
  bool has_distance = false;
  int threads = 0;
  bool json = false, summary = false, no_ions = false, values = false, skip_bad_frames = false;
};

mol::FilterInterval interval(const std::vector<double>& v, const char* what) {
  if (v.size() != 2) throw Error(StatusCode::invalid_input, std::string("--") + what + " takes two numbers LO HI");
  return {v[0], v[1]};
}

mol::SolventFilterParams params_of(const FilterArgs& a) {
  mol::SolventFilterParams p;
  if (!a.radius.empty()) p.radius = interval(a.radius, "radius");
  if (!a.charge.empty()) p.charge = interval(a.charge, "charge");
  if (!a.speed.empty()) p.speed = interval(a.speed, "speed");
  if (a.has_distance) p.distance = a.distance;
  p.combine = a.combine == "or" ? mol::FilterCombine::any_of : mol::FilterCombine::all_of;
  p.selection = a.sel;
  p.include_ions = !a.no_ions;
  p.max_threads = a.threads;
  const std::string c = a.colour_by;
  p.colour_by = c == "radius" ? mol::FilterCriterion::radius
              : c == "charge" ? mol::FilterCriterion::charge
              : c == "distance" ? mol::FilterCriterion::distance
              : c == "speed" ? mol::FilterCriterion::speed : mol::FilterCriterion::none;
  if (!p.radius && !p.charge && !p.speed && !p.distance && p.selection.empty())
    throw Error(StatusCode::invalid_input, "mol filter: no criterion (--radius, --charge, --distance, --speed or --sel)");
  return p;
}

nlohmann::json frame_json(const mol::Molecule& m, const mol::SolventFilterResult& r, const FilterArgs& a) {
  nlohmann::json j;
  j["molecules"] = r.molecules.size();
  j["passed"] = r.passed_count;
  nlohmann::json resids = nlohmann::json::array(), values = nlohmann::json::array();
  for (std::size_t k = 0; k < r.molecules.size(); ++k) {
    if (!r.passed[k]) continue;
    resids.push_back(m.residues[r.molecules[k]].resid);
    if (a.values && !r.value.empty()) values.push_back(std::isfinite(r.value[k]) ? nlohmann::json(r.value[k]) : nlohmann::json());
  }
  j["resids"] = resids;
  if (a.values) {
    j["value_criterion"] = mol::to_string(r.value_criterion);
    j["values"] = values;
  }
  j["seconds"] = r.seconds;
  return j;
}

void print_text(const mol::Molecule& m, const mol::SolventFilterResult& r, long frame, double time_ps) {
  if (frame >= 0) std::printf("frame %ld (%.3f ps): ", frame, time_ps);
  std::printf("%zu of %zu solvent molecules pass (%.2f ms):", r.passed_count, r.molecules.size(), r.seconds * 1e3);
  std::size_t shown = 0;
  for (std::size_t k = 0; k < r.molecules.size() && shown < 20; ++k)
    if (r.passed[k]) std::printf(" %d", m.residues[r.molecules[k]].resid), ++shown;
  std::printf("%s\n", r.passed_count > shown ? " ... (--json lists all)" : "");
}

void run_filter(const FilterArgs& a, CommandContext& ctx) {
  const mol::SolventFilterParams p = params_of(a);
  io::StructureReadParams rp;
  rp.compute_secondary = false;
  rp.detect_bonds = a.sel.find("bonded") != std::string::npos;
  const mol::Molecule m = read_topology(a.file, rp, false);
  if (Status s = mol::validate(p, m); !s.ok()) throw Error(s.code, a.file + ": " + s.message);
  if (a.traj.empty()) {
    if (p.speed) throw Error(StatusCode::invalid_input, "--speed needs a trajectory (the displacement between frames)");
    if (!m.has_coordinates) throw Error(StatusCode::invalid_input, a.file + " has no coordinates (topology only); give a trajectory");
    mol::Box box;
    if (m.has_cell) {
      box.present = true;
      box.lengths = {m.cell_lengths.x, m.cell_lengths.y, m.cell_lengths.z};
      box.angles_deg = {m.cell_angles_deg.x, m.cell_angles_deg.y, m.cell_angles_deg.z};
    }
    const mol::SolventFilterResult r = mol::filter_solvent(m, m.positions, &box, nullptr, p);
    fail_unless_ok(r.status);
    if (a.json) {
      nlohmann::json j = frame_json(m, r, a);
      j["file"] = a.file;
      j["periodic"] = box.present;
      std::cout << j.dump(2) << "\n";
    } else {
      print_text(m, r, -1, 0.0);
    }
    ctx.exit_code = 0;
    return;
  }
  auto reader = io::open_trajectory(a.traj, m.atom_count());
  const mol::TrajectoryDamage scan = reader->damage();
  if (scan.damaged && !a.skip_bad_frames) throw Error(StatusCode::parse_error, scan.message + kSkipHint);
  mol::SolventFilter filter(m, p);
  mol::Frame frame;
  nlohmann::json frames = nlohmann::json::array();
  std::size_t used = 0, min_passed = ~std::size_t(0), max_passed = 0;
  double sum_passed = 0.0, sum_seconds = 0.0, max_seconds = 0.0;
  for (std::size_t f = 0; f < reader->frame_count(); ++f) {
    try {
      reader->read_frame(f, frame);
    } catch (const Error& e) {
      if (!a.skip_bad_frames) throw Error(StatusCode::parse_error, std::string(e.what()) + kSkipHint);
      std::fprintf(stderr, "tessera: warning: frame %zu left out: %s\n", f, e.what());
      continue;
    }
    frame.index = f;
    const mol::SolventFilterResult& r = filter.update(frame);
    if (!r.status.ok()) throw Error(r.status.code, a.traj + ": frame " + std::to_string(f) + ": " + r.status.message);
    ++used;
    min_passed = std::min(min_passed, r.passed_count);
    max_passed = std::max(max_passed, r.passed_count);
    sum_passed += double(r.passed_count);
    sum_seconds += r.seconds;
    max_seconds = std::max(max_seconds, r.seconds);
    if (a.summary) continue;
    if (a.json) {
      nlohmann::json j = frame_json(m, r, a);
      j["frame"] = f;
      j["time_ps"] = frame.time_ps;
      frames.push_back(j);
    } else {
      print_text(m, r, long(f), frame.time_ps);
    }
  }
  if (used == 0) throw Error(StatusCode::parse_error, a.traj + ": no readable frame");
  if (a.summary) {
    nlohmann::json s = {{"file", a.file},
                        {"trajectory", a.traj},
                        {"frames", used},
                        {"molecules", filter.result().molecules.size()},
                        {"passed_min", min_passed},
                        {"passed_max", max_passed},
                        {"passed_mean", sum_passed / double(used)},
                        {"seconds_mean", sum_seconds / double(used)},
                        {"seconds_max", max_seconds}};
    if (a.json) std::cout << s.dump(2) << "\n";
    else
      std::printf("%zu frames, %zu solvent molecules: %zu..%zu pass (mean %.1f); per frame %.2f ms mean, %.2f ms max\n", used,
                  filter.result().molecules.size(), min_passed, max_passed, sum_passed / double(used),
                  sum_seconds / double(used) * 1e3, max_seconds * 1e3);
  } else if (a.json) {
    std::cout << frames.dump(2) << "\n";
  }
  ctx.exit_code = 0;
}

}  // namespace

void register_mol_filter(CLI::App& mol, CommandContext& ctx) {
  auto a = std::make_shared<FilterArgs>();
  auto* cmd = mol.add_subcommand("filter", "Filter solvent molecules by radius, charge, distance to the protein, speed (thesis §3.6.1)");
  cmd->add_option("file", a->file, "Structure / topology (.pqr .psf .pdb .gro ...; charges from PQR/PSF)")->required();
  cmd->add_option("trajectory", a->traj, "Trajectory: the filter per frame (speed needs it)");
  cmd->add_option("--radius", a->radius, "Molecule radius interval LO HI, Å (max |atom - centre| + vdW radius)")->expected(2);
  cmd->add_option("--charge", a->charge, "Molecule net charge interval LO HI, e")->expected(2);
  cmd->add_option("--distance", a->distance, "Max distance of any atom to the protein's vdW surface, Å (minimum image)")
      ->check(CLI::Range(0.0, 1000.0))
      ->each([a](const std::string&) { a->has_distance = true; });
  cmd->add_option("--speed", a->speed, "First atom's speed interval LO HI, Å/ps (needs a trajectory)")->expected(2);
  cmd->add_option("--combine", a->combine, "How the criteria combine")->check(CLI::IsMember({"and", "or"}))->default_val("and");
  cmd->add_option("--sel", a->sel, "Selection a molecule must have an atom in (ANDed; docs/selection.md; periodic within)");
  cmd->add_option("--colour-by", a->colour_by, "Value reported per molecule with --values (default: the first active)")
      ->check(CLI::IsMember({"none", "radius", "charge", "distance", "speed"}))->default_val("none");
  cmd->add_flag("--values", a->values, "Also list the filtered value of each passed molecule");
  cmd->add_flag("--no-ions", a->no_ions, "Only water counts as solvent (ions left out)");
  cmd->add_option("--threads", a->threads, "Threads; 0 = all cores (the result is the same)")->default_val(0)->check(CLI::Range(0, 64));
  cmd->add_flag("--json", a->json, "Print JSON (an array of objects, one per frame, with a trajectory)");
  cmd->add_flag("--summary", a->summary, "With a trajectory: one summary (frames, passed min/mean/max, time per frame)");
  cmd->add_flag("--skip-bad-frames", a->skip_bad_frames, "Leave out damaged frames with a warning (default: error)");
  cmd->callback([a, &ctx] { run_guarded(a->file, [&] { run_filter(*a, ctx); }); });
}

}  // namespace tessera::cli
