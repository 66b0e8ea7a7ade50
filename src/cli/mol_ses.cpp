// tessera mol ses FILE [TRAJ]: the solvent excluded surface through the reduced surface (thesis
// §3.3.3): area, volume, patch counts and time, per frame with a trajectory (the RS updated
// piecewise). FILE is a structure (radii from the file or Bondi by element) or an .xyzr file.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "mol_frames.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/mol/ses_mesh_io.hpp"
#include "tessera/io/mol/structure.hpp"
#include "tessera/io/mol/xyzr.hpp"
#include "tessera/io/traj/open_trajectory.hpp"
#include "tessera/mol/selection/selection.hpp"
#include "tessera/mol/surface/reduced_surface.hpp"
#include "tessera/mol/surface/ses.hpp"
#include "tessera/mol/surface/ses_mesh.hpp"
#include "tessera/app/layers/ses_layer.hpp"

namespace tessera::cli {
namespace {

struct SesArgs {
  std::string file, traj, sel = "all", mesh;
  double probe = 1.4, threshold = 0.0, resolution = 2.0;
  int threads = 0;
  bool json = false, cavities = false, per_atom = false, no_cavities = false;
  bool skip_bad_frames = false;
};

struct Input {
  bool is_xyzr = false;
  mol::Molecule mol;                  // empty for xyzr
  std::vector<glm::dvec4> spheres;    // the selected atoms
  std::vector<std::uint32_t> atoms;   // their indices in the file
};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

Input load(const SesArgs& a) {
  Input in;
  if (ends_with(a.file, ".xyzr")) {
    in.is_xyzr = true;
    if (a.sel != "all") throw Error(StatusCode::invalid_input, "--sel needs a structure file; an .xyzr file has no atom names");
    in.spheres = io::read_xyzr(a.file);
    for (std::uint32_t i = 0; i < in.spheres.size(); ++i) in.atoms.push_back(i);
  } else {
    io::StructureReadParams p;
    p.compute_secondary = false;
    p.detect_bonds = a.sel.find("bonded") != std::string::npos;
    in.mol = read_topology(a.file, p, false);
    in.atoms = mol::select(in.mol, a.sel);
    for (std::uint32_t i : in.atoms) in.spheres.push_back(glm::dvec4(glm::dvec3(in.mol.positions[i]), in.mol.radius[i]));
  }
  if (in.spheres.empty()) throw Error(StatusCode::invalid_input, a.file + ": no atoms" + (a.sel != "all" ? " match \"" + a.sel + "\"" : ""));
  return in;
}

nlohmann::json measures(const Input& in, const mol::ReducedSurface& rs, const mol::SesResult& s, double seconds,
                        const SesArgs& a) {
  nlohmann::json j;
  int cavities = 0;
  for (auto& c : s.components) cavities += !c.outer;
  j["atoms"] = in.spheres.size() - rs.ignored_atoms;
  j["area"] = s.area;
  j["volume"] = s.volume;
  j["outer_area"] = s.outer_area;
  j["outer_volume"] = s.outer_volume;
  j["components"] = s.components.size();
  j["cavities"] = cavities;
  // The counts as NanoShaper reports them (an atom lining two components is one convex patch
  // there, a torus is an atom pair, "singular" a face whose atoms are touched from both sides),
  // then ours where they differ (docs/ses.md).
  std::vector<std::uint8_t> convex_atom(rs.atoms.size(), 0);
  for (const auto& c : s.convex) convex_atom[c.atom] = 1;
  j["convex"] = std::count(convex_atom.begin(), convex_atom.end(), 1);
  j["toroidal"] = s.toroidal_pairs;
  j["concave"] = s.concave.size();
  j["singular"] = s.double_sided;
  j["convex_patches"] = s.convex.size();
  j["torus_patches"] = s.tori.size();
  j["cut_concave"] = s.singular;
  j["gpu_bytes"] = app::ses_gpu_bytes(s, false);  // what the ses layer sends, cavities hidden (its default)
  j["buried_atoms"] = rs.buried_atoms;
  j["ignored_atoms"] = rs.ignored_atoms;
  j["seconds"] = seconds;
  if (a.cavities) {
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t c = 0; c < s.components.size(); ++c) {
      if (s.components[c].outer) continue;
      nlohmann::json cav = {{"area", s.components[c].area}, {"volume", s.components[c].volume}};
      nlohmann::json lining = nlohmann::json::array();
      if (in.is_xyzr) {
        for (auto v : rs.component_vertices[c]) lining.push_back(in.atoms[v]);
        cav["atoms"] = lining;
      } else {
        std::vector<std::uint32_t> residues;
        for (auto v : rs.component_vertices[c]) residues.push_back(in.mol.residue[in.atoms[v]]);
        std::sort(residues.begin(), residues.end());
        residues.erase(std::unique(residues.begin(), residues.end()), residues.end());
        for (auto r : residues) {
          const mol::Residue& res = in.mol.residues[r];
          lining.push_back({{"chain", in.mol.chains[res.chain].name}, {"resname", res.name}, {"resid", res.resid}});
        }
        cav["residues"] = lining;
      }
      list.push_back(cav);
    }
    j["cavity_list"] = list;
  }
  if (a.per_atom) {
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t k = 0; k < in.atoms.size(); ++k) list.push_back({{"index", in.atoms[k]}, {"area", s.atom_area[k]}});
    j["atom_area"] = list;
  }
  return j;
}

void print_text(const nlohmann::json& j, long frame) {
  if (frame >= 0) std::printf("frame %ld: ", frame);
  std::printf("%d atoms: SES area %.2f Å², volume %.2f Å³ (outer %.2f Å², %.2f Å³), %d components (%d cavities), "
              "%d convex, %d toroidal, %d concave (%d singular), %.3f s\n",
              j["atoms"].get<int>(), j["area"].get<double>(), j["volume"].get<double>(), j["outer_area"].get<double>(),
              j["outer_volume"].get<double>(), j["components"].get<int>(), j["cavities"].get<int>(), j["convex"].get<int>(),
              j["toroidal"].get<int>(), j["concave"].get<int>(), j["singular"].get<int>(), j["seconds"].get<double>());
}

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

void run_ses(const SesArgs& a, CommandContext& ctx) {
  if (!a.mesh.empty()) {
    if (!a.traj.empty()) throw Error(StatusCode::invalid_input, "--mesh writes one surface: not with a trajectory");
    io::mesh_format_of(a.mesh);  // refuse a bad extension before the work
    const std::filesystem::path inputs[] = {a.file};
    io::refuse_overwriting_input(a.mesh, inputs);
  }
  Input in = load(a);
  mol::ReducedSurfaceParams rp{.probe_radius = a.probe, .cavities = !a.no_cavities, .max_threads = a.threads};
  mol::SesParams sp{.max_threads = a.threads};
  if (a.traj.empty()) {
    const auto t0 = Clock::now();
    mol::ReducedSurface rs = mol::build_reduced_surface(in.spheres, rp);
    fail_unless_ok(rs.status);
    const double rs_seconds = since(t0);
    mol::SesResult s = mol::build_ses(rs, sp);
    fail_unless_ok(s.status);
    nlohmann::json j = measures(in, rs, s, since(t0), a);
    j["rs_seconds"] = rs_seconds;
    if (!a.mesh.empty()) {
      const auto t1 = Clock::now();
      const mol::SesMeshResult m = mol::build_ses_mesh(rs, {.resolution = a.resolution, .max_threads = a.threads});
      fail_unless_ok(m.status);
      io::write_triangle_mesh(a.mesh, m.vertices, m.triangles);
      j["mesh"] = a.mesh;
      j["mesh_triangles"] = m.triangles.size();
      j["mesh_area"] = m.area;
      j["mesh_volume"] = m.volume;
      j["mesh_seconds"] = since(t1);
      if (!a.json)
        std::fprintf(stderr, "tessera: wrote %s: %zu triangles, area %.2f Å², volume %.2f Å³ (%.3f s)\n", a.mesh.c_str(),
                     m.triangles.size(), m.area, m.volume, since(t1));
    }
    j["file"] = a.file;
    j["probe_radius"] = a.probe;
    if (a.json) std::cout << j.dump(2) << "\n";
    else print_text(j, -1);
    ctx.exit_code = 0;
    return;
  }
  if (in.is_xyzr) throw Error(StatusCode::invalid_input, "a trajectory needs a structure file with the atoms, not .xyzr");
  auto reader = io::open_trajectory(a.traj, in.mol.atom_count());
  const mol::TrajectoryDamage scan = reader->damage();
  if (scan.damaged && !a.skip_bad_frames) throw Error(StatusCode::parse_error, scan.message + kSkipHint);
  mol::Frame frame;
  mol::ReducedSurface rs;
  std::vector<glm::dvec4> spheres = in.spheres;
  nlohmann::json frames = nlohmann::json::array();
  const mol::RsUpdateParams up{.motion_threshold = a.threshold};
  for (std::size_t f = 0; f < reader->frame_count(); ++f) {
    try {
      reader->read_frame(f, frame);
    } catch (const Error& e) {
      if (!a.skip_bad_frames) throw Error(StatusCode::parse_error, std::string(e.what()) + kSkipHint);
      std::fprintf(stderr, "tessera: warning: frame %zu left out: %s\n", f, e.what());
      continue;
    }
    for (std::size_t k = 0; k < in.atoms.size(); ++k) spheres[k] = glm::dvec4(glm::dvec3(frame.positions[in.atoms[k]]), in.spheres[k].w);
    const auto t0 = Clock::now();
    mol::RsUpdateResult u;
    if (rs.atoms.empty()) {
      rs = mol::build_reduced_surface(spheres, rp);
      fail_unless_ok(rs.status);
      u.rebuilt = true;
    } else {
      u = mol::update_reduced_surface(rs, spheres, rp, up);
      fail_unless_ok(u.status);
    }
    mol::SesResult s = mol::build_ses(rs, sp);
    fail_unless_ok(s.status);
    nlohmann::json j = measures(in, rs, s, since(t0), a);
    j["frame"] = f;
    j["time_ps"] = frame.time_ps;
    j["moved_atoms"] = u.moved_atoms;
    j["rebuilt"] = u.rebuilt;
    if (a.json) frames.push_back(j);
    else print_text(j, long(f));
  }
  if (a.json) std::cout << frames.dump(2) << "\n";
  ctx.exit_code = 0;
}

}  // namespace

void register_mol_ses(CLI::App& mol, CommandContext& ctx) {
  auto a = std::make_shared<SesArgs>();
  auto* cmd = mol.add_subcommand("ses", "Solvent excluded surface via the reduced surface: area, volume, patches (thesis §3.3.3)");
  cmd->add_option("file", a->file, "Structure (.pdb .cif .gro .pqr, radii from the file or by element) or .xyzr (x y z radius)")->required();
  cmd->add_option("trajectory", a->traj, "Trajectory: one line (or JSON object) per frame, the surface updated piecewise");
  cmd->add_option("--probe", a->probe, "Probe radius, Å")->default_val(1.4)->check(CLI::Range(0.0, 20.0));
  cmd->add_option("--sel", a->sel, "Atoms the surface is built on (docs/selection.md)")->default_val("all");
  cmd->add_option("--threshold", a->threshold, "Trajectory: atoms moving less than this (Å) count as still (0 = exact)")
      ->default_val(0.0)->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--threads", a->threads, "Threads; 0 = all cores (the result is the same)")->default_val(0)->check(CLI::Range(0, 64));
  cmd->add_flag("--no-cavities", a->no_cavities, "Only the outer surfaces (skip internal cavities)");
  cmd->add_flag("--cavities", a->cavities, "List each cavity with its area, volume and lining residues");
  cmd->add_flag("--per-atom", a->per_atom, "Per-atom SES area (Å²; 0 for buried atoms)");
  cmd->add_option("--mesh", a->mesh, "Write a closed triangle mesh of the SES (.obj or binary .ply); not with a trajectory");
  cmd->add_option("--resolution", a->resolution, "--mesh: grid points per Å (spacing 1/N Å)")->default_val(2.0)->check(CLI::Range(0.1, 20.0));
  cmd->add_flag("--json", a->json, "Print JSON (an array of objects, one per frame, with a trajectory)");
  cmd->add_flag("--skip-bad-frames", a->skip_bad_frames, "Leave out damaged frames with a warning (default: error)");
  cmd->callback([a, &ctx] { run_guarded(a->file, [&] { run_ses(*a, ctx); }); });
}

}  // namespace tessera::cli
