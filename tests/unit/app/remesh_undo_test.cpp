// Remeshing from the Repair panel on ImGui's null backend, then Ctrl+Z and Ctrl+Y: the
// remesh_before layer follows the undo entry. Undone, it draws nothing and its row in the layer
// tree says which remesh was undone; redone, it shows the old part again. With two parts remeshed
// in turn, undoing the second shows the first's old part; a layer the user removed stays removed.
#include <gtest/gtest.h>

#include "fe_test_meshes.hpp"
#include "gui_driver.hpp"
#include "imgui_text.hpp"
#include "tessera/app/layers/remesh_before_layer.hpp"
#include "tessera/app/layers/surface_layer.hpp"
#include "tessera/app/mesh_document.hpp"
#include "../../../src/app/gui/repair_state.hpp"

using namespace tessera;
using namespace tessera::app;
using tessera::test::GuiDriver;

namespace {

// Part 7: 10 x 6 unit quads (10 x 7 + 11 x 6 = 136 edges); part 8 beside it: 8 x 5 (93 edges).
std::shared_ptr<fe::FeModel> two_plates() {
  auto m = std::make_shared<fe::FeModel>(test::plate_of_quads(10, 6, 7));
  const std::int32_t part = m->add_part({.id = 8, .name = "second"});
  std::vector<std::int32_t> nodes;
  for (int j = 0; j <= 5; ++j)
    for (int i = 0; i <= 8; ++i) nodes.push_back(m->add_node({20.0 + i, double(j), 0.37}));
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 8; ++i) {
      const int a = j * 9 + i;
      m->add_shell({.corners = {nodes[a], nodes[a + 1], nodes[a + 10], nodes[a + 9]}, .part = part});
    }
  return m;
}

constexpr std::size_t part7_edges = 136, part8_edges = 93;

class RemeshUndo : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = two_plates();
    doc_ = &dynamic_cast<MeshDocument&>(wb_.add_document(std::make_unique<MeshDocument>(model_)));
    gui_.show_repair = true;
    gui_.layout.left_w = 800;  // the layer labels whole, not cut before the row's buttons
    repair_state(gui_).remesh.volume.voxel_size = 0.5;  // two voxels per element: quick, and room for quads
    g_.frames(3);
    for (const char* s : {"Feature_lines", "Warping_removal", "Relaxation", "Deviation_map", "Holes"}) g_.click(g_.center(std::string("repair.section.") + s));
    g_.click(g_.center("layers"));  // the layer tree open, as a user comparing before and after has it
  }

  // Selects an element of the part (index) and presses its Remesh button.
  void remesh(std::int32_t part) {
    doc_->set_selection({"selection", {}, {model_->part_shells(part).front()}, {}});
    g_.frames(2);
    ASSERT_TRUE(g_.has("repair.remesh.run"));
    const std::size_t entries = wb_.undo.size();
    g_.click(g_.center("repair.remesh.run"));
    wb_.jobs.wait_all();
    g_.frames(3);
    ASSERT_EQ(wb_.undo.size(), entries + 1) << "the remesh applied as one undo entry";
  }

  RemeshBeforeLayer* layer() { return doc_->layers().find_as<RemeshBeforeLayer>(); }
  std::size_t drawn_edges() {
    std::size_t n = 0;
    for (const LineData& l : layer()->batches().lines) n += l.segment_count();
    return n;
  }
  std::string tree() {
    g_.frames(2);
    return test::drawn_text("Workspace");
  }
  void undo() { g_.key(GLFW_KEY_Z, {.ctrl = true}); }
  void redo() { g_.key(GLFW_KEY_Y, {.ctrl = true}); }

  Workbench wb_;
  GuiState gui_;
  GuiDriver g_{wb_, gui_, ImVec2(2400, 2400)};
  std::shared_ptr<fe::FeModel> model_;
  MeshDocument* doc_ = nullptr;
};

}  // namespace

TEST_F(RemeshUndo, TheBeforeLayerIsEmptiedByUndoAndComesBackWithRedo) {
  const std::size_t shells = model_->shell_count();
  remesh(0);
  ASSERT_NE(layer(), nullptr);
  EXPECT_NE(model_->shell_count(), shells);
  layer()->set_visible(true);  // ticked: what it draws is what the view shows
  EXPECT_EQ(drawn_edges(), part7_edges);
  std::string t = tree();
  EXPECT_TRUE(test::shows(t, "part 7 before the remesh (136 edges)")) << t;

  undo();
  EXPECT_EQ(model_->shell_count(), shells) << "the remesh was undone";
  EXPECT_EQ(drawn_edges(), 0u) << "the layer draws the old part over itself after the undo";
  EXPECT_EQ(layer()->edge_count(), 0u);
  t = tree();
  EXPECT_FALSE(test::shows(t, "before the remesh (136 edges)")) << t;
  EXPECT_TRUE(test::shows(t, "the remesh of part 7 was undone")) << t;
  EXPECT_TRUE(layer()->visible()) << "undo changes what it shows, not the tick";

  redo();
  EXPECT_NE(model_->shell_count(), shells);
  EXPECT_EQ(drawn_edges(), part7_edges);
  t = tree();
  EXPECT_TRUE(test::shows(t, "part 7 before the remesh (136 edges)")) << t;
}

TEST_F(RemeshUndo, UndoingTheSecondRemeshShowsTheFirstsOldPart) {
  remesh(0);
  remesh(1);
  ASSERT_NE(layer(), nullptr);
  EXPECT_EQ(drawn_edges(), part8_edges);
  EXPECT_TRUE(test::shows(tree(), "part 8 before the remesh (93 edges)"));
  undo();
  EXPECT_EQ(drawn_edges(), part7_edges) << "part 7 is still remeshed";
  EXPECT_TRUE(test::shows(tree(), "part 7 before the remesh (136 edges)"));
  undo();
  EXPECT_EQ(drawn_edges(), 0u);
  EXPECT_TRUE(test::shows(tree(), "the remesh of part 7 was undone"));
  redo();
  redo();
  EXPECT_EQ(drawn_edges(), part8_edges);
  EXPECT_TRUE(test::shows(tree(), "part 8 before the remesh (93 edges)"));
}

TEST_F(RemeshUndo, ARemovedBeforeLayerStaysRemovedThroughUndoAndRedo) {
  remesh(0);
  for (std::size_t i = 0; i < doc_->layers().size(); ++i)
    if (&doc_->layers()[i] == layer()) doc_->layers().remove(i);
  ASSERT_EQ(layer(), nullptr);
  undo();
  redo();
  g_.frames(2);
  EXPECT_EQ(layer(), nullptr);
}

TEST_F(RemeshUndo, TheSelectionOfAReplacedPartKeepsThePartNotIndicesNamingOtherElements) {
  // Part 8's 40 elements are the model's last (indices 60..99). Remeshed at a coarse voxel the
  // part has fewer elements, so those indices would lie past the model's end (the view coloured
  // them: a write past its colour array) or, below it, name elements of another part. The part
  // stays selected instead, for the panels to act on.
  repair_state(gui_).remesh.volume.voxel_size = 2.0;
  const auto span = model_->part_shells(1);
  const std::vector<std::int32_t> part8(span.begin(), span.end());
  ASSERT_EQ(part8.size(), 40u);
  doc_->set_selection({"selection", {}, part8, {}});
  g_.frames(2);
  const std::size_t entries = wb_.undo.size();
  g_.click(g_.center("repair.remesh.run"));
  wb_.jobs.wait_all();
  g_.frames(3);
  ASSERT_EQ(wb_.undo.size(), entries + 1);
  ASSERT_LT(model_->shell_count(), 100u) << "the remesh has fewer elements: the old indices lie past the end";
  EXPECT_TRUE(doc_->selection().shells.empty());
  EXPECT_EQ(doc_->selection().parts, std::vector<std::int32_t>{1}) << "the part stays selected";
  auto* surface = doc_->layers().find_as<SurfaceLayer>();
  ASSERT_NE(surface, nullptr);
  EXPECT_EQ(surface->batches().meshes.size(), 1u);
  // Moving nodes keeps a selection: the elements are the same ones.
  doc_->set_selection({"selection", {}, {0, 1}, {}});
  const std::vector<std::int32_t> node{0};
  const std::vector<glm::dvec3> to{{0.0, 0.0, 0.1}};
  model_->apply_node_moves(node, to);
  EXPECT_EQ(doc_->selection().shells, (std::vector<std::int32_t>{0, 1}));
  undo();
  EXPECT_TRUE(doc_->selection().shells.empty()) << "the undo brings the old part's elements back: other indices";
  EXPECT_EQ(doc_->selection().parts, std::vector<std::int32_t>{0}) << "the part of the elements selected last";
}
