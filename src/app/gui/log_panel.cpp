// The Log panel: every message of the workbench's log, coloured by level, scrolled to the newest.
#include <imgui.h>

#include "tessera/app/panels.hpp"

namespace tessera::app {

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

}  // namespace tessera::app
