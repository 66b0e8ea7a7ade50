// Panel code on ImGui's null backend (no renderer, no platform): frames run with documents of both
// kinds loaded, and the text the panels drew (read back from the draw lists) is right.
#include <gtest/gtest.h>
#include <imgui.h>

#include <filesystem>
#include <fstream>

#include "tessera/app/mesh_document.hpp"
#include "tessera/app/molecule_document.hpp"
#include "tessera/app/panels.hpp"
#include "imgui_text.hpp"
#include "null_imgui.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;


// What the panels drew, read back from the draw lists: the workspace panel lists the active
// workspace's documents with their README counts, switching workspaces switches the list, the
// file browser lists what tessera reads and hides the rest, the log shows what was opened.
TEST(Panels, ShowTheActiveWorkspaceTheBrowserListingAndTheLog) {
  test::NullImGui imgui;
  Workbench wb;
  GuiState gui;
  wb.open(test::shared_data("mol/pdb/1crn.pdb"));
  wb.open(test::shared_data("fe/pynastran__W1000BOstat.dat"));
  const auto dir = test::out_dir("panels_browser");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "sub");
  for (const char* f : {"a.bdf", "b.pdb", "notes.txt", "image.png"}) std::ofstream(dir / f) << "x";
  gui.browser.open = true;
  gui.browser.dir = dir;
  for (int i = 0; i < 3; ++i) imgui.frame([&] { draw_panels(wb, gui); });
  const std::string fe_ws = test::drawn_text("Workspace");
  EXPECT_TRUE(test::shows(fe_ws, "pynastran__W1000BOstat.dat")) << fe_ws;
  EXPECT_TRUE(test::shows(fe_ws, "5740 shells (5641 quads, 99 triangles), 14 parts")) << fe_ws;
  EXPECT_FALSE(test::shows(fe_ws, "1crn.pdb")) << fe_ws;
  const std::string browser = test::drawn_text("Open");
  for (const char* listed : {"a.bdf", "b.pdb", "sub/"}) EXPECT_TRUE(test::shows(browser, listed)) << listed << " in " << browser;
  for (const char* hidden : {"notes.txt", "image.png"}) EXPECT_FALSE(test::shows(browser, hidden)) << hidden << " in " << browser;
  const std::string log = test::drawn_text("Log");
  EXPECT_TRUE(test::shows(log, "opened")) << log;
  EXPECT_TRUE(test::shows(log, "1crn.pdb")) << log;

  wb.set_active(WorkspaceKind::mol);
  for (int i = 0; i < 3; ++i) imgui.frame([&] { draw_panels(wb, gui); });
  const std::string mol_ws = test::drawn_text("Workspace");
  EXPECT_TRUE(test::shows(mol_ws, "1crn.pdb")) << mol_ws;
  EXPECT_TRUE(test::shows(mol_ws, "327 atoms, 46 residues, 1 chain,")) << mol_ws;
  EXPECT_FALSE(test::shows(mol_ws, "W1000BOstat")) << mol_ws;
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
