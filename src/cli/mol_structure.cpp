// tessera mol info FILE [TRAJ] / tessera mol select FILE "SEL": structure summary and selections.
#include <array>
#include <cstdio>
#include <filesystem>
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
#include "tessera/mol/selection/selection.hpp"

namespace tessera::cli {
namespace {

struct InfoArgs {
  std::string file, traj;
  bool json = false;
  bool skip_bad_frames = false, drop_nonfinite = false;
};

struct SelectArgs {
  std::string file;
  std::vector<std::string> selections;  // one, or several evaluated on one read of the file
  bool json = false;
  bool dump = false;  // with --json: per-atom fields of the selected atoms (oracle tests)
  bool periodic = false;  // within over minimum images of the file's cell
  bool drop_nonfinite = false;
};

struct FramesReport {
  std::size_t frames = 0;        // readable frames (or the model count when no frame reader applies)
  bool checked = false;          // frames were read one by one
  io::FrameCheckResult check;
};

// Frames: the trajectory's when one is given; for a PDB or GRO alone, its own frames (MODEL or
// END-separated PDB, concatenated GRO) through the trajectory reader, else its model count. Every
// frame is read once, so damage anywhere is found and counted.
FramesReport count_frames(const mol::Molecule& m, const std::string& file, const std::string& traj) {
  io::TrajectoryOpenOptions opt;
  opt.use_index_cache = false;  // a summary should not write cache files
  FramesReport r;
  std::unique_ptr<mol::TrajectoryReader> reader;
  if (!traj.empty()) {
    reader = io::open_trajectory(traj, m.atom_count(), opt);
  } else if (m.has_coordinates) {
    const auto fmt = io::structure_format_from_path(file);
    const bool gz = std::filesystem::path(file).extension() == ".gz";  // the frame readers take plain files
    if ((fmt == io::StructureFormat::pdb || fmt == io::StructureFormat::gro) && !gz) {
      try {
        reader = io::open_trajectory(file, m.atom_count(), opt);
      } catch (const Error&) {
        // the structure itself read fine; its frames are not a trajectory: report its models
      }
    }
  }
  if (!reader) {
    r.frames = m.has_coordinates ? std::size_t(m.model_count) : 0;
    return r;
  }
  r.check = io::check_frames(*reader);
  r.checked = true;
  r.frames = r.check.readable_count();
  return r;
}

void run_info(const InfoArgs& a, CommandContext& ctx) {
  io::StructureReadParams params;
  const mol::Molecule m = read_topology(a.file, params, a.drop_nonfinite);
  const FramesReport fr = count_frames(m, a.file, a.traj);
  const std::size_t frames = fr.frames;
  std::array<std::size_t, 5> by_class{};
  for (auto c : m.classification) ++by_class[std::size_t(c)];
  std::array<std::size_t, 4> by_ss{};
  for (const auto& r : m.residues)
    if (r.atom_count && m.classification[r.first_atom] == mol::AtomClass::protein) ++by_ss[std::size_t(r.ss)];
  const char* ss_source = m.ss_source == mol::SecondarySource::file ? "file" : m.ss_source == mol::SecondarySource::dssp ? "dssp" : "none";
  if (a.json) {
    nlohmann::json j;
    j["file"] = a.file;
    if (!a.traj.empty()) j["trajectory"] = a.traj;
    j["atoms"] = m.atom_count();
    j["residues"] = m.residue_count();
    j["chains"] = m.distinct_chain_count();
    j["chain_segments"] = m.chain_count();
    j["frames"] = frames;
    if (fr.checked && fr.check.damaged()) {
      j["frames_indexed"] = fr.check.indexed_count;
      j["damaged_frames"] = fr.check.bad_frames;
      j["damage"] = fr.check.first_damage();
      if (fr.check.scan_damage.damaged) j["unreadable_from_frame"] = fr.check.scan_damage.first_bad_frame;
    }
    j["bonds"] = m.bonds.size();
    j["models"] = m.model_count;
    j["has_coordinates"] = m.has_coordinates;
    nlohmann::json cls;
    for (int c = 0; c < 5; ++c) cls[mol::to_string(mol::AtomClass(c))] = by_class[c];
    j["classes"] = cls;
    nlohmann::json ss;
    for (int s = 0; s < 4; ++s) ss[mol::to_string(mol::SecondaryStructure(s))] = by_ss[s];
    ss["sheet"] = by_ss[std::size_t(mol::SecondaryStructure::strand)];  // the cartoon's word for strand
    j["secondary_structure"] = ss;
    // Residue counts as the cartoon draws them ([MOL-CARTOON]): helix, sheet (strand), coil (coil and turn).
    j["helix"] = by_ss[std::size_t(mol::SecondaryStructure::helix)];
    j["sheet"] = by_ss[std::size_t(mol::SecondaryStructure::strand)];
    j["coil"] = by_ss[std::size_t(mol::SecondaryStructure::coil)] + by_ss[std::size_t(mol::SecondaryStructure::turn)];
    j["secondary_source"] = ss_source;
    j["file_charges"] = m.has_file_charges;
    j["file_radii"] = m.has_file_radii;
    if (m.has_cell) j["cell"] = {m.cell_lengths.x, m.cell_lengths.y, m.cell_lengths.z,
                                 m.cell_angles_deg.x, m.cell_angles_deg.y, m.cell_angles_deg.z};
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("%s\n  atoms     %zu\n  residues  %zu\n  chains    %zu\n  frames    %zu\n  bonds     %zu\n", a.file.c_str(),
                m.atom_count(), m.residue_count(), m.distinct_chain_count(), frames, m.bonds.size());
    std::printf("  classes   protein %zu, nucleic %zu, water %zu, ion %zu, ligand %zu\n", by_class[0], by_class[1],
                by_class[2], by_class[3], by_class[4]);
    std::printf("  secondary helix %zu, strand %zu, turn %zu, coil %zu residues (%s)\n", by_ss[1], by_ss[2], by_ss[3],
                by_ss[0], ss_source);
    if (fr.checked && fr.check.damaged()) {
      std::printf("  readable  %zu of %zu indexed frames%s\n", frames, fr.check.indexed_count,
                  fr.check.scan_damage.damaged ? ", the index stops at the damage" : "");
      std::printf("  damage    %s\n", fr.check.first_damage().c_str());
    }
  }
  std::fflush(stdout);
  ctx.exit_code = 0;
  if (fr.checked && fr.check.damaged()) {
    if (!a.skip_bad_frames) throw Error(StatusCode::parse_error, fr.check.first_damage() + kSkipHint);
    std::fprintf(stderr, "tessera: warning: %s\n", skipped_warning(fr.check).c_str());
  }
}

nlohmann::json select_json(const mol::Molecule& m, const std::string& text, const std::vector<std::uint32_t>& idx,
                           bool dump);

void run_select(const SelectArgs& a, CommandContext& ctx) {
  std::vector<mol::Selection> sels;
  for (const auto& t : a.selections) sels.emplace_back(t);  // parse first: a syntax error needs no file
  io::StructureReadParams params;
  params.compute_secondary = false;
  params.detect_bonds = false;
  const mol::Molecule m = read_topology(a.file, params, a.drop_nonfinite);
  for (const auto& sel : sels)
    if (!m.has_coordinates && sel.depends_on_positions())
      throw Error(StatusCode::invalid_input, a.file + " has no coordinates (topology only); \"" + sel.text() +
                                                 "\" needs positions");
  mol::Box cell;
  if (a.periodic) {
    if (!m.has_cell) throw Error(StatusCode::invalid_input, a.file + " has no unit cell (CRYST1 / GRO box); --periodic needs one");
    cell.present = true;
    cell.lengths = {m.cell_lengths.x, m.cell_lengths.y, m.cell_lengths.z};
    cell.angles_deg = {m.cell_angles_deg.x, m.cell_angles_deg.y, m.cell_angles_deg.z};
  }
  const mol::Box* box = a.periodic ? &cell : nullptr;
  if (sels.size() > 1) {
    nlohmann::json results = nlohmann::json::array();
    for (std::size_t k = 0; k < sels.size(); ++k) {
      const auto idx = sels[k].evaluate(m, m.positions, box);
      if (a.json) results.push_back(select_json(m, a.selections[k], idx, a.dump));
      else std::printf("%zu\t%s\n", idx.size(), a.selections[k].c_str());
    }
    if (a.json) std::cout << nlohmann::json{{"results", results}}.dump() << "\n";
    ctx.exit_code = 0;
    return;
  }
  const auto idx = sels[0].evaluate(m, m.positions, box);
  if (a.json) {
    std::cout << select_json(m, a.selections[0], idx, a.dump).dump() << "\n";
  } else {
    std::printf("%zu atoms\n", idx.size());
    for (std::size_t k = 0; k < idx.size(); ++k) std::printf("%u%c", idx[k], (k + 1) % 16 == 0 || k + 1 == idx.size() ? '\n' : ' ');
  }
  ctx.exit_code = 0;
}

nlohmann::json select_json(const mol::Molecule& m, const std::string& text, const std::vector<std::uint32_t>& idx,
                           bool dump) {
  {
    nlohmann::json j;
    j["selection"] = text;
    j["count"] = idx.size();
    j["indices"] = idx;
    if (dump) {
      nlohmann::json pos = nlohmann::json::array(), name = nlohmann::json::array(), resname = nlohmann::json::array(),
                     resid = nlohmann::json::array(), charge = nlohmann::json::array(), mass = nlohmann::json::array(),
                     radius = nlohmann::json::array(), element = nlohmann::json::array();
      for (auto i : idx) {
        pos.push_back({m.positions[i].x, m.positions[i].y, m.positions[i].z});
        name.push_back(m.name[i]);
        resname.push_back(m.resname(i));
        resid.push_back(m.resid(i));
        charge.push_back(m.charge[i]);
        mass.push_back(m.mass[i]);
        radius.push_back(m.radius[i]);
        element.push_back(m.element[i]);
      }
      j["positions"] = pos; j["names"] = name; j["resnames"] = resname; j["resids"] = resid;
      j["charges"] = charge; j["masses"] = mass; j["radii"] = radius; j["elements"] = element;
      j["has_coordinates"] = m.has_coordinates;
    }
    return j;
  }
}

}  // namespace

void register_mol_structure(CLI::App& mol, CommandContext& ctx) {
  auto info_args = std::make_shared<InfoArgs>();
  auto* info = mol.add_subcommand("info", "Summarise a structure (atoms, residues, chains, frames, bonds)");
  info->add_option("file", info_args->file, "Structure: .pdb .ent .cif .mmcif .pqr .gro .psf (optionally .gz)")->required();
  info->add_option("traj", info_args->traj, "Trajectory whose frames to count (.dcd .xtc .trr ...)");
  info->add_flag("--json", info_args->json, "Print JSON");
  info->add_flag("--skip-bad-frames", info_args->skip_bad_frames,
                 "A damaged trajectory is a warning (readable frames counted), not an error");
  info->add_flag("--drop-nonfinite", info_args->drop_nonfinite,
                 "Leave out atoms with a NaN/inf coordinate and say how many (default: error)");
  info->callback([info_args, &ctx] { run_guarded(info_args->file, [&] { run_info(*info_args, ctx); }); });

  auto sel_args = std::make_shared<SelectArgs>();
  auto* sel = mol.add_subcommand("select", "Evaluate an atom selection (VMD-style), print count and indices");
  sel->add_option("file", sel_args->file, "Structure file")->required();
  sel->add_option("selection", sel_args->selections,
                  "Selection text, e.g. \"protein and within 5 of resname HEM\"; several give {\"results\": [...]}")
      ->required();
  sel->add_flag("--json", sel_args->json, "Print JSON");
  sel->add_flag("--dump", sel_args->dump, "With --json: also print positions, names, residues, charges, masses, radii");
  sel->add_flag("--periodic", sel_args->periodic, "\"within\" uses minimum-image distances in the file's unit cell");
  sel->add_flag("--drop-nonfinite", sel_args->drop_nonfinite,
                "Leave out atoms with a NaN/inf coordinate and say how many (default: error)");
  sel->callback([sel_args, &ctx] { run_guarded(sel_args->file, [&] { run_select(*sel_args, ctx); }); });
}

}  // namespace tessera::cli
