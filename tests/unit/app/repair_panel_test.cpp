// The Repair panel on ImGui's null backend, driven by clicks: feature counts as detected, Unwarp
// runs as a job and applies through one undo entry that restores every coordinate exactly, and a
// quad still warped is a click that selects it.
#include <gtest/gtest.h>
#include <imgui.h>

#include "fe_test_meshes.hpp"
#include "gui_driver.hpp"
#include "imgui_text.hpp"
#include "tessera/app/layers/features_layer.hpp"
#include "tessera/app/mesh_document.hpp"
#include "tessera/fe/features/features.hpp"
#include "tessera/fe/unwarp/unwarp.hpp"
#include "../../../src/app/gui/repair_state.hpp"

using namespace tessera;
using namespace tessera::app;
using tessera::test::GuiDriver;

namespace {

/// A bumpy grid (warped quads that flatten) plus a lone lifted quad far away (its four nodes are
/// corners: it stays warped, reported pinned).
std::shared_ptr<fe::FeModel> warped_model() {
  auto m = std::make_shared<fe::FeModel>(test::folded_grid(8, 6, 99, 0, [](int i, int j) { return (i * 7 + j * 3) % 5 == 0 ? 0.3 : 0.0; }));
  const std::int32_t a = m->add_node({50, 0, 0}), b = m->add_node({51, 0, 0}), c = m->add_node({51, 1, 0.7}), d = m->add_node({50, 1, 0});
  m->add_shell({.corners = {a, b, c, d}, .part = 0});
  return m;
}

}  // namespace

TEST(RepairPanel, UnwarpAppliesAsOneUndoableEditAndListsWhatRemains) {
  Workbench wb;
  GuiState gui;
  auto model = warped_model();
  const std::vector<glm::dvec3> original(model->node_positions().begin(), model->node_positions().end());
  std::vector<bool> was_modified;
  for (std::size_t n = 0; n < model->node_count(); ++n) was_modified.push_back(model->node_modified(n));
  auto& doc = dynamic_cast<MeshDocument&>(wb.add_document(std::make_unique<MeshDocument>(model)));
  gui.show_repair = true;
  repair_state(gui).unwarp.params.warping_limit = 10;
  GuiDriver g(wb, gui);
  g.frames(3);
  ASSERT_TRUE(g.has("repair.features.counts"));
  const fe::FeatureResult f = fe::detect_features(*model);
  const std::string text = test::drawn_text("Repair");
  EXPECT_TRUE(test::shows(text, std::to_string(f.line_count) + " lines, " + std::to_string(f.corner_count) + " corners")) << text;

  ASSERT_TRUE(g.has("repair.unwarp.run"));
  g.click(g.center("repair.unwarp.run"));
  wb.jobs.wait_all();
  g.frames(3);
  const auto& st = repair_state(gui).unwarp;
  ASSERT_TRUE(st.report) << st.message;
  EXPECT_GT(st.report->nodes_moved_count, 0);
  EXPECT_TRUE(doc.modified());
  int moved = 0;
  for (std::size_t n = 0; n < original.size(); ++n) moved += model->node_position(n) != original[n];
  EXPECT_EQ(moved, st.report->nodes_moved_count);
  const std::string report = test::drawn_text("Repair");
  EXPECT_TRUE(test::shows(report, std::to_string(st.report->nodes_moved_count) + " nodes moved")) << report;

  // The lone quad remains, pinned; its row selects it.
  ASSERT_EQ(st.report->remaining.size(), 1u);
  EXPECT_EQ(st.report->remaining[0].reason, fe::UnwarpRemain::pinned);
  ASSERT_TRUE(g.has("repair.unwarp.remaining.0"));
  g.click(g.center("repair.unwarp.remaining.0"));
  ASSERT_EQ(doc.selection().shells.size(), 1u);
  EXPECT_EQ(doc.selection().shells[0], std::int32_t(model->shell_count() - 1));
  ASSERT_TRUE(gui.pick);
  EXPECT_EQ(gui.pick->shell, std::int32_t(model->shell_count() - 1));

  // One undo puts every node back exactly.
  wb.undo.undo();
  for (std::size_t n = 0; n < original.size(); ++n) {
    EXPECT_EQ(model->node_position(n), original[n]) << "node " << n;
    EXPECT_EQ(model->node_modified(n), was_modified[n]) << "node " << n << ": the writer would see another edit state";
  }
}

TEST(RepairPanel, SelectionScopeWithNothingSelectedRunsNothing) {
  Workbench wb;
  GuiState gui;
  auto model = warped_model();
  wb.add_document(std::make_unique<MeshDocument>(model));
  gui.show_repair = true;
  repair_state(gui).unwarp.scope = RepairScope::selection;
  GuiDriver g(wb, gui);
  g.frames(2);
  g.click(g.center("repair.unwarp.run"));
  wb.jobs.wait_all();
  g.frames(2);
  EXPECT_EQ(repair_state(gui).unwarp.message, "nothing selected");
  EXPECT_FALSE(repair_state(gui).unwarp.report);
  EXPECT_FALSE(wb.undo.can_undo());
}

TEST(RepairPanel, FeatureLayerTogglesAndSavesItsCreaseAngle) {
  Workbench wb;
  GuiState gui;
  auto& doc = dynamic_cast<MeshDocument&>(wb.add_document(std::make_unique<MeshDocument>(std::make_shared<fe::FeModel>(test::box_of_quads(3)))));
  gui.show_repair = true;
  GuiDriver g(wb, gui);
  g.frames(2);
  EXPECT_TRUE(test::shows(test::drawn_text("Repair"), "12 lines, 8 corners"));
  Layer* l = doc.layers().find("features");
  ASSERT_NE(l, nullptr);
  EXPECT_FALSE(l->visible());
  g.click(g.center("repair.features.show"));
  EXPECT_TRUE(l->visible());
  // What the layer draws: the 12 box edges (3 segments each, green: creases) and 8 corner spheres.
  const LayerBatches& drawn = l->batches();
  ASSERT_EQ(drawn.lines.size(), 1u);
  EXPECT_EQ(drawn.lines[0].segment_count(), 36u);
  for (auto c : drawn.lines[0].colors) EXPECT_EQ(c, feature_edge_color(fe::feature_crease));
  ASSERT_EQ(drawn.spheres.size(), 1u);
  EXPECT_EQ(drawn.spheres[0].colors.size(), 8u);
  // The crease angle is the layer's setting: a session round trip keeps it.
  l->apply_settings({{"crease_angle", 95.0}});
  g.frames(2);
  EXPECT_TRUE(test::shows(test::drawn_text("Repair"), "0 lines, 0 corners"));
  EXPECT_EQ(l->settings()["crease_angle"].get<double>(), 95.0);
  EXPECT_EQ(l->batches().lines[0].segment_count(), 0u);
}
