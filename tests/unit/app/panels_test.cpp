// Panel code on ImGui's null backend (no renderer, no platform): frames run with documents of both
// kinds loaded, and the workbench state the panels show is right.
#include <gtest/gtest.h>
#include <imgui.h>

#include "tessera/app/mesh_document.hpp"
#include "tessera/app/molecule_document.hpp"
#include "tessera/app/panels.hpp"
#include "null_imgui.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;


TEST(Panels, RunOnNullBackendWithBothWorkspaces) {
  test::NullImGui imgui;
  Workbench wb;
  GuiState gui;
  wb.open(test::shared_data("mol/pdb/1crn.pdb"));
  wb.open(test::shared_data("fe/pynastran__W1000BOstat.dat"));
  gui.browser.open = true;
  gui.browser.dir = test::shared_data("fe");
  for (int i = 0; i < 3; ++i) imgui.frame([&] { draw_panels(wb, gui); });
  wb.set_active(WorkspaceKind::mol);
  for (int i = 0; i < 3; ++i) imgui.frame([&] { draw_panels(wb, gui); });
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
