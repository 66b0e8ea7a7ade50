// The layout as users keep it: an edge dragged resizes the tiles, View > Reset layout restores
// them, imgui.ini carries them (and the browser's folder) to the next run; dialogs are opaque.
#include <gtest/gtest.h>

#include "gui_driver.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;
using tessera::test::GuiDriver;
using tessera::test::window_rect;

TEST(GuiSettings, DraggingAPanelEdgeResizesTheTilesAndResetRestoresThem) {
  Workbench wb;
  GuiState gui;
  GuiDriver g(wb, gui, ImVec2(1280, 800));
  ImGui::GetIO().BackendFlags |= ImGuiBackendFlags_HasMouseCursors;  // as the GLFW backend: edges resize
  g.frames(3);
  const ImRect ws = window_rect("Workspace"), vp = window_rect("Viewport");
  const float y = (ws.Min.y + ws.Max.y) / 2;
  g.drag(ImVec2(ws.Max.x - 1, y), ImVec2(ws.Max.x + 79, y));
  g.frames(2);
  EXPECT_NEAR(window_rect("Workspace").GetWidth(), ws.GetWidth() + 80, 2.0f);
  EXPECT_NEAR(gui.layout.left_w, ws.GetWidth() + 80, 2.0f);
  EXPECT_NEAR(window_rect("Viewport").Min.x, vp.Min.x + 80, 2.0f) << "the viewport gives way, nothing overlaps";
  reset_layout(gui);
  g.frames(2);
  EXPECT_EQ(window_rect("Workspace").GetWidth(), ws.GetWidth());
  EXPECT_EQ(window_rect("Viewport").Min.x, vp.Min.x);
}

TEST(GuiSettings, LayoutLogAndBrowserFolderPersistThroughImguiIni) {
  std::string ini;
  const auto folder = test::shared_data("fe");
  {
    test::NullImGui imgui;
    GuiState gui;
    install_settings_handler(gui);
    gui.layout = {.left_w = 301, .right_w = 402, .bottom_h = 123};
    gui.show_log = false;
    gui.browser.dir = folder;
    imgui.frame([] {});
    ini = ImGui::SaveIniSettingsToMemory();
  }
  EXPECT_NE(ini.find("[Tessera][Workbench]"), std::string::npos) << ini;
  test::NullImGui imgui;
  GuiState gui;
  install_settings_handler(gui);
  ImGui::LoadIniSettingsFromMemory(ini.c_str(), ini.size());
  EXPECT_EQ(gui.layout.left_w, 301);
  EXPECT_EQ(gui.layout.right_w, 402);
  EXPECT_EQ(gui.layout.bottom_h, 123);
  EXPECT_FALSE(gui.show_log);
  EXPECT_EQ(gui.browser.dir, folder);
}

TEST(GuiSettings, DialogsAndPanelsAreOpaque) {
  test::NullImGui imgui;
  ImGui::StyleColorsDark();
  ASSERT_LT(ImGui::GetStyle().Colors[ImGuiCol_WindowBg].w, 1.0f) << "Dear ImGui's dark style is see-through";
  apply_workbench_style();
  for (ImGuiCol c : {ImGuiCol_WindowBg, ImGuiCol_PopupBg, ImGuiCol_ChildBg, ImGuiCol_MenuBarBg})
    EXPECT_EQ(ImGui::GetStyle().Colors[c].w, 1.0f) << ImGui::GetStyleColorName(c);
}
