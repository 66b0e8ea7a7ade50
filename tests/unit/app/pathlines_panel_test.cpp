// The pathlines layer in the workspace tree, driven on ImGui's null backend as the main loop runs
// it (update_pathlines after the panels): "+ pathlines" on TEM-1 with its trajectory, a ROI
// missing its radius refused under the field with nothing started, a sphere of 8 Å at Ser70 OG
// extracted as a job (the oracle's 147 paths of 36 molecules, docs/pathlines.md) and its counts
// shown, then Clustered.
#include <gtest/gtest.h>

#include "gui_driver.hpp"
#include "imgui_text.hpp"
#include "tessera/app/layers/pathlines_layer.hpp"
#include "tessera/app/molecule_document.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;
using test::GuiDriver;

TEST(PathlinesPanel, ABadRoiIsRefusedAndAGoodOneExtractsAsAJob) {
  Workbench wb;
  GuiState gui;
  GuiDriver g(wb, gui);
  auto& d = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/traj/tem1/tem1_water_40ps.gro")));
  g.frames(3);
  EXPECT_FALSE(g.has("add_pathlines")) << "no trajectory, no pathlines";
  d.attach_trajectory(test::shared_data("mol/traj/tem1/tem1_water_40ps.xtc"));
  g.frames(2);
  ASSERT_TRUE(g.has("add_pathlines"));
  g.click(g.center("add_pathlines"));
  g.frames(2);
  auto* l = d.layers().find_as<PathlinesLayer>();
  ASSERT_TRUE(l) << "+ pathlines added no layer";
  ASSERT_TRUE(g.has("pathlines0"));
  g.click(g.center("pathlines0"));
  ASSERT_TRUE(g.has("pathlines0.roi")) << "the entry opened on its settings";
  auto type_roi = [&](const char* text) {
    const auto r = g.rect("pathlines0.roi");
    g.click(ImVec2(r.x0 + 10, (r.y0 + r.y1) / 2));
    g.key(GLFW_KEY_A, {.ctrl = true});
    g.type(text);
    g.key(GLFW_KEY_ENTER);
    g.frames(2);
  };
  type_roi("sphere 61.06 61.14 32.25");
  EXPECT_TRUE(g.has("pathlines0.roi.error"));
  EXPECT_NE(gui.fields["pathlines0.roi"].error.find("expected \"sphere x y z r\""), std::string::npos) << gui.fields["pathlines0.roi"].error;
  EXPECT_TRUE(l->representation().roi.empty());
  EXPECT_FALSE(l->extracting());
  EXPECT_TRUE(wb.jobs.jobs().empty());
  type_roi("sphere 61.06 61.14 32.25 8");
  EXPECT_FALSE(g.has("pathlines0.roi.error"));
  EXPECT_EQ(l->representation().roi, "sphere 61.06 61.14 32.25 8");
  EXPECT_TRUE(l->extracting()) << "Enter started the extraction";
  wb.jobs.wait_all();
  g.frames(2);
  EXPECT_FALSE(l->extracting());
  EXPECT_EQ(l->stats().path_count, 147u);
  EXPECT_EQ(l->stats().extractions, 1u);
  ASSERT_TRUE(g.has("pathlines0.counts"));
  std::string shown = test::drawn_text("Workspace");  // spaces are not drawn; wrapped lines joined
  std::erase(shown, '\n');
  EXPECT_NE(shown.find("147pathsof36molecules"), std::string::npos) << shown;
  g.click(g.center("pathlines0.clustered"));
  g.frames(1);
  EXPECT_EQ(l->representation().mode, PathlineMode::clustered);
  EXPECT_TRUE(g.has("pathlines0.slow_speed"));
  EXPECT_EQ(l->stats().extractions, 1u);
}
