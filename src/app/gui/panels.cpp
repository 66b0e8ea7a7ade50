// One frame of panels (draw_panels: the tiles, then each panel in its file of this folder) and the
// named items that tests and scripted runs click (note_item).
#include "tessera/app/panels.hpp"

#include <imgui.h>

#include <algorithm>

#include "tessera/app/mesh_document.hpp"
#include "tessera/app/molecule_document.hpp"

namespace tessera::app {

void note_item(GuiState& gui, const std::string& name) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  gui.items[name] = {a.x, a.y, b.x, b.y};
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
