// The cartoon in the workspace tree, driven on ImGui's null backend: "+ cartoon" adds the layer,
// its entry opens on its settings and the counts of the last build, and the level of detail edits
// the layer (which then builds its geometry again).
#include <gtest/gtest.h>

#include "gui_driver.hpp"
#include "tessera/app/layers/cartoon_layer.hpp"
#include "tessera/app/molecule_document.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;
using test::GuiDriver;

TEST(CartoonPanel, AddOpenAndEditTheLevelOfDetail) {
  Workbench wb;
  GuiState gui;
  GuiDriver g(wb, gui);
  auto& d = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/pdb/1crn.pdb")));
  wb.fit_view();
  g.frames(3);
  ASSERT_TRUE(g.has("add_cartoon"));
  g.click(g.center("add_cartoon"));
  g.frames(2);
  auto* c = d.layers().find_as<CartoonLayer>();
  ASSERT_TRUE(c) << "+ cartoon added no layer";
  ASSERT_TRUE(g.has("cartoon0"));
  EXPECT_TRUE(g.has("rep0")) << "the atom representation keeps its item name";
  g.click(g.center("cartoon0"));
  ASSERT_TRUE(g.has("cartoon0.segments")) << "the entry opened on its settings";
  EXPECT_TRUE(g.has("cartoon0.counts"));
  EXPECT_TRUE(g.has("cartoon0.recompute"));
  (void)c->batches();
  const auto builds = c->stats().geometry_builds;
  const auto r = g.rect("cartoon0.segments");
  g.click(ImVec2(r.x0 + 10, (r.y0 + r.y1) / 2));  // into the number
  g.key(GLFW_KEY_A, {.ctrl = true});
  g.type("4");
  g.key(GLFW_KEY_ENTER);
  EXPECT_EQ(c->params().segments_per_section, 4);
  (void)c->batches();
  EXPECT_EQ(c->stats().geometry_builds, builds + 1);
}
