// Panel code on ImGui's null backend (no renderer, no platform): frames run with documents of both
// kinds loaded, and the workbench state the panels show is right.
#include <gtest/gtest.h>
#include <imgui.h>

#include "tessera/app/mesh_document.hpp"
#include "tessera/app/molecule_document.hpp"
#include "tessera/app/panels.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;

namespace {

struct NullImGui {
  NullImGui() {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(1280, 800);
    io.IniFilename = nullptr;
    unsigned char* px = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&px, &w, &h);  // builds the atlas; no texture upload needed
  }
  ~NullImGui() { ImGui::DestroyContext(); }
  void frame(Workbench& wb, GuiState& gui) {
    ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
    ImGui::NewFrame();
    draw_panels(wb, gui);
    ImGui::Render();
  }
};

}  // namespace

TEST(Panels, RunOnNullBackendWithBothWorkspaces) {
  NullImGui imgui;
  Workbench wb;
  GuiState gui;
  wb.open(test::shared_data("mol/pdb/1crn.pdb"));
  wb.open(test::shared_data("fe/pynastran__W1000BOstat.dat"));
  gui.browser.open = true;
  gui.browser.dir = test::shared_data("fe");
  for (int i = 0; i < 3; ++i) imgui.frame(wb, gui);
  wb.set_active(WorkspaceKind::mol);
  for (int i = 0; i < 3; ++i) imgui.frame(wb, gui);
  EXPECT_EQ(wb.workspace(WorkspaceKind::fe).documents.size(), 1u);
  EXPECT_EQ(wb.workspace(WorkspaceKind::mol).documents.size(), 1u);
  EXPECT_GT(ImGui::GetDrawData()->TotalVtxCount, 100);
}

TEST(Panels, OpenAsyncLoadsOffTheUiThreadAndReportsErrors) {
  Workbench wb;
  GuiState gui;
  open_async(wb, gui, test::shared_data("mol/pdb/1crn.pdb"));
  open_async(wb, gui, "/nonexistent/file.pdb");
  wb.jobs.wait_all();
  ASSERT_EQ(wb.workspace(WorkspaceKind::mol).documents.size(), 1u);
  EXPECT_EQ(wb.active_kind(), WorkspaceKind::mol);
  bool error_logged = false;
  for (const auto& e : wb.log.entries()) error_logged |= e.level == LogLevel::error && e.text.find("/nonexistent/file.pdb") != std::string::npos;
  EXPECT_TRUE(error_logged);
}

TEST(Panels, FileBrowserFilterListsWhatTesseraReads) {
  EXPECT_TRUE(is_openable("a/b.bdf"));
  EXPECT_TRUE(is_openable("x.pdb"));
  EXPECT_TRUE(is_openable("x.cif"));
  EXPECT_TRUE(is_openable("s.json"));
  EXPECT_TRUE(is_openable("m.off"));
  EXPECT_FALSE(is_openable("notes.txt"));
  EXPECT_FALSE(is_openable("image.png"));
}
