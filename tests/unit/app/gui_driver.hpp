#pragma once
// Drives the workbench's panels on ImGui's null backend with input, frame by frame, as a user
// would: mouse moves, button presses, drags with modifiers, key presses and typed text. ImGui 1.86
// (Debian) has no input event queue (io.AddMousePosEvent and friends came in 1.87): the driver
// sets io.MousePos / MouseDown / KeysDown / KeyCtrl... for a frame and queues characters with
// io.AddInputCharacter, as the GLFW backend of that version does.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <string>

#include "tessera/app/panels.hpp"
#include "null_imgui.hpp"

namespace tessera::test {

struct Mods {
  bool ctrl = false, shift = false, alt = false;
};

class GuiDriver {
 public:
  GuiDriver(app::Workbench& wb, app::GuiState& gui, ImVec2 display = ImVec2(1280, 800)) : wb_(wb), gui_(gui) {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = display;
    // The GLFW backend's key map: io.KeysDown is indexed by GLFW key codes.
    const std::pair<ImGuiKey, int> keys[] = {
        {ImGuiKey_Tab, GLFW_KEY_TAB}, {ImGuiKey_LeftArrow, GLFW_KEY_LEFT}, {ImGuiKey_RightArrow, GLFW_KEY_RIGHT},
        {ImGuiKey_UpArrow, GLFW_KEY_UP}, {ImGuiKey_DownArrow, GLFW_KEY_DOWN}, {ImGuiKey_PageUp, GLFW_KEY_PAGE_UP},
        {ImGuiKey_PageDown, GLFW_KEY_PAGE_DOWN}, {ImGuiKey_Home, GLFW_KEY_HOME}, {ImGuiKey_End, GLFW_KEY_END},
        {ImGuiKey_Insert, GLFW_KEY_INSERT}, {ImGuiKey_Delete, GLFW_KEY_DELETE}, {ImGuiKey_Backspace, GLFW_KEY_BACKSPACE},
        {ImGuiKey_Space, GLFW_KEY_SPACE}, {ImGuiKey_Enter, GLFW_KEY_ENTER}, {ImGuiKey_Escape, GLFW_KEY_ESCAPE},
        {ImGuiKey_KeyPadEnter, GLFW_KEY_KP_ENTER}, {ImGuiKey_A, GLFW_KEY_A}, {ImGuiKey_C, GLFW_KEY_C},
        {ImGuiKey_V, GLFW_KEY_V}, {ImGuiKey_X, GLFW_KEY_X}, {ImGuiKey_Y, GLFW_KEY_Y}, {ImGuiKey_Z, GLFW_KEY_Z}};
    for (auto [k, v] : keys) io.KeyMap[k] = v;
  }

  /// One frame of the workbench as the main loop runs it (shortcuts, panels, viewport), without GL.
  void frame() {
    imgui_.frame([&] {
      app::handle_shortcuts(wb_, gui_);
      app::draw_panels(wb_, gui_);
      app::update_pathlines(wb_);
      app::draw_viewport(wb_, gui_, [](int, int) { return ImTextureID(nullptr); });
    });
    wb_.jobs.poll();
    ImGui::GetIO().MouseWheel = 0;
  }
  void frames(int n) { for (int i = 0; i < n; ++i) frame(); }

  void mods(Mods m) {
    ImGuiIO& io = ImGui::GetIO();
    io.KeyCtrl = m.ctrl;
    io.KeyShift = m.shift;
    io.KeyAlt = m.alt;
    io.KeysDown[GLFW_KEY_LEFT_CONTROL] = m.ctrl;
    io.KeysDown[GLFW_KEY_LEFT_SHIFT] = m.shift;
    io.KeysDown[GLFW_KEY_LEFT_ALT] = m.alt;
  }
  void move_to(ImVec2 p) { ImGui::GetIO().MousePos = p; frame(); }
  void button(int b, bool down) { ImGui::GetIO().MouseDown[b] = down; frame(); }
  /// Press and release at `p`, then one more frame: panels drawn before the viewport show the result.
  void click(ImVec2 p, int b = 0) { move_to(p); button(b, true); button(b, false); frame(); }
  /// Press at `from`, move in `steps` frames to `to`, release there.
  void drag(ImVec2 from, ImVec2 to, int b = 0, Mods m = {}, int steps = 10) {
    mods(m);
    move_to(from);
    button(b, true);
    for (int i = 1; i <= steps; ++i) {
      const float t = float(i) / float(steps);
      move_to(ImVec2(from.x + (to.x - from.x) * t, from.y + (to.y - from.y) * t));
    }
    button(b, false);
    mods({});
    frame();
  }
  /// Key down for `held` frames, then up.
  void key(int glfw_key, Mods m = {}, int held = 1) {
    mods(m);
    ImGui::GetIO().KeysDown[glfw_key] = true;
    frames(held);
    ImGui::GetIO().KeysDown[glfw_key] = false;
    frame();
    mods({});
    frame();
  }
  /// Typed text: each character's key goes down (as on a keyboard) and its character is queued.
  void type(const std::string& text) {
    ImGuiIO& io = ImGui::GetIO();
    for (char c : text) {
      const int k = c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c;  // GLFW key codes of letters are upper-case ASCII
      if (k >= 0 && k < 512) io.KeysDown[k] = true;
      io.AddInputCharacter(static_cast<unsigned char>(c));
      frame();
      if (k >= 0 && k < 512) io.KeysDown[k] = false;
      frame();
    }
  }

  bool has(const std::string& item) const { return gui_.items.count(item) > 0; }
  ImVec2 center(const std::string& item) const {
    const auto& r = gui_.items.at(item);
    return ImVec2((r.x0 + r.x1) / 2, (r.y0 + r.y1) / 2);
  }
  app::GuiState::ItemRect rect(const std::string& item) const { return gui_.items.at(item); }

 private:
  NullImGui imgui_;
  app::Workbench& wb_;
  app::GuiState& gui_;
};

/// Screen rectangle of an ImGui window (by name) as last drawn.
inline ImRect window_rect(const char* name) {
  ImGuiWindow* w = ImGui::FindWindowByName(name);
  return w ? ImRect(w->Pos, ImVec2(w->Pos.x + w->Size.x, w->Pos.y + w->Size.y)) : ImRect();
}

}  // namespace tessera::test
