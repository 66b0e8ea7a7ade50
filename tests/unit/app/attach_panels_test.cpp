// Defect 2 in the panels (null backend): choosing a trajectory in the file browser offers it for
// the open structures it fits, or says why none does; a drop on a structure's tree row attaches
// the trajectory to that structure.
#include <gtest/gtest.h>
#include <imgui.h>

#include "tessera/app/molecule_document.hpp"
#include "tessera/app/panels.hpp"
#include "imgui_text.hpp"
#include "null_imgui.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;

TEST(AttachPanels, BrowserOffersATrajectoryForTheStructuresItFits) {
  test::NullImGui imgui;
  Workbench wb;
  GuiState gui;
  wb.open(test::shared_data("mol/pdb/1crn.pdb"));
  gui.browser.open = true;
  gui.browser.dir = test::shared_data("mol/traj");
  gui.browser.filename = "md.xtc";
  for (int i = 0; i < 2; ++i) imgui.frame([&] { draw_panels(wb, gui); });
  std::string shown = test::drawn_text("Open");
  EXPECT_TRUE(test::shows(shown, "md.xtc")) << shown;  // listed: trajectories are openable
  EXPECT_TRUE(test::shows(shown, "no open structure has that many (1crn.pdb: 327)")) << shown;
  EXPECT_FALSE(test::shows(shown, "Attach to")) << shown;

  wb.open(test::shared_data("mol/traj/md.gro"));
  gui.browser.probed.clear();  // a new structure: ask again
  for (int i = 0; i < 2; ++i) imgui.frame([&] { draw_panels(wb, gui); });
  shown = test::drawn_text("Open");
  EXPECT_TRUE(test::shows(shown, "Attach to md.")) << shown;  // (the descender of "g" is clipped in a small button)
  EXPECT_FALSE(test::shows(shown, "Attach to 1crn.pdb")) << shown;
}

TEST(AttachPanels, DropOnAMoleculeRowTargetsThatMolecule) {
  test::NullImGui imgui;
  Workbench wb;
  GuiState gui;
  wb.open(test::shared_data("mol/pdb/1crn.pdb"));
  wb.open(test::shared_data("mol/traj/md.gro"));
  for (int i = 0; i < 2; ++i) imgui.frame([&] { draw_panels(wb, gui); });
  ASSERT_EQ(gui.molecule_rows.size(), 2u);
  const auto& row = gui.molecule_rows[1];
  EXPECT_EQ(molecule_row_at(gui, (row.min + row.max) * 0.5f), std::optional<std::size_t>(1));
  EXPECT_EQ(molecule_row_at(gui, row.max + glm::vec2(2000.0f)), std::nullopt);
  open_async(wb, gui, test::shared_data("mol/traj/md.xtc"), row.molecule);
  wb.jobs.wait_all();
  auto& md = dynamic_cast<MoleculeDocument&>(*wb.workspace(WorkspaceKind::mol).documents[1]);
  ASSERT_TRUE(md.has_trajectory());
  EXPECT_FALSE(dynamic_cast<MoleculeDocument&>(*wb.workspace(WorkspaceKind::mol).documents[0]).has_trajectory());
}
