// Jobs in the window: the status bar (every job with progress and Cancel, else the last status
// message) and the progress row a panel shows for its own job.
#include <imgui.h>

#include <cstdio>

#include "tessera/app/panels.hpp"

namespace tessera::app {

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

}  // namespace tessera::app
