// [SECTION] menu  [SECTION] workspace tree  [SECTION] log  [SECTION] status bar
// [SECTION] file browser  [SECTION] timeline
#include "tessera/app/panels.hpp"

#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "molecule_tree.hpp"
#include "param_widgets.hpp"
#include "tessera/app/mesh_document.hpp"
#include "tessera/app/molecule_document.hpp"
#include "tessera/core/status.hpp"
#include "tessera/app/layers/atom_layer.hpp"
#include "tessera/app/layers/quality_layer.hpp"
#include "tessera/app/layers/registry.hpp"
#include "tessera/app/layers/surface_layer.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "tessera/io/input_file.hpp"
#include "tessera/io/traj/open_trajectory.hpp"

namespace tessera::app {

namespace fs = std::filesystem;

namespace {

std::string plural(std::size_t n, const std::string& word) { return std::to_string(n) + " " + word + (n == 1 ? "" : "s"); }

}  // namespace

bool is_openable(const fs::path& p) {
  if (p.extension() == ".json" || is_structure_file(p) || is_mesh_file(p) || is_trajectory_file(p)) return true;
  // Unknown extensions (.dat, .txt, none): the deck reader's own content sniffing decides.
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) return false;
  try {
    return io::detect_fe_format(p) != io::FeFormat::unknown;
  } catch (const std::exception&) {
    return false;
  }
}

std::optional<std::size_t> molecule_row_at(const GuiState& gui, glm::vec2 q) {
  for (const auto& r : gui.molecule_rows)
    if (q.x >= r.min.x && q.x <= r.max.x && q.y >= r.min.y && q.y <= r.max.y) return r.molecule;
  return std::nullopt;
}

namespace {

// The reader (its frame index is the slow part) opens on the job thread; attaching is UI work.
void attach_async(Workbench& wb, GuiState& gui, const fs::path& path, std::optional<std::size_t> molecule) {
  auto reader = std::make_shared<std::unique_ptr<mol::TrajectoryReader>>();
  MoleculeDocument* target = nullptr;
  if (molecule && *molecule < wb.workspace(WorkspaceKind::mol).documents.size())
    target = dynamic_cast<MoleculeDocument*>(wb.workspace(WorkspaceKind::mol).documents[*molecule].get());
  wb.jobs.submit("Attach " + path.filename().string(),
                 [reader, path](Progress& p) {
                   p.set_stage("indexing frames");
                   *reader = io::open_trajectory(path);
                 },
                 [&wb, &gui, reader, path, target](const Status& s) {
                   if (!s.ok()) {
                     if (s.code != StatusCode::cancelled) wb.log.error(s.message);
                     return;
                   }
                   try {
                     auto& d = wb.attach_trajectory(path, std::move(*reader), target);
                     gui.status = "attached " + path.filename().string() + " to " + d.path.filename().string();
                   } catch (const Error& e) {
                     wb.log.error(e.what());
                   }
                 });
}

}  // namespace

void open_async(Workbench& wb, GuiState& gui, const fs::path& path, std::optional<std::size_t> molecule) {
  if (path.extension() == ".json") {
    try {
      wb.load_session(path);
      gui.status = "loaded session " + path.filename().string();
    } catch (...) {  // library exceptions too, as one sentence naming the file (io/input_file.hpp)
      wb.log.error(io::user_message(std::current_exception(), path.string()));
    }
    return;
  }
  if (is_trajectory_file(path)) {
    attach_async(wb, gui, path, molecule);
    return;
  }
  auto doc = std::make_shared<std::unique_ptr<Document>>();
  wb.jobs.submit("Open " + path.filename().string(),
                 [doc, path](Progress& p) {
                   p.set_stage("reading");
                   try {
                     *doc = open_document(path);
                   } catch (const Error&) {
                     throw;
                   } catch (...) {
                     throw Error(StatusCode::io_error, io::user_message(std::current_exception(), path.string()));
                   }
                 },
                 [&wb, &gui, doc, path](const Status& s) {
                   if (!s.ok()) {
                     wb.log.error(s.message);
                     return;
                   }
                   wb.add_document(std::move(*doc));
                   gui.status = "opened " + path.filename().string();
                 });
}

// [SECTION] menu

void draw_main_menu(Workbench& wb, GuiState& gui) {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open...", "Ctrl+O")) gui.browser = {.open = true, .dir = gui.browser.dir};
    if (ImGui::MenuItem("Open trajectory...", nullptr, false, !wb.workspace(WorkspaceKind::mol).documents.empty()))
      gui.browser = {.open = true, .dir = gui.browser.dir};  // the browser offers it for the structures it fits
    if (ImGui::BeginMenu("Open recent", !wb.recent_files.empty())) {
      for (const auto& f : wb.recent_files)
        if (ImGui::MenuItem(f.filename().string().c_str())) gui.pending_opens.push_back(f);
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Save session", "Ctrl+S")) {
      if (wb.session_path.empty()) gui.browser = {.open = true, .save_mode = true, .dir = gui.browser.dir, .filename = "session.json"};
      else try { wb.save_session(wb.session_path); } catch (const Error& e) { wb.log.error(e.what()); }
    }
    if (ImGui::MenuItem("Save session as...")) gui.browser = {.open = true, .save_mode = true, .dir = gui.browser.dir, .filename = "session.json"};
    if (ImGui::MenuItem("Screenshot", "F12")) gui.request_screenshot = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) gui.request_quit = true;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem(("Undo " + wb.undo.undo_name()).c_str(), "Ctrl+Z", false, wb.undo.can_undo())) wb.undo.undo();
    if (ImGui::MenuItem(("Redo " + wb.undo.redo_name()).c_str(), "Ctrl+Y", false, wb.undo.can_redo())) wb.undo.redo();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Fit", "F")) wb.fit_view();
    static const std::pair<const char*, StandardView> views[] = {
        {"Front", StandardView::front}, {"Back", StandardView::back}, {"Left", StandardView::left},
        {"Right", StandardView::right}, {"Top", StandardView::top}, {"Bottom", StandardView::bottom}, {"Isometric", StandardView::iso}};
    for (auto& [name, v] : views)
      if (ImGui::MenuItem(name)) { wb.camera().set_view(v); wb.fit_view(); }
    bool ortho = wb.camera().projection == Projection::orthographic;
    if (ImGui::MenuItem("Orthographic", "O", &ortho)) wb.camera().projection = ortho ? Projection::orthographic : Projection::perspective;
    ImGui::MenuItem("Log", nullptr, &gui.show_log);
    ImGui::MenuItem("Repair panel", nullptr, &gui.show_repair);
    ImGui::Separator();
    if (ImGui::MenuItem("Reset layout")) reset_layout(gui);
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

// [SECTION] workspace tree

namespace {

void save_mesh(Workbench& wb, GuiState& gui, MeshDocument& d, const fs::path& target) {
  try {
    const auto r = d.save(target);
    wb.log.info("saved " + d.path.string() + (r.written.size() > 1 ? " and " + std::to_string(r.written.size() - 1) + " included file(s)" : ""));
    for (const auto& f : r.inlined) wb.log.warning(f.string() + " is included by absolute path; its text was inlined instead of overwritten");
    gui.status = "saved " + d.path.filename().string();
  } catch (const Error& e) {
    wb.log.error(e.what());
  }
}

void mesh_tree(Workbench& wb, GuiState& gui, MeshDocument& d, std::size_t doc_index) {
  auto& rep = d.surface().representation();
  const std::string doc_key = doc_index ? "doc" + std::to_string(doc_index) + "." : std::string();  // item names
  bool changed = false;
  // Save first: with many parts the list below runs past the fold.
  if (ImGui::SmallButton(d.modified() ? "Save *" : "Save")) save_mesh(wb, gui, d, d.path);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("write %s (untouched cards kept as they were)", d.path.filename().string().c_str());
  note_item(gui, doc_key + "mesh.save");
  ImGui::SameLine();
  if (ImGui::SmallButton("Save as...")) {
    const auto& docs = wb.workspace(WorkspaceKind::fe).documents;
    for (std::size_t i = 0; i < docs.size(); ++i)
      if (docs[i].get() == &d)
        gui.browser = {.open = true, .save_mode = true, .save_document = i, .dir = d.path.parent_path(), .filename = d.path.filename().string()};
  }
  push_label_width("Colour by");
  const char* shading[] = {"flat", "smooth"};
  int sh = rep.smooth ? 1 : 0;
  if (ImGui::Combo("Shading", &sh, shading, 2)) {
    rep.smooth = sh == 1;
    changed = true;
  }
  changed |= ImGui::Checkbox("Element edges", &rep.show_edges);
  int by = d.quality_colors().visible() ? 2 : int(rep.color_by);
  const char* bys[] = {"uniform", "part", "metric"};  // MeshColorBy order, then the quality layer
  if (ImGui::Combo("Colour by", &by, bys, 3)) {
    d.quality_colors().set_visible(by == 2);
    if (by < 2) rep.color_by = MeshColorBy(by);
    changed = true;
  }
  ImGui::PopItemWidth();
  draw_layer_stack(gui, d, doc_key + "layers", [](Layer&) {});
  const auto& m = d.model();
  if (ImGui::TreeNodeEx("parts", ImGuiTreeNodeFlags_DefaultOpen, "%s", plural(m.part_count(), "part").c_str())) {
    PartFilter parts = d.parts();
    bool parts_changed = false;
    for (std::size_t p = 0; p < m.part_count(); ++p) {
      auto id = m.part(p).id;
      bool shown = d.part_shown(id);  // parts hidden by an isolation lose their tick too
      ImGui::PushID(int(p));
      if (ImGui::Checkbox("##shown", &shown)) {
        auto& hidden = parts.hidden;
        hidden.erase(std::remove(hidden.begin(), hidden.end(), id), hidden.end());
        if (!parts.isolated.empty()) {
          auto& iso = parts.isolated;
          if (shown) iso.push_back(id);
          else iso.erase(std::remove(iso.begin(), iso.end(), id), iso.end());
          if (iso.empty()) hidden.push_back(id);  // the last isolated part unticked: hide it plainly
        } else if (!shown) {
          hidden.push_back(id);
        }
        parts_changed = true;
      }
      ImGui::SameLine();
      bool isolated = parts.isolated.size() == 1 && parts.isolated[0] == id;
      if (ImGui::SmallButton(isolated ? "all" : "only")) {
        parts.isolated = isolated ? std::vector<std::int64_t>{} : std::vector<std::int64_t>{id};
        if (isolated) parts.hidden.clear();
        parts_changed = true;
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip(isolated ? "show every part again" : "show only this part");
      ImGui::SameLine();
      // The whole name, wrapped rather than cut.
      const std::string label = "PID " + std::to_string(id) + (m.part(p).name.empty() ? "" : " " + m.part(p).name);
      ImGui::PushTextWrapPos(0.0f);
      ImGui::TextUnformatted(label.c_str());
      ImGui::PopTextWrapPos();
      note_item(gui, doc_key + "part" + std::to_string(p));
      ImGui::PopID();
    }
    if (parts_changed) d.set_parts(std::move(parts));
    ImGui::TreePop();
  }
  if (changed) d.surface().touch();
}

}  // namespace

void draw_workspace_panel(Workbench& wb, GuiState& gui) {
  begin_tiled(gui, "Workspace", gui.tiles.workspace);
  int active = wb.active_kind() == WorkspaceKind::fe ? 0 : 1;
  if (ImGui::RadioButton("FE", active == 0)) wb.set_active(WorkspaceKind::fe);
  ImGui::SameLine();
  if (ImGui::RadioButton("Molecular", active == 1)) wb.set_active(WorkspaceKind::mol);
  ImGui::Separator();
  auto& docs = wb.active().documents;
  if (docs.empty()) ImGui::TextWrapped("Drop files here or use File > Open");
  std::optional<std::size_t> close;
  gui.molecule_rows.clear();
  for (std::size_t i = 0; i < docs.size(); ++i) {
    auto& d = *docs[i];
    ImGui::PushID(int(i));
    ImGui::Checkbox("##visible", &d.visible);
    ImGui::SameLine();
    const bool open = ImGui::TreeNodeEx("doc", ImGuiTreeNodeFlags_DefaultOpen | (wb.active_document() == &d ? ImGuiTreeNodeFlags_Selected : 0),
                                        "%s", d.path.filename().string().c_str());
    if (ImGui::IsItemClicked()) wb.set_current(wb.active_kind(), i);  // the document the panels act on
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", d.path.string().c_str());
    if (wb.active_kind() == WorkspaceKind::mol)  // a trajectory dropped here attaches to this structure
      gui.molecule_rows.push_back({i, {ImGui::GetItemRectMin().x, ImGui::GetItemRectMin().y}, {ImGui::GetItemRectMax().x, ImGui::GetItemRectMax().y}});
    if (open) {
      ImGui::TextWrapped("%s", d.summary().c_str());
      if (auto* m = dynamic_cast<MeshDocument*>(&d)) mesh_tree(wb, gui, *m, i);
      if (auto* m = dynamic_cast<MoleculeDocument*>(&d)) draw_molecule_tree(gui, *m, i);
      if (ImGui::SmallButton("Close")) close = i;
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
  if (close) wb.close(wb.active_kind(), *close);
  ImGui::End();
}

// [SECTION] log

void draw_log_panel(Workbench& wb, GuiState& gui) {
  if (!gui.show_log) return;
  begin_tiled(gui, "Log", gui.tiles.log, &gui.show_log);
  if (ImGui::SmallButton("Clear")) wb.log.clear();
  ImGui::BeginChild("entries");
  for (const auto& e : wb.log.entries()) {
    ImVec4 c = e.level == LogLevel::error ? ImVec4(1, 0.35f, 0.3f, 1) : e.level == LogLevel::warning ? ImVec4(1, 0.8f, 0.2f, 1) : ImVec4(0.85f, 0.85f, 0.85f, 1);
    ImGui::TextColored(c, "%s", e.text.c_str());
  }
  if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY()) ImGui::SetScrollHereY(1.0f);
  ImGui::EndChild();
  ImGui::End();
}

// [SECTION] status bar

void draw_status_bar(Workbench& wb, GuiState& gui) {
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 3));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1, 1));  // thinner than the 32 px default
  begin_tiled(gui, "##status", gui.tiles.status, nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoFocusOnAppearing);
  ImGui::PopStyleVar(2);
  auto jobs = wb.jobs.jobs();
  for (const auto& j : jobs) {
    ImGui::PushID(j.id);
    ImGui::Text("%s", j.name.c_str());
    ImGui::SameLine();
    ImGui::ProgressBar(float(j.fraction), ImVec2(120, 0), j.running ? j.stage.c_str() : "queued");
    ImGui::SameLine();
    if (ImGui::SmallButton("Cancel")) wb.jobs.cancel(j.id);
    ImGui::SameLine();
    ImGui::PopID();
  }
  if (jobs.empty()) ImGui::TextDisabled("%s", gui.status.empty() ? "ready" : gui.status.c_str());
  ImGui::End();
}

// [SECTION] file browser

namespace {

// A trajectory chosen in the browser is offered for each open structure it fits.
void trajectory_offer(Workbench& wb, GuiState& gui, const fs::path& p) {
  auto& b = gui.browser;
  if (b.probed != p) {
    b.probed = p;
    b.probe = {};
    try {
      b.probe = wb.trajectory_fit(io::open_trajectory(p)->atom_count());
    } catch (const Error& e) {
      b.probe.message = e.what();
    }
  }
  const auto& docs = wb.workspace(WorkspaceKind::mol).documents;
  for (auto i : b.probe.molecules) {
    if (i >= docs.size()) continue;
    if (ImGui::SmallButton(("Attach to " + docs[i]->path.filename().string()).c_str())) {
      gui.pending_attaches.push_back({p, i});
      b.open = false;
    }
    ImGui::SameLine();
  }
  if (!b.probe.message.empty()) ImGui::TextColored(ImVec4(1, 0.45f, 0.35f, 1), "%s", b.probe.message.c_str());
  else ImGui::NewLine();
}


// One listing per folder visit: sniffing unknown extensions reads each file's head.
void list_folder(FileBrowser& b) {
  b.listing.clear();
  b.listed_dir = b.dir;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(b.dir, fs::directory_options::skip_permission_denied, ec)) {
    const auto name = e.path().filename().string();
    if (name.starts_with(".")) continue;
    std::error_code ec2;
    const bool dir = e.is_directory(ec2);
    if (dir || (b.save_mode && !b.save_document ? e.path().extension() == ".json" : is_openable(e.path())))
      b.listing.push_back({e.path(), dir});
  }
  std::sort(b.listing.begin(), b.listing.end(), [](auto& x, auto& y) {
    return x.directory != y.directory ? x.directory : x.path.filename() < y.path.filename();
  });
}

void set_folder(FileBrowser& b, const fs::path& dir) {
  b.dir = dir;
  ImGui::MarkIniSettingsDirty();  // the folder is remembered for the next run
}

}  // namespace

void draw_file_browser(Workbench& wb, GuiState& gui) {
  auto& b = gui.browser;
  if (!b.open) { b.listed_dir.clear(); return; }
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + vp->Size.x / 2, vp->Pos.y + vp->Size.y / 2), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(std::min(620.0f, vp->Size.x - 40), std::min(460.0f, vp->Size.y - 80)), ImGuiCond_Appearing);
  if (b.listed_dir.empty()) ImGui::SetNextWindowFocus();  // just opened
  if (!ImGui::Begin(!b.save_mode ? "Open" : b.save_document ? "Save deck as" : "Save session", &b.open, ImGuiWindowFlags_NoCollapse)) {
    ImGui::End();
    return;
  }
  if (b.listed_dir != b.dir) list_folder(b);
  if (ImGui::Button("..")) set_folder(b, b.dir.parent_path());
  ImGui::SameLine();
  if (ImGui::Button("Refresh")) list_folder(b);
  ImGui::SameLine();
  ImGui::TextWrapped("%s", b.dir.string().c_str());
  const bool offer = !b.save_mode && is_trajectory_file(b.filename);  // room for the attach offer below the list
  ImGui::BeginChild("files", ImVec2(0, -ImGui::GetFrameHeightWithSpacing() * (offer ? 3.7f : 2.2f)), true);
  std::optional<fs::path> enter;
  for (const auto& e : b.listing) {
    const auto name = e.path.filename().string();
    if (e.directory) {
      if (ImGui::Selectable((name + "/").c_str())) enter = e.path;
      continue;
    }
    const bool chosen = ImGui::Selectable(name.c_str(), b.filename == name, ImGuiSelectableFlags_AllowDoubleClick);
    note_item(gui, "browser." + name);
    if (chosen) {
      b.filename = name;
      if (!b.save_mode && ImGui::IsMouseDoubleClicked(0)) { gui.pending_opens.push_back(e.path); b.open = false; }
    }
  }
  if (b.listing.empty()) ImGui::TextDisabled("no file tessera reads in this folder");
  ImGui::EndChild();
  if (offer) trajectory_offer(wb, gui, b.dir / b.filename);
  if (enter) set_folder(b, *enter);
  ImGui::TextDisabled("decks (.bdf .dat .nas .k .key .inp), meshes, structures, trajectories, sessions");
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s", b.filename.c_str());
  ImGui::SetNextItemWidth(-ImGui::CalcTextSize("Cancel Open").x - 4 * ImGui::GetStyle().FramePadding.x - 2 * ImGui::GetStyle().ItemSpacing.x);
  if (ImGui::InputText("##name", buf, sizeof buf)) b.filename = buf;
  ImGui::SameLine();
  if (ImGui::Button(b.save_mode ? "Save" : "Open") && !b.filename.empty()) {
    fs::path p = b.dir / b.filename;
    if (b.save_mode && b.save_document) {
      auto& docs = wb.workspace(WorkspaceKind::fe).documents;
      auto* d = *b.save_document < docs.size() ? dynamic_cast<MeshDocument*>(docs[*b.save_document].get()) : nullptr;
      if (d) save_mesh(wb, gui, *d, p);
      else wb.log.error("the document to save was closed");
    } else if (b.save_mode) {
      try { wb.save_session(p); gui.status = "saved " + p.filename().string(); } catch (const Error& e) { wb.log.error(e.what()); }
    } else {
      gui.pending_opens.push_back(p);
    }
    b.open = false;
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) b.open = false;
  ImGui::End();
}

// [SECTION] timeline

void draw_timeline_panel(Workbench& wb, GuiState& gui, double dt_s) {
  if (wb.active_kind() != WorkspaceKind::mol) return;
  auto* doc = wb.active_document_as<MoleculeDocument>();
  TrajectoryPlayer* p = doc ? doc->player() : nullptr;
  if (!p) return;
  p->advance(dt_s);  // the player owns the clock
  auto& clock = p->clock();
  const int last = int(p->frame_count()) - 1;
  // Four rows (tile_panels reserves their height): transport, frame, playback options, alignment.
  begin_tiled(gui, "Timeline", gui.tiles.timeline, nullptr, ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoScrollbar);
  if (ImGui::Button("|<")) p->set_frame(0, +1);
  ImGui::SameLine();
  if (ImGui::Button("<")) p->set_frame(p->frame() > 0 ? p->frame() - 1 : 0, -1);
  ImGui::SameLine();
  if (ImGui::Button(clock.playing ? "Pause" : "Play")) clock.playing = !clock.playing;
  ImGui::SameLine();
  if (ImGui::Button(">")) p->set_frame(p->frame() + 1, +1);
  ImGui::SameLine();
  if (ImGui::Button(">|")) p->set_frame(std::size_t(std::max(last, 0)), -1);
  ImGui::SameLine();
  ImGui::Checkbox("Loop", &clock.loop);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(std::max(60.0f, ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize("fps").x - 8));
  ImGui::SliderFloat("fps", &clock.fps, 1.0f, 60.0f, "%.0f fps");
  int f = int(p->frame());
  char fmt[96];
  std::snprintf(fmt, sizeof fmt, "frame %%d / %d, t = %.2f ps", last + 1, p->time_ps());
  ImGui::SetNextItemWidth(-1);
  if (ImGui::SliderInt("##frame", &f, 0, std::max(last, 0), fmt)) p->set_frame(std::size_t(f), f < int(p->frame()) ? -1 : +1);
  ImGui::Checkbox("Interpolate", &clock.interpolate);
  ImGui::SameLine();
  bool whole = p->make_whole();
  if (ImGui::Checkbox("Make whole", &whole)) p->set_make_whole(whole);
  ImGui::SetNextItemWidth(-ImGui::CalcTextSize("Align on").x - ImGui::GetStyle().ItemInnerSpacing.x - 2);
  validated_input(gui, "timeline.align", "Align on", p->alignment(), [&](const std::string& s) { p->set_alignment(s); });
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("fit every frame to the first on this selection; empty: off");
  ImGui::End();
}

void note_item(GuiState& gui, const std::string& name) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  gui.items[name] = {a.x, a.y, b.x, b.y};
}

// The job's progress bar and Cancel, while it is queued or running; false once it is gone.
bool job_progress(Workbench& wb, GuiState& gui, int& job, const std::string& key) {
  if (job == 0) return false;
  for (const auto& j : wb.jobs.jobs()) {
    if (j.id != job) continue;
    const float cancel_w = ImGui::CalcTextSize("Cancel").x + 2 * ImGui::GetStyle().FramePadding.x;
    char overlay[96];
    std::snprintf(overlay, sizeof overlay, "%s %.0f %%", j.running ? (j.stage.empty() ? "running" : j.stage.c_str()) : "queued",
                  100 * j.fraction);
    ImGui::ProgressBar(float(j.fraction), ImVec2(-cancel_w - ImGui::GetStyle().ItemSpacing.x, 0), overlay);
    note_item(gui, key + ".progress");
    ImGui::SameLine();
    if (ImGui::Button(("Cancel##" + key).c_str())) wb.jobs.cancel(j.id);
    note_item(gui, key + ".cancel");
    return true;
  }
  job = 0;
  return false;
}

namespace {

bool has_trajectory(Workbench& wb) {  // the timeline and trajectory analysis show for the current structure
  auto* m = wb.workspace(WorkspaceKind::mol).documents.empty() ? nullptr : dynamic_cast<MoleculeDocument*>(
      wb.workspace(WorkspaceKind::mol).documents[std::min(wb.workspace(WorkspaceKind::mol).current, wb.workspace(WorkspaceKind::mol).documents.size() - 1)].get());
  return m && m->has_trajectory();
}

bool has_visible_mesh(Workbench& wb) {
  for (auto& d : wb.workspace(WorkspaceKind::fe).documents)
    if (dynamic_cast<MeshDocument*>(d.get()) && d->visible) return true;
  return false;
}

}  // namespace

void draw_panels(Workbench& wb, GuiState& gui) {
  gui.items.clear();
  const bool fe = wb.active_kind() == WorkspaceKind::fe;
  const bool traj = !fe && has_trajectory(wb);
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  gui.tiles = tile_panels(gui.layout, vp->Pos, vp->Size, fe ? has_visible_mesh(wb) : traj, traj, gui.show_log);
  draw_main_menu(wb, gui);
  draw_timeline_panel(wb, gui, ImGui::GetIO().DeltaTime);
  draw_trajectory_analysis_panel(wb, gui);
  draw_workspace_panel(wb, gui);
  if (gui.show_repair) draw_repair_panel(wb, gui);
  else draw_quality_panel(wb, gui);
  draw_log_panel(wb, gui);
  draw_file_browser(wb, gui);
  draw_status_bar(wb, gui);
}

}  // namespace tessera::app
