// The Timeline under the viewport (Molecular workspace, a structure with a trajectory): transport,
// frame slider, playback options and alignment; the clock is the document's TrajectoryPlayer.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "tessera/app/molecule_document.hpp"
#include "tessera/app/panels.hpp"

namespace tessera::app {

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
  note_item(gui, "timeline.play");
  ImGui::SameLine();
  if (ImGui::Button(">")) p->set_frame(p->frame() + 1, +1);
  note_item(gui, "timeline.next");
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

}  // namespace tessera::app
