// The app applies a relaxation as one undoable move: undo puts every node back bit for bit, redo
// brings the relaxed positions back; the Relax section draws without a GL context.
#include <gtest/gtest.h>

#include <filesystem>

#include "../../../src/app/gui/repair_sections.hpp"
#include "null_imgui.hpp"
#include "tessera/app/mesh_edits.hpp"
#include "tessera/app/workbench.hpp"
#include "tessera/fe/relax/relax.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;

TEST(RelaxUndo, UndoRestoresExactCoordinates) {
  const auto path = test::case_dir("relax_undo") / "w1000.dat";
  std::filesystem::copy_file(test::shared_data("fe/pynastran__W1000BOstat.dat"), path, std::filesystem::copy_options::overwrite_existing);
  Workbench wb;
  auto& doc = dynamic_cast<MeshDocument&>(wb.open(path));
  const std::vector<glm::dvec3> original(doc.model().node_positions().begin(), doc.model().node_positions().end());
  const fe::RelaxResult r = fe::relax(doc.model());
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_GT(r.nodes_moved_count, 100);
  move_nodes(wb.undo, doc, r.nodes, r.positions, "Relax");
  for (std::size_t k = 0; k < r.nodes.size(); ++k) EXPECT_EQ(doc.model().node_position(std::size_t(r.nodes[k])), r.positions[k]);
  wb.undo.undo();
  for (std::size_t v = 0; v < original.size(); ++v) ASSERT_EQ(doc.model().node_position(v), original[v]) << v;
  EXPECT_FALSE(doc.model().node_modified(std::size_t(r.nodes.front())));
  wb.undo.redo();
  for (std::size_t k = 0; k < r.nodes.size(); ++k) EXPECT_EQ(doc.model().node_position(std::size_t(r.nodes[k])), r.positions[k]);

  // The section draws (headless) for this document.
  test::NullImGui imgui;
  GuiState gui;
  for (int i = 0; i < 2; ++i) imgui.frame([&] { draw_relax_section(gui, wb, doc); });
}
