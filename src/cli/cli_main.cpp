#include <cstdio>
#include <filesystem>
#include <string>

#include "commands.hpp"
#include "tessera/app/cli.hpp"
#include "tessera/app/gui.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/input_file.hpp"

namespace tessera::cli {

void register_fe_commands(CLI::App& fe, CommandContext& ctx) {
  register_fe_convert(fe, ctx);
  register_fe_check(fe, ctx);
  register_fe_relax(fe, ctx);
  register_fe_unwarp(fe, ctx);
  register_fe_holes(fe, ctx);
  register_fe_fill(fe, ctx);
  register_fe_deviation(fe, ctx);
  register_fe_remesh(fe, ctx);
}

void register_mol_commands(CLI::App& mol, CommandContext& ctx) {
  register_mol_structure(mol, ctx);
  register_mol_trajectory(mol, ctx);
  register_mol_ses(mol, ctx);
  register_mol_filter(mol, ctx);
  register_mol_pathlines(mol, ctx);
}

namespace {

/// What an error message names when it did not come from a reader that knows the file: the
/// command line as typed (shortened).
std::string command_subject(int argc, char** argv) {
  std::string s = "tessera";
  for (int i = 1; i < argc; ++i) s += std::string(" ") + argv[i];
  return io::shorten_for_message(s, 120);
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"tessera: geometry processing for visualization (FE shell meshes, molecules)", "tessera"};
  app.set_version_flag("--version", std::string("tessera ") + TESSERA_VERSION);
  CommandContext ctx;

  // No subcommand: the workbench GUI on the given files or session.
  std::vector<std::string> open_files;
  std::string gl;
  app.add_option("files", open_files, "Files or a session (.json) to open in the workbench");
  app.add_option("--gl", gl, "OpenGL backend: window (default with a display), egl, osmesa");
  int frames = 0;
  std::string screenshot;
  app.add_option("--frames", frames, "Quit after this many frames (scripted runs)");
  app.add_option("--screenshot", screenshot, "PNG written when quitting after --frames (or the no-display preview)");

  register_render_commands(app, ctx);
  register_params_command(app, ctx);
  auto* fe = app.add_subcommand("fe", "FE shell models: convert, check");
  fe->require_subcommand(1);
  register_fe_commands(*fe, ctx);
  auto* mol = app.add_subcommand("mol", "Molecules and trajectories: info, select, rmsd, rmsf");
  mol->require_subcommand(1);
  register_mol_commands(*mol, ctx);
  auto* haptics = app.add_subcommand("haptics", "Haptic and 3D input devices: devices, replay, track");
  haptics->require_subcommand(1);
  register_haptics_commands(*haptics, ctx);
  auto* dti = app.add_subcommand("dti", "Diffusion tensor volumes: info, fit, track");
  dti->require_subcommand(1);
  register_dti_commands(*dti, ctx);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);  // prints help/version (rc 0) or the usage error
    return rc == 0 ? 0 : 2;
  } catch (...) {
    // The one place no exception passes: library exceptions become a sentence naming the command.
    std::fprintf(stderr, "tessera: error: %s\n", io::user_message(std::current_exception(), command_subject(argc, argv)).c_str());
    return 1;
  }
  if (app.get_subcommands().empty()) {
    for (const auto& f : open_files)
      if (!std::filesystem::exists(f)) {
        std::fprintf(stderr, "tessera: error: \"%s\" is neither a subcommand nor an existing file (see tessera --help)\n", f.c_str());
        return 2;
      }
    try {
      if (!screenshot.empty()) {
        const std::vector<std::filesystem::path> inputs(open_files.begin(), open_files.end());
        io::refuse_overwriting_input(screenshot, inputs);
      }
      return app::run_gui({.files = {open_files.begin(), open_files.end()}, .backend = gl,
                           .max_frames = frames, .screenshot = screenshot});
    } catch (...) {
      std::fprintf(stderr, "tessera: error: %s\n", io::user_message(std::current_exception(), command_subject(argc, argv)).c_str());
      return 1;
    }
  }
  return ctx.exit_code;
}

}  // namespace tessera::cli
