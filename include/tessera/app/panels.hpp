#pragma once
// ImGui panels of the workbench. Thin: they edit settings, issue commands (open, save, undo) and
// show results; they never touch GL, so they run on ImGui's null backend in tests.
#include <filesystem>
#include <functional>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tessera/app/workbench.hpp"

namespace tessera::app {

/// In-app file browser state (std::filesystem listing filtered by the formats tessera reads).
struct FileBrowser {
  bool open = false;
  bool save_mode = false;            // true: choose a file to write (a session unless save_document)
  std::optional<std::size_t> save_document;  // save mode: FE document (index) to write as a deck/mesh
  std::filesystem::path dir = std::filesystem::current_path();
  std::string filename;              // typed name in save mode
  std::optional<std::filesystem::path> chosen;
  std::filesystem::path probed;      // trajectory whose fit `probe` holds
  TrajectoryFit probe;
};

struct GuiState {
  FileBrowser browser;
  std::vector<std::filesystem::path> pending_opens;  // drag-and-drop, command line, browser
  bool request_screenshot = false;
  bool request_quit = false;
  bool show_log = true;
  bool show_demo = false;
  bool histogram_log = true;          // quality histogram bars on a log scale
  std::string status;                // last message for the status bar
  // FE picking and selection (viewport): click picks, Ctrl+drag box, Alt+drag lasso
  struct Pick {
    std::size_t document = 0;
    std::int32_t shell = -1, node = -1;
    glm::dvec3 point{0.0};
  };
  std::optional<Pick> pick;
  bool select_elements = true;               // box/lasso select elements (else nodes)
  bool select_visible_only = true;           // box/lasso skip what other elements hide
  double move_offset[3] = {0.0, 0.0, 0.0};   // "Move selection" offset, model units
  std::vector<glm::dvec2> lasso;             // NDC points while dragging
  // Trajectories: attaching (the clock lives in the document's TrajectoryPlayer)
  struct Attach {
    std::filesystem::path path;
    std::optional<std::size_t> molecule;  // index in the molecular workspace; none: the current structure
  };
  std::vector<Attach> pending_attaches;       // dropped on a molecule in the tree, or chosen in the browser
  struct TreeRow {
    std::size_t molecule = 0;
    glm::vec2 min{0.0f}, max{0.0f};           // screen rectangle of its tree node this frame
  };
  std::vector<TreeRow> molecule_rows;         // where a dropped trajectory lands
  // Trajectory analysis (RMSD over time, RMSF per residue)
  std::string rmsd_selection = "backbone";
  std::string rmsf_fit = "backbone";
  std::shared_ptr<std::vector<float>> rmsd;          // Å per frame, filled by a job
  std::vector<float> rmsf_per_residue;               // Å, mean over each residue's atoms
};

/// True for files the browser lists: FE decks, meshes, structures, trajectories and sessions.
bool is_openable(const std::filesystem::path& p);

/// Opens files off the UI thread (one job each); sessions load on the UI thread (small JSON,
/// and they replace the workspaces). A trajectory is attached to `molecule` (an index in the
/// molecular workspace) or, without one, to the current structure when its atom count fits.
void open_async(Workbench& wb, GuiState& gui, const std::filesystem::path& path, std::optional<std::size_t> molecule = std::nullopt);
/// The molecule whose tree row holds the screen point (a drop target), if any.
std::optional<std::size_t> molecule_row_at(const GuiState& gui, glm::vec2 screen);
/// A document's layers in the tree: shown/hidden, reordered, removed, added from the registry;
/// `details` draws one layer's own settings when its node is open.
void draw_layer_stack(Document& doc, const std::function<void(Layer&)>& details);

void draw_main_menu(Workbench& wb, GuiState& gui);
void draw_workspace_panel(Workbench& wb, GuiState& gui);
void draw_log_panel(Workbench& wb, GuiState& gui);
void draw_status_bar(Workbench& wb, GuiState& gui);
void draw_file_browser(Workbench& wb, GuiState& gui);
/// Play, pause, scrub, step, speed, loop; frame and time. Advances playback by `dt_s` seconds.
void draw_timeline_panel(Workbench& wb, GuiState& gui, double dt_s);
/// RMSD over time and RMSF per residue (jobs with progress and cancel); RMSF maps to colour.
void draw_trajectory_analysis_panel(Workbench& wb, GuiState& gui);
/// FE quality inspector: metric, colour range and legend, failing counts, histogram, per-part
/// table, warp diagonals, boundary/T-joint edges, the picked element's metrics.
void draw_quality_panel(Workbench& wb, GuiState& gui);
/// Viewport mouse handling for picking (click) and box (Ctrl+drag) / lasso (Alt+drag) selection;
/// x, y in NDC of the viewport. Returns true when it consumed the drag.
void viewport_pick(Workbench& wb, GuiState& gui, double x, double y, double aspect);
void viewport_select(Workbench& wb, GuiState& gui, std::span<const glm::dvec2> polygon, double aspect, bool add);
/// Every panel of one frame except the 3D viewport (which the main loop owns).
void draw_panels(Workbench& wb, GuiState& gui);

}  // namespace tessera::app
