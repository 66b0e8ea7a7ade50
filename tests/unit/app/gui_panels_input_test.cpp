// Analysis plots, the file browser, legibility and the layer tree, driven by input on ImGui's null
// backend.
#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <thread>

#include "fe_test_meshes.hpp"
#include "gui_driver.hpp"
#include "imgui_text.hpp"
#include "tessera/app/layers/quality_layer.hpp"
#include "tessera/app/layers/registry.hpp"
#include "tessera/app/mesh_document.hpp"
#include "tessera/app/molecule_document.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;
using tessera::test::GuiDriver;
using tessera::test::window_rect;

namespace {

MoleculeDocument& open_md(Workbench& wb) {
  auto& mol = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/traj/md.gro")));
  mol.attach_trajectory(test::shared_data("mol/traj/md.xtc"));
  wb.set_active(WorkspaceKind::mol);
  wb.fit_view();
  return mol;
}

bool tooltip_shown() {
  ImGuiWindow* w = ImGui::FindWindowByName("##Tooltip_00");
  return w && w->WasActive;
}

// A layer named far wider than any panel.
class LongLabelLayer final : public Layer {
 public:
  LongLabelLayer() : Layer("long_label") {}
  std::string label() const override { return "a layer whose label runs far past the right edge of the Workspace panel " + std::string(40, 'w'); }
  nlohmann::json settings() const override { return nlohmann::json::object(); }
  void apply_settings(const nlohmann::json&) override {}

 protected:
  std::uint64_t source_revision() const override { return 0; }
  void build(LayerBatches&) override {}
};

}  // namespace

// [SECTION] trajectory analysis (defect 3)

TEST(GuiAnalysis, RmsdPlotFillsThePanelReadsOutOnHoverAndAClickJumpsToThatFrame) {
  Workbench wb;
  GuiState gui;
  GuiDriver g(wb, gui);
  auto& mol = open_md(wb);
  g.frames(3);
  ASSERT_TRUE(g.has("analysis.rmsd"));
  g.click(g.center("analysis.rmsd"));
  wb.jobs.wait_all();
  g.frames(3);
  ASSERT_TRUE(gui.rmsd && gui.rmsd->size() == 51u);
  ASSERT_TRUE(g.has("analysis.rmsd_plot"));
  ImGuiWindow* w = ImGui::FindWindowByName("Trajectory analysis");
  ASSERT_TRUE(w);
  const auto plot = g.rect("analysis.rmsd_plot");
  EXPECT_GE(plot.x1 - plot.x0, 0.97f * w->WorkRect.GetWidth()) << "the plot spans the panel";
  EXPECT_GE(plot.y1 - plot.y0, 100.0f);
  ASSERT_TRUE(g.has("analysis.rmsd_plot.data")) << "the data area inside the axes";
  const auto data = g.rect("analysis.rmsd_plot.data");
  const ImVec2 at(data.x0 + (data.x1 - data.x0) * 30.0f / 50.0f, (data.y0 + data.y1) / 2);
  g.move_to(at);
  g.frame();
  EXPECT_TRUE(tooltip_shown()) << "hovering reads out the value";
  g.click(at);
  EXPECT_EQ(mol.player()->frame(), 30u) << "a click on the plot shows that frame";
}

TEST(GuiAnalysis, AJobShowsItsProgressAndCanBeCancelledInThePanel) {
  Workbench wb;
  GuiState gui;
  GuiDriver g(wb, gui);
  open_md(wb);
  g.frames(3);
  // Hold the one job thread so the RMSD job stays queued while the panel is looked at.
  std::atomic<bool> release{false};
  struct Release { std::atomic<bool>& r; ~Release() { r = true; } } guard{release};  // also when an assertion returns
  wb.jobs.submit("hold", [&](Progress&) { while (!release) std::this_thread::yield(); });
  g.click(g.center("analysis.rmsd"));
  g.frames(2);
  ASSERT_TRUE(g.has("analysis.progress")) << "the job's progress bar is in the panel";
  ASSERT_TRUE(g.has("analysis.cancel"));
  g.click(g.center("analysis.cancel"));
  release = true;
  wb.jobs.wait_all();
  g.frames(2);
  EXPECT_FALSE(gui.rmsd && !gui.rmsd->empty()) << "the cancelled job left no result";
  for (const auto& e : wb.log.entries()) EXPECT_NE(e.level, LogLevel::error) << e.text;
}

// [SECTION] file browser (defect 5)

TEST(GuiBrowser, ListsEveryReadableExtensionAndSniffsUnknownOnes) {
  for (const char* f : {"a.bdf", "a.nas", "a.k", "a.key", "a.dyn", "a.inp", "a.obj", "a.off", "a.ply", "a.stl", "a.pdb", "a.cif",
                        "a.gro", "a.pqr", "a.psf", "a.xtc", "a.trr", "a.dcd", "a.json"})
    EXPECT_TRUE(is_openable(f)) << f;
  EXPECT_TRUE(is_openable(test::shared_data("fe/pynastran__W1000BOstat.dat"))) << "a Nastran .dat deck";
  const auto dir = test::out_dir("gui_browser");
  std::ofstream(dir / "deck.txt") << "$ a deck with an odd name\nBEGIN BULK\nGRID,1,,0.,0.,0.\n";
  std::ofstream(dir / "notes.txt") << "meeting notes\nnothing to open here\n";
  EXPECT_TRUE(is_openable(dir / "deck.txt")) << "content sniffing";
  EXPECT_FALSE(is_openable(dir / "notes.txt"));
  EXPECT_FALSE(is_openable("image.png"));

  Workbench wb;
  GuiState gui;
  GuiDriver g(wb, gui);
  gui.browser.open = true;
  gui.browser.dir = test::shared_data("fe");
  g.frames(3);
  EXPECT_TRUE(g.has("browser.pynastran__W1000BOstat.dat")) << "the folder of .dat decks is not empty";
  EXPECT_TRUE(g.has("browser.pydyna__beer_can_mesh.k"));
}

// [SECTION] legibility (defects 12 and 14)

TEST(GuiLegibility, LabelsAndPartNamesAreNotClipped) {
  Workbench wb;
  GuiState gui;
  GuiDriver g(wb, gui, ImVec2(1000, 700));
  wb.open(test::shared_data("mol/pdb/1crn.pdb"));
  g.frames(3);
  g.click(g.center("rep0"));
  ImGuiWindow* w = ImGui::FindWindowByName("Workspace");
  ASSERT_TRUE(w);
  for (const char* item : {"rep0.selection", "rep0.radius"}) {
    ASSERT_TRUE(g.has(item)) << item;
    EXPECT_LE(g.rect(item).x1, w->InnerClipRect.Max.x + 0.5f) << item << ": its label is cut by the panel edge";
  }
  wb.open(test::shared_data("fe/pynastran__W1000BOstat.dat"));
  g.frames(3);
  ASSERT_TRUE(g.has("part0")) << "the parts are listed open";
  for (int p = 0; p < 14; ++p) {
    const std::string item = "part" + std::to_string(p);
    ASSERT_TRUE(g.has(item)) << item;
    EXPECT_LE(g.rect(item).x1, w->InnerClipRect.Max.x + 0.5f) << item << ": its name is cut";
  }
}

TEST(GuiLegibility, LegendEndsAreInsideTheirPanelAndRangeEndsAreNamed) {
  Workbench wb;
  GuiState gui;
  GuiDriver g(wb, gui, ImVec2(1000, 700));
  auto& d = dynamic_cast<MeshDocument&>(wb.open(test::shared_data("fe/pynastran__W1000BOstat.dat")));
  d.quality_colors().set_visible(true);
  g.frames(3);
  ImGuiWindow* q = ImGui::FindWindowByName("Quality");
  ASSERT_TRUE(q);
  for (const char* item : {"quality.legend.first", "quality.legend.last"}) {
    ASSERT_TRUE(g.has(item)) << item;
    EXPECT_GE(g.rect(item).x0, q->InnerClipRect.Min.x - 0.5f) << item;
    EXPECT_LE(g.rect(item).x1, q->InnerClipRect.Max.x + 0.5f) << item;
  }
  EXPECT_TRUE(g.has("quality.range_lo") && g.has("quality.range_hi")) << "both ends of the range carry a label";
}

TEST(GuiLegibility, RmsfColoursHaveALegend) {
  Workbench wb;
  GuiState gui;
  GuiDriver g(wb, gui);
  open_md(wb);
  g.frames(3);
  ASSERT_TRUE(g.has("analysis.rmsf"));
  g.click(g.center("analysis.rmsf"));
  wb.jobs.wait_all();
  g.frames(3);
  ASSERT_FALSE(gui.rmsf_per_residue.empty());
  EXPECT_TRUE(g.has("analysis.rmsf_legend"));
}

TEST(GuiLegibility, CountsUseTheSingularForOne) {
  Workbench wb;
  auto& d = wb.open(test::shared_data("mol/pdb/1crn.pdb"));
  const std::string s = d.summary();
  EXPECT_NE(s.find("1 chain,"), std::string::npos) << s;
  EXPECT_EQ(s.find("1 chains"), std::string::npos) << s;
}

// [SECTION] layer tree (scripted runs toggle layers by name)

TEST(GuiLayerTree, EachLayersTickIsNamedByItsTypeAndAClickShowsAndHidesIt) {
  Workbench wb;
  GuiState gui;
  GuiDriver g(wb, gui, ImVec2(1000, 700));
  auto& d = dynamic_cast<MeshDocument&>(wb.open(test::shared_data("fe/pynastran__W1000BOstat.dat")));
  g.frames(3);
  ASSERT_TRUE(g.has("layers"));
  EXPECT_FALSE(g.has("layers.surface.visible")) << "the layers node starts closed";
  g.click(g.center("layers"));
  for (std::size_t i = 0; i < d.layers().size(); ++i)
    EXPECT_TRUE(g.has("layers." + d.layers()[i].type() + ".visible")) << d.layers()[i].type();
  Layer* diagonals = d.layers().find("warp_diagonals");
  ASSERT_TRUE(diagonals);
  ASSERT_FALSE(diagonals->visible());
  g.click(g.center("layers.warp_diagonals.visible"));
  EXPECT_TRUE(diagonals->visible());
  g.click(g.center("layers.warp_diagonals.visible"));
  EXPECT_FALSE(diagonals->visible());
  // A second layer of a type has an id of its own; moving a layer of another type changes neither.
  Layer& second = d.layers().add(make_mesh_layer("warp_diagonals", d));
  second.set_visible(false);
  d.layers().move(0, d.layers().size() - 1);  // the surface to the top
  g.frames(2);
  ASSERT_TRUE(g.has("layers.warp_diagonals.2.visible"));
  g.click(g.center("layers.warp_diagonals.2.visible"));
  EXPECT_TRUE(second.visible());
  EXPECT_FALSE(diagonals->visible()) << "the first warp_diagonals layer keeps its id";
}

TEST(GuiLayerTree, ALongLabelIsCutBeforeItsRowsButtonsWhichStayInThePanel) {
  Workbench wb;
  GuiState gui;
  GuiDriver g(wb, gui, ImVec2(1400, 800));  // a Workspace panel of 308 px
  auto& d = dynamic_cast<MeshDocument&>(wb.add_document(std::make_unique<MeshDocument>(std::make_shared<fe::FeModel>(test::plate_of_quads(6, 4, 7)))));
  d.layers().add(std::make_unique<LongLabelLayer>());
  g.frames(3);
  g.click(g.center("layers"));
  ImGuiWindow* w = ImGui::FindWindowByName("Workspace");
  ASSERT_TRUE(w);
  EXPECT_LE(w->ContentSize.x, w->InnerClipRect.GetWidth() + 0.5f) << "nothing in the tree runs past the panel's edge";
  for (std::size_t i = 0; i < d.layers().size(); ++i) {
    const std::string row = "layers." + d.layers()[i].type();
    ASSERT_TRUE(g.has(row + ".visible")) << row;
    float left = g.rect(row + ".visible").x1;
    for (const char* b : {".up", ".down", ".remove"}) {
      ASSERT_TRUE(g.has(row + b)) << row << b;
      EXPECT_LE(g.rect(row + b).x1, w->InnerClipRect.Max.x + 0.5f) << row << b << " is past the panel's edge";
      EXPECT_GE(g.rect(row + b).x0, left) << row << b << " overlaps what is left of it";
      left = g.rect(row + b).x1;
    }
  }
  // The buttons of every row in one column at the right, whatever the label's length.
  EXPECT_EQ(g.rect("layers.long_label.remove").x1, g.rect("layers.surface.remove").x1);
  // The cut label says so and gives the whole label on hover.
  const std::string label = d.layers()[d.layers().size() - 1].label();
  const std::string tree = test::drawn_text("Workspace");
  EXPECT_FALSE(test::shows(tree, label)) << tree;
  EXPECT_TRUE(test::shows(tree, "a layer whose")) << tree;
  EXPECT_TRUE(test::shows(tree, "...")) << tree;
  const auto tick = g.rect("layers.long_label.visible"), up = g.rect("layers.long_label.up");
  g.move_to(ImVec2((tick.x1 + up.x0) / 2, (tick.y0 + tick.y1) / 2));
  g.frames(2);
  EXPECT_TRUE(tooltip_shown());
  EXPECT_TRUE(test::shows(test::drawn_text("##Tooltip"), label));
  // Its x is the one clicked, not the label under a long text.
  g.click(g.center("layers.long_label.remove"));
  EXPECT_EQ(d.layers().find("long_label"), nullptr);
}
