#pragma once
// ImGui panels of the workbench. Thin: they edit settings, issue commands (open, save, undo) and
// show results; they never touch GL, so they run on ImGui's null backend in tests.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tessera/app/workbench.hpp"

namespace tessera::app {

/// In-app file browser state (std::filesystem listing filtered by the formats tessera reads).
struct FileBrowser {
  bool open = false;
  bool save_mode = false;            // true: choose a session file to write
  std::filesystem::path dir = std::filesystem::current_path();
  std::string filename;              // typed name in save mode
  std::optional<std::filesystem::path> chosen;
};

struct GuiState {
  FileBrowser browser;
  std::vector<std::filesystem::path> pending_opens;  // drag-and-drop, command line, browser
  bool request_screenshot = false;
  bool request_quit = false;
  bool show_log = true;
  bool show_demo = false;
  std::string status;                // last message for the status bar
  // Trajectory playback (timeline panel)
  bool playing = false;
  bool loop = true;
  float play_fps = 10.0f;            // trajectory frames per second
  double play_accumulator = 0.0;     // seconds towards the next frame
};

/// True for files the browser lists: FE decks, meshes, structures and sessions.
bool is_openable(const std::filesystem::path& p);

/// Opens files off the UI thread (one job each); sessions load on the UI thread (small JSON,
/// and they replace the workspaces).
void open_async(Workbench& wb, GuiState& gui, const std::filesystem::path& path);

void draw_main_menu(Workbench& wb, GuiState& gui);
void draw_workspace_panel(Workbench& wb, GuiState& gui);
void draw_log_panel(Workbench& wb, GuiState& gui);
void draw_status_bar(Workbench& wb, GuiState& gui);
void draw_file_browser(Workbench& wb, GuiState& gui);
/// Play, pause, scrub, step, speed, loop; frame and time. Advances playback by `dt_s` seconds.
void draw_timeline_panel(Workbench& wb, GuiState& gui, double dt_s);
/// Every panel of one frame except the 3D viewport (which the main loop owns).
void draw_panels(Workbench& wb, GuiState& gui);

}  // namespace tessera::app
