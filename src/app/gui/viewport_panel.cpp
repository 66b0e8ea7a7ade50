// The Viewport window: the 3D view as an ImGui image, and the mouse over it.
#include <imgui.h>

#include <cmath>
#include <cstdint>

#include "tessera/app/panels.hpp"

namespace tessera::app {

void draw_viewport(Workbench& wb, GuiState& gui, const std::function<ImTextureID(int, int)>& render) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float top = ImGui::GetFrameHeight(), bottom = ImGui::GetFrameHeight() + 6 + 160;
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + 320, vp->Pos.y + top), ImGuiCond_FirstUseEver);
  // The right column (380 px) is kept for the inspectors (Quality, Trajectory analysis).
  ImGui::SetNextWindowSize(ImVec2(vp->Size.x - 320 - 380, vp->Size.y - top - bottom), ImGuiCond_FirstUseEver);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::Begin("Viewport", nullptr, ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  ImVec2 size = ImGui::GetContentRegionAvail();
  int w = std::max(1, int(size.x)), h = std::max(1, int(size.y));
  wb.viewport_width = w;
  wb.viewport_height = h;
  ImTextureID tex = render(w, h);
  ImGui::Image(tex, size, ImVec2(0, 1), ImVec2(1, 0));
  note_item(gui, "viewport");
  const ImVec2 lo = ImGui::GetItemRectMin();
  ImGuiIO& io = ImGui::GetIO();
  auto ndc = [&](ImVec2 m) { return glm::dvec2(2.0 * (m.x - lo.x) / w - 1.0, 1.0 - 2.0 * (m.y - lo.y) / h); };
  const double aspect = double(w) / double(h);
  const bool selecting = io.KeyCtrl || io.KeyAlt;
  if (ImGui::IsItemHovered() && selecting && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) gui.lasso = {ndc(io.MousePos)};
  if (!gui.lasso.empty()) {
    if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      if (io.KeyAlt) gui.lasso.push_back(ndc(io.MousePos));
      else gui.lasso.resize(1), gui.lasso.push_back(ndc(io.MousePos));
      std::vector<ImVec2> pts;
      auto to_px = [&](glm::dvec2 p) { return ImVec2(lo.x + float((p.x + 1) * 0.5 * w), lo.y + float((1 - p.y) * 0.5 * h)); };
      if (io.KeyAlt) for (auto& p : gui.lasso) pts.push_back(to_px(p));
      else {
        auto a = gui.lasso.front(), b = gui.lasso.back();
        pts = {to_px(a), to_px({b.x, a.y}), to_px(b), to_px({a.x, b.y})};
      }
      ImGui::GetWindowDrawList()->AddPolyline(pts.data(), int(pts.size()), IM_COL32(0, 200, 255, 255), ImDrawFlags_Closed, 1.5f);
    } else {
      std::vector<glm::dvec2> poly = gui.lasso;
      if (poly.size() == 2) poly = {poly[0], {poly[1].x, poly[0].y}, poly[1], {poly[0].x, poly[1].y}};
      viewport_select(wb, gui, poly, aspect, io.KeyShift);
      gui.lasso.clear();
    }
  } else if (ImGui::IsItemHovered()) {
    if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) && io.MouseDragMaxDistanceSqr[ImGuiMouseButton_Left] < 9.0f) {
      auto p = ndc(io.MousePos);
      viewport_pick(wb, gui, p.x, p.y, aspect);
    }
    double dx = io.MouseDelta.x / double(h), dy = io.MouseDelta.y / double(h);
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left) && !io.KeyShift) wb.camera.orbit(dx, dy);
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Middle) || (ImGui::IsMouseDragging(ImGuiMouseButton_Left) && io.KeyShift))
      wb.camera.pan(dx, dy);
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Right)) wb.camera.zoom(std::exp(-dy * 2.0));
    if (io.MouseWheel != 0) wb.camera.zoom(std::pow(1.15, io.MouseWheel));
  }
  ImGui::End();
  ImGui::PopStyleVar();
}

}  // namespace tessera::app
