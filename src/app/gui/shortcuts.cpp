// Keyboard shortcuts of the workbench.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "tessera/app/panels.hpp"
#include "tessera/core/status.hpp"

namespace tessera::app {

void handle_shortcuts(Workbench& wb, GuiState& gui) {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  bool ctrl = io.KeyCtrl;
  if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_O)) gui.browser = {.open = true, .dir = gui.browser.dir};
  if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_S)) {
    if (wb.session_path.empty()) gui.browser = {.open = true, .save_mode = true, .dir = gui.browser.dir, .filename = "session.json"};
    else try { wb.save_session(wb.session_path); } catch (const Error& e) { wb.log.error(e.what()); }
  }
  if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_Z)) wb.undo.undo();
  if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_Y)) wb.undo.redo();
  if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_Q)) gui.request_quit = true;
  if (!ctrl && ImGui::IsKeyPressed(GLFW_KEY_F)) wb.fit_view();
  if (!ctrl && ImGui::IsKeyPressed(GLFW_KEY_O)) {
    wb.camera.projection = wb.camera.projection == Projection::orthographic ? Projection::perspective : Projection::orthographic;
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_F12)) gui.request_screenshot = true;
}

}  // namespace tessera::app
