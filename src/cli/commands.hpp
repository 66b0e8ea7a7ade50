#pragma once
// Subcommand registration. Each domain registers its subcommands on the CLI11 app in its own file;
// a callback sets ctx.exit_code (0 ok, 1 failure, 2 usage, 3 quality gate) or throws tessera::Error
// (reported as one line on stderr, exit 1).
#include <CLI/CLI.hpp>

#include "tessera/core/status.hpp"

namespace tessera::cli {

struct CommandContext {
  int exit_code = 0;
};

void register_render_commands(CLI::App& app, CommandContext& ctx);  // render, info, bench render
void register_fe_commands(CLI::App& fe, CommandContext& ctx);       // fe_*.cpp: convert, check
void register_mol_commands(CLI::App& mol, CommandContext& ctx);     // mol_*.cpp: info, select, rmsd, rmsf
void register_params_command(CLI::App& app, CommandContext& ctx);   // params: the field tables
void register_haptics_commands(CLI::App& haptics, CommandContext& ctx);  // haptics_devices.cpp: devices, replay
void register_dti_commands(CLI::App& dti, CommandContext& ctx);  // dti.cpp: info, fit, track

// Per-file hooks called by register_fe_commands / register_mol_commands.
void register_fe_convert(CLI::App& fe, CommandContext& ctx);   // owner: FE model + I/O
void register_fe_check(CLI::App& fe, CommandContext& ctx);     // owner: FE quality
void register_fe_relax(CLI::App& fe, CommandContext& ctx);     // owner: FE relaxation (relax, relax-local)
void register_fe_unwarp(CLI::App& fe, CommandContext& ctx);    // owner: FE repair (warping removal)
void register_fe_holes(CLI::App& fe, CommandContext& ctx);
void register_fe_fill(CLI::App& fe, CommandContext& ctx);      // owner: FE holes (filling)     // owner: FE holes (detection, classification)
void register_fe_deviation(CLI::App& fe, CommandContext& ctx); // owner: FE deviation map
void register_fe_remesh(CLI::App& fe, CommandContext& ctx);    // owner: FE remeshing
void register_mol_structure(CLI::App& mol, CommandContext& ctx);  // owner: mol structure (info, select)
void register_mol_trajectory(CLI::App& mol, CommandContext& ctx); // owner: mol trajectory (rmsd, rmsf)
void register_mol_ses(CLI::App& mol, CommandContext& ctx);        // owner: mol surface (ses)
void register_mol_filter(CLI::App& mol, CommandContext& ctx);     // owner: mol solvent filters (filter)
void register_mol_pathlines(CLI::App& mol, CommandContext& ctx);  // owner: mol solvent (pathlines)
void register_haptics_track(CLI::App& haptics, CommandContext& ctx);  // owner: haptics servo loop (track)
void register_bench_spheres(CLI::App& bench, CommandContext& ctx);  // impostors vs tessellation

/// A failed Status as the exception the command runner turns into a message and exit code.
inline void fail_unless_ok(const Status& s) {
  if (!s.ok()) throw Error(s.code == StatusCode::ok ? StatusCode::internal : s.code, s.message);
}

}  // namespace tessera::cli
