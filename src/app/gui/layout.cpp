// Tiled panel layout around the viewport, the workbench style, and the [Tessera] section of
// imgui.ini that keeps the layout and the file browser's folder between runs.
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "tessera/app/panels.hpp"

namespace tessera::app {

namespace fs = std::filesystem;

namespace {

float status_height() { return ImGui::GetFrameHeight() + 6; }

// Four rows: transport, frame slider, playback options, alignment (see draw_timeline_panel).
float timeline_height() {
  const ImGuiStyle& s = ImGui::GetStyle();
  return ImGui::GetFrameHeight() + 2 * s.WindowPadding.y + 4 * ImGui::GetFrameHeightWithSpacing() - s.ItemSpacing.y + 2;
}

}  // namespace

PanelTiles tile_panels(const PanelLayout& l, ImVec2 o, ImVec2 d, bool inspector, bool timeline, bool log) {
  const float top = ImGui::GetFrameHeight();  // main menu bar
  const float status = status_height();
  const float body_h = std::max(0.0f, d.y - top - status);
  float left = l.left_w > 0 ? l.left_w : std::clamp(0.22f * d.x, 200.0f, 340.0f);
  float right = !inspector ? 0.0f : l.right_w > 0 ? l.right_w : std::clamp(0.27f * d.x, 260.0f, 440.0f);
  // The viewport keeps at least 40 % of the width: the side columns give way in proportion.
  const float side_max = 0.6f * d.x;
  if (left + right > side_max) {
    const float k = side_max / (left + right);
    left *= k;
    right *= k;
  }
  const float tl = timeline ? timeline_height() : 0.0f;
  float bottom = !log ? 0.0f : l.bottom_h > 0 ? l.bottom_h : std::clamp(0.17f * d.y, 90.0f, 220.0f);
  // ... and at least half of the height.
  bottom = std::min(bottom, std::max(0.0f, body_h - tl - 0.5f * d.y));
  if (log) bottom = std::max(bottom, std::min(60.0f, std::max(0.0f, body_h - tl - 0.45f * d.y)));
  const float cx = o.x + left, cw = std::max(1.0f, d.x - left - right);
  const float vh = std::max(1.0f, body_h - tl - bottom);
  PanelTiles t;
  t.workspace = {ImVec2(o.x, o.y + top), ImVec2(left, body_h)};
  t.viewport = {ImVec2(cx, o.y + top), ImVec2(cw, vh)};
  if (inspector) t.inspector = {ImVec2(o.x + d.x - right, o.y + top), ImVec2(right, body_h)};
  if (timeline) t.timeline = {ImVec2(cx, o.y + top + vh), ImVec2(cw, tl)};
  if (log) t.log = {ImVec2(cx, o.y + top + vh + tl), ImVec2(cw, bottom)};
  t.status = {ImVec2(o.x, o.y + d.y - status), ImVec2(d.x, status)};
  return t;
}

bool begin_tiled(GuiState& gui, const char* name, const PanelRect& tile, bool* open, ImGuiWindowFlags flags) {
  ImGui::SetNextWindowPos(tile.pos, ImGuiCond_Always);
  ImGui::SetNextWindowSize(tile.size, ImGuiCond_Always);
  const bool shown = ImGui::Begin(name, open, flags | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus);
  // A drag of the panel's edge resized it this frame: that size becomes the layout's.
  const ImVec2 now = ImGui::GetWindowSize();
  auto adopt = [&](float& v, float was, float is) {
    if (std::abs(is - was) > 0.5f) { v = is; ImGui::MarkIniSettingsDirty(); }
  };
  if (&tile == &gui.tiles.workspace) adopt(gui.layout.left_w, tile.size.x, now.x);
  if (&tile == &gui.tiles.inspector) adopt(gui.layout.right_w, tile.size.x, now.x);
  if (&tile == &gui.tiles.log) adopt(gui.layout.bottom_h, tile.size.y, now.y);
  return shown;
}

void reset_layout(GuiState& gui) {
  gui.layout = {};
  gui.show_log = true;
  if (ImGui::GetCurrentContext()) ImGui::MarkIniSettingsDirty();
}

void apply_workbench_style() {
  ImGui::StyleColorsDark();
  ImGuiStyle& s = ImGui::GetStyle();
  // Opaque: a dialog over the view must not show the model through it.
  for (ImGuiCol c : {ImGuiCol_WindowBg, ImGuiCol_ChildBg, ImGuiCol_PopupBg, ImGuiCol_MenuBarBg, ImGuiCol_TitleBg,
                     ImGuiCol_TitleBgActive, ImGuiCol_TitleBgCollapsed})
    s.Colors[c].w = 1.0f;
  s.Colors[ImGuiCol_ChildBg] = s.Colors[ImGuiCol_WindowBg];
  s.WindowRounding = 0;
  s.WindowBorderSize = 1;
}

fs::path settings_file() {
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x) return fs::path(x) / "tessera" / "imgui.ini";
  if (const char* h = std::getenv("HOME"); h && *h) return fs::path(h) / ".config" / "tessera" / "imgui.ini";
  return {};
}

void install_settings_handler(GuiState& gui) {
  ImGuiSettingsHandler h;
  h.TypeName = "Tessera";
  h.TypeHash = ImHashStr("Tessera");
  h.UserData = &gui;
  h.ReadOpenFn = [](ImGuiContext*, ImGuiSettingsHandler*, const char* name) -> void* {
    return std::strcmp(name, "Workbench") == 0 ? reinterpret_cast<void*>(1) : nullptr;
  };
  h.ReadLineFn = [](ImGuiContext*, ImGuiSettingsHandler* handler, void*, const char* line) {
    auto& g = *static_cast<GuiState*>(handler->UserData);
    float v = 0;
    int i = 0;
    if (std::sscanf(line, "Left=%f", &v) == 1) g.layout.left_w = std::max(0.0f, v);
    else if (std::sscanf(line, "Right=%f", &v) == 1) g.layout.right_w = std::max(0.0f, v);
    else if (std::sscanf(line, "Bottom=%f", &v) == 1) g.layout.bottom_h = std::max(0.0f, v);
    else if (std::sscanf(line, "Log=%d", &i) == 1) g.show_log = i != 0;
    else if (std::strncmp(line, "BrowserDir=", 11) == 0) {
      std::error_code ec;
      const fs::path p = line + 11;
      if (fs::is_directory(p, ec)) g.browser.dir = p;  // a folder since removed: keep the current one
    }
  };
  h.WriteAllFn = [](ImGuiContext*, ImGuiSettingsHandler* handler, ImGuiTextBuffer* out) {
    const auto& g = *static_cast<const GuiState*>(handler->UserData);
    out->appendf("[Tessera][Workbench]\nLeft=%.0f\nRight=%.0f\nBottom=%.0f\nLog=%d\nBrowserDir=%s\n\n", g.layout.left_w,
                 g.layout.right_w, g.layout.bottom_h, g.show_log ? 1 : 0, g.browser.dir.string().c_str());
  };
  GImGui->SettingsHandlers.push_back(h);
}

}  // namespace tessera::app
