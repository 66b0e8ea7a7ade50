#pragma once
// ImGui panels of the workbench. Thin: they edit settings, issue commands (open, save, undo) and
// show results; they never touch GL, so they run on ImGui's null backend in tests.
// [SECTION] state  [SECTION] layout  [SECTION] panels  [SECTION] viewport and input
#include <filesystem>
#include <functional>
#include <glm/glm.hpp>
#include <imgui.h>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tessera/app/workbench.hpp"

namespace tessera::app {

// [SECTION] state

/// In-app file browser state (std::filesystem listing filtered by the formats tessera reads).
struct FileBrowser {
  bool open = false;
  bool save_mode = false;            // true: choose a file to write (a session unless save_document)
  std::optional<std::size_t> save_document;  // save mode: FE document (index) to write as a deck/mesh
  std::filesystem::path dir = std::filesystem::current_path();  // remembered between runs (imgui.ini)
  std::string filename;              // typed name in save mode
  std::optional<std::filesystem::path> chosen;
  // Save mode for a layer's export: the title, the extension listed, and what Save does.
  std::string save_title;
  std::string save_extension;  // e.g. ".py"; the listing shows folders and these
  std::function<void(Workbench&, const std::filesystem::path&)> save_action;
  std::filesystem::path probed;      // trajectory whose fit `probe` holds
  TrajectoryFit probe;
  struct Entry {
    std::filesystem::path path;
    bool directory = false;
  };
  std::filesystem::path listed_dir;  // `listing` is of this folder (sniffing reads file heads: once per visit)
  std::vector<Entry> listing;
};

/// Sizes of the tiled layout around the viewport, pixels; 0 takes the default for the window size.
/// A panel's inner edge dragged by the user sets its size; View > Reset layout clears them.
struct PanelLayout {
  float left_w = 0;    // Workspace column
  float right_w = 0;   // inspector column (Quality or Trajectory analysis)
  float bottom_h = 0;  // Log row under the viewport
};

struct PanelRect {
  ImVec2 pos{0, 0}, size{0, 0};
};

/// Where each panel goes this frame; a panel not shown has a zero size.
struct PanelTiles {
  PanelRect workspace, viewport, inspector, timeline, log, status;
};

struct RepairState;  // src/app/gui/repair_state.hpp

struct GuiState {
  FileBrowser browser;
  std::vector<std::filesystem::path> pending_opens;  // drag-and-drop, command line, browser
  bool request_screenshot = false;
  bool request_quit = false;
  bool show_log = true;
  bool show_demo = false;
  bool histogram_log = true;          // quality histogram bars on a log scale
  std::string status;                // last message for the status bar
  PanelLayout layout;
  PanelTiles tiles;                  // computed at the start of each frame from `layout`
  // Where named widgets were drawn this frame (screen pixels): tests and scripted runs click them.
  struct ItemRect { float x0 = 0, y0 = 0, x1 = 0, y1 = 0; };
  std::map<std::string, ItemRect> items;
  // Text fields that validate on Enter (selections): what was typed, and why it was refused.
  struct TextField {
    std::string text;
    std::string error;      // empty: accepted
    int error_column = 0;   // 1-based column the error points at (0: none)
    bool editing = false;   // text differs from the applied value
  };
  std::map<std::string, TextField> fields;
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
  enum class ViewDrag { none, orbit, pan, zoom, box, lasso };
  ViewDrag drag = ViewDrag::none;            // what the mouse held down over the viewport does
  float drag_distance_px = 0;                // travelled since the press: below 3 px a release is a click
  std::vector<glm::dvec2> lasso;             // NDC points of the box (2) or lasso while dragging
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
  std::vector<float> rmsd_time_ps;                   // time of each of those frames
  std::vector<float> rmsf_per_residue;               // Å, mean over each residue's atoms
  float rmsf_lo = 0, rmsf_hi = 0;                    // Å, the colour range of the RMSF-coloured atoms
  int rmsd_job = 0, rmsf_job = 0;                    // JobRunner ids while they run
  // FE repair (features, unwarp, ...): the inspector column shows Repair instead of Quality
  bool show_repair = false;
  std::shared_ptr<RepairState> repair;               // the Repair panel's sections (repair_state())
  std::map<const void*, int> dti_jobs;  // tracking job per DTI document (0: none)
};

/// True for files the browser lists: FE decks and meshes (by extension, or by content for
/// unknown extensions such as Nastran .dat), structures, trajectories and sessions.
bool is_openable(const std::filesystem::path& p);

/// Opens files off the UI thread (one job each); sessions load on the UI thread (small JSON,
/// and they replace the workspaces). A trajectory is attached to `molecule` (an index in the
/// molecular workspace) or, without one, to the current structure when its atom count fits.
void open_async(Workbench& wb, GuiState& gui, const std::filesystem::path& path, std::optional<std::size_t> molecule = std::nullopt);
/// The molecule whose tree row holds the screen point (a drop target), if any.
std::optional<std::size_t> molecule_row_at(const GuiState& gui, glm::vec2 screen);
/// A document's layers in the tree, under a node "N layers" (noted as `key`): shown/hidden,
/// reordered, removed, added from the registry; `details` draws one layer's own settings when its
/// node is open. Each tick is noted as `key`.<type>.visible (a second layer of a type: <type>.2),
/// its buttons as `key`.<type>.up, .down and .remove; a label is cut to leave them in the panel.
void draw_layer_stack(GuiState& gui, Document& doc, const std::string& key, const std::function<void(Layer&)>& details);

// [SECTION] layout

/// Tiles the panels around the viewport inside `display` (at `origin`): Workspace on the left,
/// the inspector on the right, Timeline and Log under the viewport, the status bar at the bottom.
/// Sizes come from `layout`, clamped so the viewport keeps most of the window.
PanelTiles tile_panels(const PanelLayout& layout, ImVec2 origin, ImVec2 display, bool inspector, bool timeline, bool log);
/// Begin() of a tiled panel at its tile; a user resize of the inner edge is taken into `layout`.
bool begin_tiled(GuiState& gui, const char* name, const PanelRect& tile, bool* open = nullptr, ImGuiWindowFlags flags = 0);
void reset_layout(GuiState& gui);
/// Dark theme with opaque windows and dialogs.
void apply_workbench_style();
/// Registers the [Tessera][Workbench] section of imgui.ini (layout sizes, Log shown, the file
/// browser's folder); call after ImGui::CreateContext and before the first frame.
void install_settings_handler(GuiState& gui);
/// $XDG_CONFIG_HOME/tessera/imgui.ini (else ~/.config/tessera/imgui.ini); empty when neither is set.
std::filesystem::path settings_file();

// [SECTION] panels

void draw_main_menu(Workbench& wb, GuiState& gui);
void draw_workspace_panel(Workbench& wb, GuiState& gui);
void draw_log_panel(Workbench& wb, GuiState& gui);
void draw_status_bar(Workbench& wb, GuiState& gui);
void draw_file_browser(Workbench& wb, GuiState& gui);
/// Play, pause, scrub, step, speed, loop; frame and time. Advances playback by `dt_s` seconds.
void draw_timeline_panel(Workbench& wb, GuiState& gui, double dt_s);
/// RMSD over time and RMSF per residue (jobs with progress and cancel); RMSF maps to colour.
void draw_trajectory_analysis_panel(Workbench& wb, GuiState& gui);
/// FE quality inspector: the picked element first, selection and Move, metric, colour range and
/// legend, failing counts, histogram, per-part table, warp diagonals, boundary/T-joint edges.
void draw_quality_panel(Workbench& wb, GuiState& gui);
/// FE Repair inspector (beside Quality, same column): feature lines, warping removal, and the
/// other repair tools' sections (repair_sections.hpp) for the active FE document.
void draw_repair_panel(Workbench& wb, GuiState& gui);
/// Every panel of one frame except the 3D viewport (which the main loop owns).
void draw_panels(Workbench& wb, GuiState& gui);

/// A text field applied on Enter through `apply`, which throws tessera::Error (ParseError with a
/// column) for bad text: the typed text then stays, the column is marked in the field and the
/// message is shown under it. `key` names the field in gui.fields and gui.items. True when applied.
bool validated_input(GuiState& gui, const std::string& key, const char* label, const std::string& value,
                     const std::function<void(const std::string&)>& apply);

struct PlotOptions {
  const char* x_label = "";          // with unit: "time [ps]"
  const char* y_label = "";          // with unit: "RMSD [Å]"
  float height = 150;                // px, axes included
  bool bars = false;                 // bars (one per value) instead of a line
  int marker = -1;                   // index drawn as a vertical line (the current frame)
  std::function<ImU32(std::size_t)> bar_color;        // bars: colour of each bar
  std::function<std::string(std::size_t)> readout;    // hover tooltip for an index
};
struct PlotHit {
  int hovered = -1;  // index under the mouse
  int clicked = -1;  // index clicked this frame
};
/// A plot across the panel's width with axes, ticks and units, a hover read-out and clicks by
/// index; `x` empty plots against the index. Records items `id` and `id.data`.
PlotHit plot_series(GuiState& gui, const std::string& id, std::span<const float> x, std::span<const float> y,
                    const PlotOptions& options);

// [SECTION] viewport and input

/// Viewport mouse handling for picking (click) and box (Ctrl+drag) / lasso (Alt+drag) selection;
/// x, y in NDC of the viewport.
void viewport_pick(Workbench& wb, GuiState& gui, double x, double y, double aspect);
void viewport_select(Workbench& wb, GuiState& gui, std::span<const glm::dvec2> polygon, double aspect, bool add);
/// The Viewport window: `render(width, height)` draws the 3D view at that size and returns its
/// texture (nullptr on the null backend). The mouse over it belongs to the view (the window never
/// moves): left drag orbits, Shift+left or middle drag pans, right drag and wheel zoom, a click
/// picks, Ctrl+drag draws a box and Alt+drag a lasso that select what they enclose.
void draw_viewport(Workbench& wb, GuiState& gui, const std::function<ImTextureID(int width, int height)>& render);
/// Keyboard shortcuts (Ctrl+O/S/Z/Y/Q, F, O, F12; GLFW key codes), on the key press only, never
/// while a text field has the keyboard; single keys only while no widget wants it.
void handle_shortcuts(Workbench& wb, GuiState& gui);
/// Once per frame: every haptics layer hands the servo what it needs and takes back what it did.
void update_haptics(Workbench& wb);
/// Once per frame: every pathlines layer takes a finished extraction, starts a requested one as a
/// job (cancelling one that runs first) and moves its direction ramp on.
void update_pathlines(Workbench& wb);
/// Records the last item's rectangle under `name` in gui.items.
void note_item(GuiState& gui, const std::string& name);
/// A job's progress bar (its stage and percent) and Cancel while it is queued or running, noted as
/// `key`.progress and `key`.cancel; false (and job reset to 0) once it is gone.
bool job_progress(Workbench& wb, GuiState& gui, int& job, const std::string& key);

}  // namespace tessera::app
