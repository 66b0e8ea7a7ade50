// [SECTION] menu  [SECTION] workspace tree  [SECTION] log  [SECTION] status bar
#include "tessera/app/panels.hpp"

#include <imgui.h>

#include "tessera/app/mesh_document.hpp"
#include "tessera/app/molecule_document.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "tessera/io/input_file.hpp"

namespace tessera::app {

namespace fs = std::filesystem;

bool is_openable(const fs::path& p) {
  return p.extension() == ".json" || is_structure_file(p) || is_mesh_file(p);
}

void open_async(Workbench& wb, GuiState& gui, const fs::path& path) {
  if (path.extension() == ".json") {
    try {
      wb.load_session(path);
      gui.status = "loaded session " + path.filename().string();
    } catch (...) {  // library exceptions too, as one sentence naming the file (io/input_file.hpp)
      wb.log.error(io::user_message(std::current_exception(), path.string()));
    }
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
                   auto ws = std::string((*doc)->kind()) == "molecule" ? WorkspaceKind::mol : WorkspaceKind::fe;
                   bool first = wb.workspace(ws).documents.empty();
                   wb.log.info("opened " + path.string() + ": " + (*doc)->summary());
                   wb.workspace(ws).documents.push_back(std::move(*doc));
                   wb.set_active(ws);
                   if (first) wb.fit_view();
                   wb.recent_files.insert(wb.recent_files.begin(), fs::absolute(path));
                   gui.status = "opened " + path.filename().string();
                 });
}

// [SECTION] menu

void draw_main_menu(Workbench& wb, GuiState& gui) {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open...", "Ctrl+O")) gui.browser = {.open = true, .dir = gui.browser.dir};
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
      if (ImGui::MenuItem(name)) { wb.camera.set_view(v); wb.fit_view(); }
    bool ortho = wb.camera.projection == Projection::orthographic;
    if (ImGui::MenuItem("Orthographic", "O", &ortho)) wb.camera.projection = ortho ? Projection::orthographic : Projection::perspective;
    ImGui::MenuItem("Log", nullptr, &gui.show_log);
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

void mesh_tree(Workbench& wb, GuiState& gui, MeshDocument& d) {
  auto& rep = d.representation();
  bool changed = false;
  const char* shading[] = {"flat", "smooth"};
  int sh = rep.smooth ? 1 : 0;
  if (ImGui::Combo("Shading", &sh, shading, 2)) {
    rep.smooth = sh == 1;
    changed = true;
  }
  changed |= ImGui::Checkbox("Element edges", &rep.show_edges);
  int by = int(rep.color_by);
  const char* bys[] = {"uniform", "part", "metric"};  // MeshColorBy order
  if (ImGui::Combo("Colour by", &by, bys, 3)) {
    rep.color_by = MeshColorBy(by);
    changed = true;
  }
  if (ImGui::TreeNode("Parts")) {
    const auto& m = d.model();
    for (std::size_t p = 0; p < m.part_count(); ++p) {
      auto id = m.part(p).id;
      auto it = std::find(rep.hidden_parts.begin(), rep.hidden_parts.end(), id);
      bool shown = it == rep.hidden_parts.end();
      std::string label = "PID " + std::to_string(id) + (m.part(p).name.empty() ? "" : " " + m.part(p).name);
      if (ImGui::Checkbox(label.c_str(), &shown)) {
        if (shown) rep.hidden_parts.erase(it); else rep.hidden_parts.push_back(id);
        changed = true;
      }
      ImGui::SameLine();
      ImGui::PushID(int(p));
      bool isolated = rep.isolated_parts.size() == 1 && rep.isolated_parts[0] == id;
      if (ImGui::SmallButton(isolated ? "show all" : "isolate")) {
        rep.isolated_parts = isolated ? std::vector<std::int64_t>{} : std::vector<std::int64_t>{id};
        changed = true;
      }
      ImGui::PopID();
    }
    ImGui::TreePop();
  }
  if (ImGui::SmallButton(d.modified() ? "Save *" : "Save")) save_mesh(wb, gui, d, d.path);
  ImGui::SameLine();
  if (ImGui::SmallButton("Save as...")) {
    const auto& docs = wb.workspace(WorkspaceKind::fe).documents;
    for (std::size_t i = 0; i < docs.size(); ++i)
      if (docs[i].get() == &d)
        gui.browser = {.open = true, .save_mode = true, .save_document = i, .dir = d.path.parent_path(), .filename = d.path.filename().string()};
  }
  if (changed) d.mark_dirty();
}

void molecule_tree(Workbench& wb, MoleculeDocument& d) {
  bool changed = false;
  auto& reps = d.representations();
  for (std::size_t i = 0; i < reps.size(); ++i) {
    auto& r = reps[i];
    ImGui::PushID(int(i));
    std::string label = std::string(to_string(r.style)) + ": " + r.selection;
    if (ImGui::TreeNode(label.c_str())) {
      changed |= ImGui::Checkbox("Visible", &r.visible);
      int style = int(r.style);
      const char* styles[] = {"spacefill", "sas", "stick", "ball_and_stick", "lines"};
      if (ImGui::Combo("Style", &style, styles, 5)) {
        r.style = AtomStyle(style);
        changed = true;
      }
      char buf[256];
      std::snprintf(buf, sizeof buf, "%s", r.selection.c_str());
      if (ImGui::InputText("Selection", buf, sizeof buf, ImGuiInputTextFlags_EnterReturnsTrue)) {
        std::string old = r.selection;
        r.selection = buf;
        try { (void)d.selected_atoms(r); changed = true; }
        catch (const Error& e) { wb.log.error(e.what()); r.selection = old; }
      }
      const char* schemes[] = {"element", "chain", "residue_type", "secondary_structure", "b_factor", "charge", "index", "uniform", "per_atom (RMSF)"};
      int cs = int(r.color);  // mol::ColorScheme order
      if (ImGui::Combo("Colour", &cs, schemes, 9)) { r.color = mol::ColorScheme(cs); changed = true; }
      changed |= ImGui::SliderFloat("Radius scale", &r.radius_scale, 0.1f, 2.0f);
      if (r.style == AtomStyle::sas) changed |= ImGui::SliderFloat("Probe [A]", &r.probe_radius, 0.5f, 3.0f);
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
  if (ImGui::SmallButton("+ representation")) { reps.push_back({}); changed = true; }
  if (changed) d.mark_dirty();
}

}  // namespace

// Default layout: tree on the left, log along the bottom, viewport in the rest (see gui_main).
void draw_workspace_panel(Workbench& wb, GuiState& gui) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float top = ImGui::GetFrameHeight(), bottom = ImGui::GetFrameHeight() + 6;
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x, vp->Pos.y + top), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(320, vp->Size.y - top - bottom), ImGuiCond_FirstUseEver);
  ImGui::Begin("Workspace");
  int active = wb.active_kind() == WorkspaceKind::fe ? 0 : 1;
  if (ImGui::RadioButton("FE", active == 0)) wb.set_active(WorkspaceKind::fe);
  ImGui::SameLine();
  if (ImGui::RadioButton("Molecular", active == 1)) wb.set_active(WorkspaceKind::mol);
  ImGui::Separator();
  auto& docs = wb.active().documents;
  if (docs.empty()) ImGui::TextDisabled("Drop files here or use File > Open");
  std::optional<std::size_t> close;
  for (std::size_t i = 0; i < docs.size(); ++i) {
    auto& d = *docs[i];
    ImGui::PushID(int(i));
    ImGui::Checkbox("##visible", &d.visible);
    ImGui::SameLine();
    if (ImGui::TreeNodeEx(d.path.filename().string().c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
      ImGui::TextWrapped("%s", d.summary().c_str());
      if (auto* m = dynamic_cast<MeshDocument*>(&d)) mesh_tree(wb, gui, *m);
      if (auto* m = dynamic_cast<MoleculeDocument*>(&d)) molecule_tree(wb, *m);
      if (ImGui::SmallButton("Close")) close = i;
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
  if (close) wb.close(wb.active_kind(), *close);
  (void)gui;
  ImGui::End();
}

// [SECTION] log

void draw_log_panel(Workbench& wb, GuiState& gui) {
  if (!gui.show_log) return;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float bottom = ImGui::GetFrameHeight() + 6;
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + 320, vp->Pos.y + vp->Size.y - bottom - 160), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(vp->Size.x - 320, 160), ImGuiCond_FirstUseEver);
  ImGui::Begin("Log", &gui.show_log);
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
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float h = ImGui::GetFrameHeight() + 6;
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x, vp->Pos.y + vp->Size.y - h));
  ImGui::SetNextWindowSize(ImVec2(vp->Size.x, h));
  ImGui::Begin("##status", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing);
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

void draw_file_browser(Workbench& wb, GuiState& gui) {
  auto& b = gui.browser;
  if (!b.open) return;
  ImGui::SetNextWindowSize(ImVec2(560, 420), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin(!b.save_mode ? "Open" : b.save_document ? "Save deck as" : "Save session", &b.open)) { ImGui::End(); return; }
  ImGui::TextWrapped("%s", b.dir.string().c_str());
  if (ImGui::Button("..")) b.dir = b.dir.parent_path();
  ImGui::BeginChild("files", ImVec2(0, -ImGui::GetFrameHeightWithSpacing() * 1.5f), true);
  std::error_code ec;
  std::vector<fs::directory_entry> entries;
  for (const auto& e : fs::directory_iterator(b.dir, fs::directory_options::skip_permission_denied, ec)) entries.push_back(e);
  std::sort(entries.begin(), entries.end(), [](auto& x, auto& y) {
    return x.is_directory() != y.is_directory() ? x.is_directory() : x.path().filename() < y.path().filename();
  });
  for (const auto& e : entries) {
    const auto name = e.path().filename().string();
    if (name.starts_with(".")) continue;
    if (e.is_directory()) {
      if (ImGui::Selectable((name + "/").c_str())) b.dir = e.path();
    } else if (b.save_mode && !b.save_document ? e.path().extension() == ".json" : is_openable(e.path())) {
      if (ImGui::Selectable(name.c_str(), false, ImGuiSelectableFlags_AllowDoubleClick)) {
        if (b.save_mode) b.filename = name;
        else if (ImGui::IsMouseDoubleClicked(0)) { gui.pending_opens.push_back(e.path()); b.open = false; }
        else b.filename = name;
      }
    }
  }
  ImGui::EndChild();
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s", b.filename.c_str());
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
  ImGui::End();
}

// [SECTION] timeline

void draw_timeline_panel(Workbench& wb, GuiState& gui, double dt_s) {
  MoleculeDocument* doc = nullptr;
  for (auto& d : wb.workspace(WorkspaceKind::mol).documents)
    if (auto* m = dynamic_cast<MoleculeDocument*>(d.get()); m && m->has_trajectory()) { doc = m; break; }
  if (!doc || wb.active_kind() != WorkspaceKind::mol) return;
  const int last = int(doc->frame_count()) - 1;
  if (gui.playing && last > 0) {
    gui.play_accumulator += dt_s;
    const double step = 1.0 / std::max(0.1f, gui.play_fps);
    int next = int(doc->frame());
    while (gui.play_accumulator >= step) { gui.play_accumulator -= step; ++next; }
    if (next > last) { if (gui.loop) next = 0; else { next = last; gui.playing = false; } }
    if (gui.interpolate) doc->set_frame_interpolated(std::size_t(next), float(gui.play_accumulator / step));
    else doc->set_frame(std::size_t(next), +1);
  }
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + 340, vp->Pos.y + vp->Size.y - 250), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(620, 80), ImGuiCond_FirstUseEver);
  ImGui::Begin("Timeline");
  if (ImGui::Button("|<")) doc->set_frame(0, +1);
  ImGui::SameLine();
  if (ImGui::Button("<")) doc->set_frame(doc->frame() > 0 ? doc->frame() - 1 : 0, -1);
  ImGui::SameLine();
  if (ImGui::Button(gui.playing ? "Pause" : "Play")) gui.playing = !gui.playing;
  ImGui::SameLine();
  if (ImGui::Button(">")) doc->set_frame(doc->frame() + 1, +1);
  ImGui::SameLine();
  if (ImGui::Button(">|")) doc->set_frame(std::size_t(std::max(last, 0)), -1);
  ImGui::SameLine();
  ImGui::Checkbox("Loop", &gui.loop);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(100);
  ImGui::SliderFloat("fps", &gui.play_fps, 1.0f, 60.0f, "%.0f");
  int f = int(doc->frame());
  ImGui::SetNextItemWidth(-1);
  if (ImGui::SliderInt("##frame", &f, 0, std::max(last, 0), "frame %d")) doc->set_frame(std::size_t(f), f < int(doc->frame()) ? -1 : +1);
  ImGui::Text("frame %zu / %d, t = %.2f ps", doc->frame(), last + 1, doc->frame_time_ps());
  ImGui::SameLine();
  ImGui::Checkbox("Interpolate", &gui.interpolate);
  ImGui::SameLine();
  bool whole = doc->make_whole();
  if (ImGui::Checkbox("Make whole", &whole)) doc->set_make_whole(whole);
  char align[128];
  std::snprintf(align, sizeof align, "%s", doc->alignment().c_str());
  ImGui::SetNextItemWidth(200);
  if (ImGui::InputText("Align on (empty: off)", align, sizeof align, ImGuiInputTextFlags_EnterReturnsTrue)) {
    try { doc->set_alignment(align); } catch (const Error& e) { wb.log.error(e.what()); }
  }
  ImGui::End();
}

void draw_panels(Workbench& wb, GuiState& gui) {
  draw_main_menu(wb, gui);
  draw_timeline_panel(wb, gui, ImGui::GetIO().DeltaTime);
  draw_trajectory_analysis_panel(wb, gui);
  draw_workspace_panel(wb, gui);
  draw_quality_panel(wb, gui);
  draw_log_panel(wb, gui);
  draw_file_browser(wb, gui);
  draw_status_bar(wb, gui);
}

}  // namespace tessera::app
