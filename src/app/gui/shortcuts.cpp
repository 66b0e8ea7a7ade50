// Keyboard shortcuts of the workbench. ImGui 1.86 repeats IsKeyPressed while a key is held unless
// told not to: every shortcut acts on the press only (holding Ctrl+S saves once).
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "tessera/app/panels.hpp"
#include "tessera/core/status.hpp"

namespace tessera::app {

void handle_shortcuts(Workbench& wb, GuiState& gui) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;  // typing goes to the field, its Ctrl+Z too
  auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  if (io.KeyCtrl) {
    if (pressed(GLFW_KEY_O)) gui.browser = {.open = true, .dir = gui.browser.dir};
    if (pressed(GLFW_KEY_S)) {
      if (wb.session_path.empty()) gui.browser = {.open = true, .save_mode = true, .dir = gui.browser.dir, .filename = "session.json"};
      else try { wb.save_session(wb.session_path); } catch (const Error& e) { wb.log.error(e.what()); }
    }
    if (pressed(GLFW_KEY_Z)) wb.undo.undo();
    if (pressed(GLFW_KEY_Y)) wb.undo.redo();
    if (pressed(GLFW_KEY_Q)) gui.request_quit = true;
    return;
  }
  if (pressed(GLFW_KEY_F12)) gui.request_screenshot = true;
  // Single keys: only while no widget holds the keyboard (an active slider, a field, a drag).
  if (io.WantCaptureKeyboard || io.KeyAlt) return;
  if (pressed(GLFW_KEY_F)) {
    wb.fit_view();
    gui.status = "view fitted (F)";
  }
  if (pressed(GLFW_KEY_O)) {
    const bool ortho = wb.camera().projection != Projection::orthographic;
    wb.camera().projection = ortho ? Projection::orthographic : Projection::perspective;
    gui.status = ortho ? "orthographic projection (O)" : "perspective projection (O)";
    wb.log.info(gui.status);
  }
}

}  // namespace tessera::app
