// Mesh edits through the undo stack on a real deck: the move lands in the model, the quality and
// the saved deck follow it, undo restores the file byte for byte, and a closed document's undo
// entries do nothing. Visible-only box selection skips what is hidden.
#include <gtest/gtest.h>

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>

#include "tessera/app/mesh_edits.hpp"
#include "tessera/app/picking/mesh_picking.hpp"
#include "tessera/app/workbench.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;

namespace {

std::filesystem::path copy_of_w1000(const std::string& name) {
  const auto dir = test::out_dir("mesh_edits");
  const auto p = dir / name;
  std::filesystem::copy_file(test::shared_data("fe/pynastran__W1000BOstat.dat"), p, std::filesystem::copy_options::overwrite_existing);
  return p;
}

}  // namespace

TEST(MeshEdits, MoveUndoRedoAndSaveOnARealDeck) {
  const auto path = copy_of_w1000("w1000_edit.dat");
  const std::string original = io::read_file(path);
  Workbench wb;
  auto& d = dynamic_cast<MeshDocument&>(wb.open(path));
  EXPECT_FALSE(d.modified());
  // Select the corners of the worst-warped element and lift them.
  const auto& w = d.require_quality().quality.field[fe::Metric::warping];
  const auto worst = std::size_t(std::max_element(w.begin(), w.end()) - w.begin());
  const double worst_before = w[worst];
  std::vector<std::int32_t> nodes;
  const auto c = d.model().shell_corners(worst);
  nodes.push_back(c[0]);
  const glm::dvec3 p0 = d.model().node_position(std::size_t(c[0]));
  move_nodes(wb.undo, d, nodes, {p0 + glm::dvec3(0, 0, 5)}, "Lift");
  EXPECT_EQ(wb.undo.undo_name(), "Lift");
  EXPECT_TRUE(d.modified());
  EXPECT_EQ(d.model().node_position(std::size_t(c[0])), p0 + glm::dvec3(0, 0, 5));
  EXPECT_NE(d.require_quality().quality.field[fe::Metric::warping][worst], worst_before);  // re-measured after the edit

  d.save(path);
  EXPECT_FALSE(d.modified());
  const auto moved = io::read_fe_model(path);
  EXPECT_NEAR(glm::length(moved.node_position(std::size_t(c[0])) - (p0 + glm::dvec3(0, 0, 5))), 0.0, 1e-6);
  EXPECT_NE(io::read_file(path), original);

  wb.undo.undo();
  EXPECT_EQ(d.model().node_position(std::size_t(c[0])), p0);
  EXPECT_TRUE(d.modified());
  EXPECT_EQ(d.require_quality().quality.field[fe::Metric::warping][worst], worst_before);
  d.save(path);
  EXPECT_TRUE(io::read_file(path) == original) << "an undone move writes the original card again";

  wb.undo.redo();
  EXPECT_EQ(d.model().node_position(std::size_t(c[0])), p0 + glm::dvec3(0, 0, 5));
}

TEST(MeshEdits, UndoEntriesOfAClosedDocumentChangeNothing) {
  Workbench wb;
  auto& a = dynamic_cast<MeshDocument&>(wb.open(copy_of_w1000("w1000_closed.dat")));
  const auto b_path = test::out_dir("mesh_edits") / "a101x_open.dat";
  std::filesystem::copy_file(test::shared_data("fe/pynastran__a101x.dat"), b_path, std::filesystem::copy_options::overwrite_existing);
  auto& b = dynamic_cast<MeshDocument&>(wb.open(b_path));
  const glm::dvec3 b0 = b.model().node_position(0);
  move_nodes(wb.undo, b, {0}, {b0 + glm::dvec3(0, 0, 1)}, "Lift B");
  move_nodes(wb.undo, a, {0}, {a.model().node_position(0) + glm::dvec3(0, 0, 5)}, "Lift A");
  const auto span = b.model().node_positions();
  const std::vector<glm::dvec3> b_state(span.begin(), span.end());
  const auto b_revision = b.model().revision();
  const std::weak_ptr<fe::FeModel> closed = a.model_ptr();
  wb.close(WorkspaceKind::fe, 0);
  ASSERT_EQ(wb.workspace(WorkspaceKind::fe).documents.size(), 1u);
  EXPECT_TRUE(closed.expired()) << "an undo entry keeps the closed model alive";
  auto b_unchanged = [&] {
    const auto now = b.model().node_positions();
    return b.model().revision() == b_revision && std::equal(now.begin(), now.end(), b_state.begin(), b_state.end());
  };
  // "Lift A" undone and redone: nothing anywhere moves, the stack still steps over it.
  wb.undo.undo();
  EXPECT_TRUE(b_unchanged());
  EXPECT_EQ(wb.undo.redo_name(), "Lift A");
  EXPECT_EQ(wb.undo.undo_name(), "Lift B");
  wb.undo.redo();
  EXPECT_TRUE(b_unchanged());
  EXPECT_FALSE(wb.undo.can_redo());
  // The live document's entry below it still works.
  wb.undo.undo();
  wb.undo.undo();
  EXPECT_EQ(b.model().node_position(0), b0);
  EXPECT_FALSE(wb.undo.can_undo());
}

TEST(MeshEdits, TranslateSelectionMovesNodesAndElementCornersOnce) {
  Workbench wb;
  auto& d = dynamic_cast<MeshDocument&>(wb.open(copy_of_w1000("w1000_translate.dat")));
  wb.camera().set_view(StandardView::front);
  wb.fit_view();
  const glm::dmat4 vp = wb.camera().proj(1.0) * wb.camera().view();
  const std::vector<glm::dvec2> tri = {{-1, -1}, {0, -1}, {-1, 1}};
  ASSERT_GT(select_in_polygon(d, tri, vp, true, false), 0u);
  const auto span = d.model().node_positions();
  const std::vector<glm::dvec3> before(span.begin(), span.end());
  const glm::dvec3 off(1.5, -2.0, 0.25);
  const std::size_t n = translate_selection(wb.undo, d, off);
  ASSERT_GT(n, 0u);
  std::size_t moved = 0;
  for (std::size_t v = 0; v < before.size(); ++v) {
    const glm::dvec3 delta = d.model().node_position(v) - before[v];
    if (delta == glm::dvec3(0.0)) continue;
    EXPECT_LT(glm::length(delta - off), 1e-9) << "node " << v;  // once, not once per element
    ++moved;
  }
  EXPECT_EQ(moved, n);
  wb.undo.undo();
  const auto after = d.model().node_positions();
  EXPECT_TRUE(std::equal(after.begin(), after.end(), before.begin(), before.end()));
  EXPECT_EQ(translate_selection(wb.undo, d, glm::dvec3(0.0)), 0u);
}

TEST(MeshEdits, VisibleOnlySelectionSkipsTheHiddenPlate) {
  // Two plates seen along -z; the front one is larger and covers the back one.
  const std::string deck =
      "BEGIN BULK\n"
      "GRID    1               -.5     -.5     0.\nGRID    2               1.      -.5     0.\n"
      "GRID    3               2.5     -.5     0.\nGRID    4               -.5     1.5     0.\n"
      "GRID    5               1.      1.5     0.\nGRID    6               2.5     1.5     0.\n"
      "GRID    11              0.      0.      -1.\nGRID    12              1.      0.      -1.\n"
      "GRID    13              2.      0.      -1.\nGRID    14              0.      1.      -1.\n"
      "GRID    15              1.      1.      -1.\nGRID    16              2.      1.      -1.\n"
      "CQUAD4  1       1       1       2       5       4\nCQUAD4  2       1       2       3       6       5\n"
      "CQUAD4  11      2       11      12      15      14\nCQUAD4  12      2       12      13      16      15\n"
      "ENDDATA\n";
  MeshDocument d(std::make_shared<fe::FeModel>(io::parse_fe_model(deck, io::FeFormat::nastran, "plates.bdf")));
  const glm::dmat4 vp = glm::ortho(-2.0, 2.0, -2.0, 2.0, 0.1, 10.0) * glm::lookAt(glm::dvec3(1, 0.5, 5), glm::dvec3(1, 0.5, 0), glm::dvec3(0, 1, 0));
  const std::vector<glm::dvec2> all = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  EXPECT_EQ(select_in_polygon(d, all, vp, false, false, false), 12u);
  EXPECT_EQ(select_in_polygon(d, all, vp, false, false, true), 6u);
  for (auto v : d.selection().nodes) EXPECT_LT(d.model().node_id(std::size_t(v)), 10);
  EXPECT_EQ(select_in_polygon(d, all, vp, true, false, true), 2u);
  for (auto s : d.selection().shells) EXPECT_LT(d.model().shell_id(std::size_t(s)), 10);
  // Hiding the front part reveals the back plate.
  d.set_parts({.hidden = {1}});
  EXPECT_EQ(select_in_polygon(d, all, vp, true, false, true), 2u);
  for (auto s : d.selection().shells) EXPECT_GT(d.model().shell_id(std::size_t(s)), 10);
}
