#pragma once
// The interactive workbench: GLFW window, ImGui panels, the viewport drawn by Workbench::render.
#include <filesystem>
#include <string>
#include <vector>

namespace tessera::app {

struct GuiOptions {
  std::vector<std::filesystem::path> files;  // files or one session to open at start
  std::string backend;                       // "" (window), or egl/osmesa to force headless
  int max_frames = 0;                        // > 0: quit after this many frames (tests)
  std::filesystem::path screenshot;          // written when quitting after max_frames
};

/// Runs the main loop; returns the process exit status. Without a display it says so and renders
/// the session (or the bundled sample) to tessera-preview.png instead.
int run_gui(const GuiOptions& options);

/// The bundled sample session (data/samples/sample.json), found beside the executable's source
/// tree or install prefix; empty when absent.
std::filesystem::path sample_session();

}  // namespace tessera::app
