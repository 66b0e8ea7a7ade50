// The main menu bar: File, Edit (undo and redo), View.
#include <imgui.h>

#include "tessera/app/panels.hpp"

namespace tessera::app {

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

}  // namespace tessera::app
