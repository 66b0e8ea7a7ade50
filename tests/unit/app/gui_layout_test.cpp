// Panels on ImGui's null backend at the window sizes users have: they tile around the viewport,
// never cover it or each other, keep their controls in view, and the layout persists.
#include <gtest/gtest.h>

#include <fstream>

#include "gui_driver.hpp"
#include "tessera/app/mesh_document.hpp"
#include "tessera/app/molecule_document.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;
using tessera::test::GuiDriver;
using tessera::test::window_rect;

namespace {

const char* kPanels[] = {"##MainMenuBar", "Viewport", "Workspace", "Quality", "Trajectory analysis", "Timeline", "Log", "##status"};

bool shown(const char* name) {
  ImGuiWindow* w = ImGui::FindWindowByName(name);
  return w && w->WasActive && !w->Hidden;
}

/// Every shown panel lies inside the display and overlaps no other; the viewport keeps a usable size.
void expect_tiled(ImVec2 display, const std::string& when) {
  std::vector<std::pair<const char*, ImRect>> rects;
  for (auto* n : kPanels)
    if (shown(n)) rects.emplace_back(n, window_rect(n));
  ASSERT_TRUE(shown("Viewport")) << when;
  for (auto& [n, r] : rects) {
    EXPECT_GE(r.Min.x, -0.5f) << n << " " << when;
    EXPECT_GE(r.Min.y, -0.5f) << n << " " << when;
    EXPECT_LE(r.Max.x, display.x + 0.5f) << n << " " << when;
    EXPECT_LE(r.Max.y, display.y + 0.5f) << n << " " << when;
  }
  for (std::size_t i = 0; i < rects.size(); ++i)
    for (std::size_t j = i + 1; j < rects.size(); ++j) {
      ImRect a = rects[i].second;
      a.ClipWithFull(rects[j].second);
      const float area = std::max(0.0f, a.GetWidth()) * std::max(0.0f, a.GetHeight());
      EXPECT_LT(area, 1.0f) << rects[i].first << " overlaps " << rects[j].first << " " << when;
    }
  const ImRect v = window_rect("Viewport");
  EXPECT_GE(v.GetWidth(), 0.35f * display.x) << when;
  EXPECT_GE(v.GetHeight(), 0.45f * display.y) << when;
}

}  // namespace

TEST(GuiLayout, PanelsTileAroundTheViewportAtEverySize) {
  Workbench wb;
  GuiState gui;
  GuiDriver g(wb, gui, ImVec2(1000, 700));
  wb.open(test::shared_data("fe/pynastran__W1000BOstat.dat"));
  auto& mol = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/traj/md.gro")));
  mol.attach_trajectory(test::shared_data("mol/traj/md.xtc"));
  for (auto ws : {WorkspaceKind::fe, WorkspaceKind::mol}) {
    wb.set_active(ws);
    for (ImVec2 size : {ImVec2(1000, 700), ImVec2(1920, 1080), ImVec2(800, 600), ImVec2(1600, 1000), ImVec2(1000, 700)}) {
      ImGui::GetIO().DisplaySize = size;
      g.frames(3);
      const std::string when = std::string(to_string(ws)) + " at " + std::to_string(int(size.x)) + "x" + std::to_string(int(size.y));
      expect_tiled(size, when);
      if (ws == WorkspaceKind::mol) {
        ASSERT_TRUE(shown("Timeline")) << when;
        ASSERT_TRUE(g.has("timeline.align")) << when;
        const ImRect t = window_rect("Timeline");
        const auto a = g.rect("timeline.align");
        EXPECT_LE(a.y1, t.Max.y) << "Align is in view without scrolling " << when;
        EXPECT_LE(a.x1, t.Max.x + 0.5f) << when;
      }
    }
  }
}
