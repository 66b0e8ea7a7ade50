// The workbench driven by input on ImGui's null backend, frame by frame, the way a user meets it:
// dragging in the viewport, box selection, Move, undo and save, typing into fields, shortcuts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <fstream>

#include "gui_driver.hpp"
#include "tessera/app/mesh_document.hpp"
#include "tessera/app/picking/mesh_picking.hpp"
#include "tessera/app/molecule_document.hpp"
#include "tessera/io/atomic_file.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;
using tessera::test::GuiDriver;
using tessera::test::Mods;
using tessera::test::window_rect;

namespace {

const char* kW1000 = "fe/pynastran__W1000BOstat.dat";

MeshDocument& open_mesh(Workbench& wb, const std::filesystem::path& p) {
  auto& d = dynamic_cast<MeshDocument&>(wb.open(p));
  wb.fit_view();
  return d;
}

ImVec2 viewport_center(const GuiDriver& g) { return g.center("viewport"); }

/// Pixel of a world point in the viewport as drawn (independent of the selection code: the
/// camera's matrices and the viewport rectangle only).
bool to_pixel(const Workbench& wb, const GuiState::ItemRect& r, const glm::dvec3& w, ImVec2& out) {
  const double aspect = double(wb.viewport_width) / double(wb.viewport_height);
  const glm::dvec4 c = wb.camera().proj(aspect) * wb.camera().view() * glm::dvec4(w, 1.0);
  if (c.w <= 0) return false;
  const double nx = c.x / c.w, ny = c.y / c.w;
  out = ImVec2(r.x0 + float((nx + 1) * 0.5 * wb.viewport_width), r.y0 + float((1 - ny) * 0.5 * wb.viewport_height));
  return true;
}

glm::dvec3 centroid(const fe::FeModel& m, std::size_t s) {
  glm::dvec3 c(0.0);
  const auto k = m.shell_corners(s);
  for (int j = 0; j < m.shell_corner_count(s); ++j) c += m.node_position(std::size_t(k[j]));
  return c / double(m.shell_corner_count(s));
}

const char* kWindows[] = {"Viewport", "Workspace", "Quality", "Trajectory analysis", "Timeline", "Log", "##status"};

}  // namespace

// [SECTION] viewport (defect 1)

TEST(GuiInput, ViewportDragOrbitsTheCameraAndMovesNoWindow) {
  Workbench wb;
  GuiState gui;
  GuiDriver g(wb, gui);
  open_mesh(wb, test::shared_data(kW1000));
  g.frames(3);
  std::vector<ImRect> before;
  for (auto* w : kWindows) before.push_back(window_rect(w));
  const auto rot = wb.camera().rotation;
  const ImVec2 c = viewport_center(g);
  g.drag(c, ImVec2(c.x + 120, c.y + 50));
  const double angle = 2.0 * std::acos(std::min(1.0, std::abs(glm::dot(rot, wb.camera().rotation))));
  EXPECT_GT(angle, 0.2) << "a 130 px drag orbits the camera";
  for (std::size_t i = 0; i < std::size(kWindows); ++i) {
    const ImRect now = window_rect(kWindows[i]);
    EXPECT_EQ(now.Min.x, before[i].Min.x) << kWindows[i];
    EXPECT_EQ(now.Min.y, before[i].Min.y) << kWindows[i];
    EXPECT_EQ(now.Max.x, before[i].Max.x) << kWindows[i];
    EXPECT_EQ(now.Max.y, before[i].Max.y) << kWindows[i];
  }
}

TEST(GuiInput, CtrlDragSelectsTheElementsWhoseCentroidsTheBoxEncloses) {
  Workbench wb;
  GuiState gui;
  GuiDriver g(wb, gui);
  auto& d = open_mesh(wb, test::shared_data(kW1000));
  gui.select_visible_only = false;  // every centroid in the box, hidden or not
  g.frames(3);
  const ImVec2 c = viewport_center(g);
  const ImVec2 a(c.x - 90, c.y - 60), b(c.x + 70, c.y + 80);
  const auto cam = wb.camera();
  g.drag(a, b, 0, {.ctrl = true});
  EXPECT_EQ(wb.camera().rotation, cam.rotation) << "a box drag does not orbit";
  std::size_t expected = 0;
  const auto& m = d.model();
  const auto r = g.rect("viewport");
  for (std::size_t s = 0; s < m.shell_count(); ++s) {
    ImVec2 p;
    if (to_pixel(wb, r, centroid(m, s), p) && p.x >= a.x && p.x <= b.x && p.y >= a.y && p.y <= b.y) ++expected;
  }
  ASSERT_GT(expected, 50u);
  ASSERT_LT(expected, m.shell_count());
  EXPECT_EQ(d.selection().shells.size(), expected);
  EXPECT_NE(gui.status.find(std::to_string(expected) + " elements"), std::string::npos) << gui.status;
}

TEST(GuiInput, AltDragLassoSelectsWhatItEncloses) {
  Workbench wb;
  GuiState gui;
  GuiDriver g(wb, gui);
  auto& d = open_mesh(wb, test::shared_data(kW1000));
  gui.select_visible_only = false;
  g.frames(3);
  const ImVec2 c = viewport_center(g);
  // A triangle drawn as three strokes; the lasso closes itself.
  const ImVec2 p0(c.x - 100, c.y + 60), p1(c.x + 100, c.y + 60), p2(c.x, c.y - 100);
  g.mods({.alt = true});
  g.move_to(p0);
  g.button(0, true);
  for (auto [from, to] : {std::pair{p0, p1}, std::pair{p1, p2}})
    for (int i = 1; i <= 8; ++i) g.move_to(ImVec2(from.x + (to.x - from.x) * i / 8, from.y + (to.y - from.y) * i / 8));
  g.button(0, false);
  g.mods({});
  g.frame();
  auto inside = [&](ImVec2 p) {  // barycentric sign test on the triangle
    auto side = [](ImVec2 a, ImVec2 b, ImVec2 q) { return (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x); };
    const float s0 = side(p0, p1, p), s1 = side(p1, p2, p), s2 = side(p2, p0, p);
    return (s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0);
  };
  std::size_t expected = 0, near_edge = 0;
  const auto& m = d.model();
  for (std::size_t s = 0; s < m.shell_count(); ++s) {
    ImVec2 p;
    if (!to_pixel(wb, g.rect("viewport"), centroid(m, s), p)) continue;
    expected += inside(p);
    // Points within 2 px of an edge may fall either way (the lasso is sampled per frame).
    for (auto [e0, e1] : {std::pair{p0, p1}, std::pair{p1, p2}, std::pair{p2, p0}}) {
      const float len = std::hypot(e1.x - e0.x, e1.y - e0.y);
      const float dist = std::abs((e1.x - e0.x) * (p.y - e0.y) - (e1.y - e0.y) * (p.x - e0.x)) / len;
      if (dist < 2) { ++near_edge; break; }
    }
  }
  ASSERT_GT(expected, 20u);
  EXPECT_NEAR(double(d.selection().shells.size()), double(expected), double(near_edge));
}

TEST(GuiInput, MoveThenUndoThenSaveGivesTheOriginalBytes) {
  const auto dir = test::out_dir("gui_input");
  const auto path = dir / "W1000.dat";
  std::filesystem::copy_file(test::shared_data(kW1000), path, std::filesystem::copy_options::overwrite_existing);
  const std::string original = io::read_file(path);
  Workbench wb;
  GuiState gui;
  GuiDriver g(wb, gui);
  auto& d = open_mesh(wb, path);
  g.frames(3);
  const ImVec2 c = viewport_center(g);
  g.drag(ImVec2(c.x - 60, c.y - 60), ImVec2(c.x + 60, c.y + 60), 0, {.ctrl = true});
  ASSERT_GT(d.selection().shells.size(), 0u) << gui.status;
  gui.move_offset[0] = 5.0;
  g.frames(2);
  ASSERT_TRUE(g.has("quality.move")) << "the Move button is drawn";
  const auto node = std::size_t(d.model().shell_corners(std::size_t(d.selection().shells[0]))[0]);
  const glm::dvec3 before = d.model().node_position(node);
  g.click(g.center("quality.move"));
  EXPECT_EQ(d.model().node_position(node).x, before.x + 5.0) << "Move moved the selected corners";
  EXPECT_TRUE(wb.undo.can_undo());
  g.key(GLFW_KEY_Z, {.ctrl = true});
  EXPECT_EQ(d.model().node_position(node), before) << "Ctrl+Z undid the move";
  ASSERT_TRUE(g.has("mesh.save"));
  g.click(g.center("mesh.save"));
  EXPECT_TRUE(io::read_file(path) == original) << "the undone move saved the original bytes";
}

// [SECTION] keyboard (defects 4 and 13)

TEST(GuiInput, HoldingCtrlSSavesOnce) {
  Workbench wb;
  GuiState gui;
  GuiDriver g(wb, gui);
  wb.session_path = test::out_dir("gui_input") / "held.json";
  g.frames(2);
  g.key(GLFW_KEY_S, {.ctrl = true}, 90);  // 1.5 s at 60 fps: well past the key repeat delay
  int saves = 0;
  for (const auto& e : wb.log.entries()) saves += e.text.rfind("saved session", 0) == 0;
  EXPECT_EQ(saves, 1);
}

TEST(GuiInput, TypingIntoASelectionFieldChangesNoViewSetting) {
  Workbench wb;
  GuiState gui;
  GuiDriver g(wb, gui);
  auto& d = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/pdb/1crn.pdb")));
  wb.fit_view();
  g.frames(3);
  ASSERT_TRUE(g.has("rep0"));
  g.click(g.center("rep0"));
  ASSERT_TRUE(g.has("rep0.selection")) << "the representation opened";
  const auto r = g.rect("rep0.selection");
  g.click(ImVec2(r.x0 + 30, (r.y0 + r.y1) / 2));  // into the text, not onto the label
  for (int i = 0; i < 4; ++i) g.key(GLFW_KEY_BACKSPACE);
  for (int i = 0; i < 4; ++i) g.key(GLFW_KEY_DELETE);
  const auto cam = wb.camera();
  g.type("protein or water");  // o toggles orthographic, f fits, when they reach the shortcuts
  g.key(GLFW_KEY_ENTER);
  EXPECT_EQ(wb.camera().projection, cam.projection);
  EXPECT_EQ(wb.camera().distance, cam.distance);
  EXPECT_EQ(wb.camera().target, cam.target);
  EXPECT_EQ(d.atom_layers()[0]->representation().selection, "protein or water");
}

TEST(GuiInput, SingleKeyShortcutsWorkWhenNoFieldHasTheKeyboard) {
  Workbench wb;
  GuiState gui;
  GuiDriver g(wb, gui);
  wb.open(test::shared_data("mol/pdb/1crn.pdb"));
  g.frames(3);
  const auto p = wb.camera().projection;
  g.key(GLFW_KEY_O);
  EXPECT_NE(wb.camera().projection, p);
}

TEST(GuiInput, SingleKeyShortcutsWaitWhileAWidgetHoldsTheKeyboard) {
  Workbench wb;
  GuiState gui;
  GuiDriver g(wb, gui);
  wb.open(test::shared_data("mol/pdb/1crn.pdb"));
  g.frames(3);
  g.click(g.center("rep0"));
  ASSERT_TRUE(g.has("rep0.radius"));
  const auto p = wb.camera().projection;
  g.move_to(g.center("rep0.radius"));
  g.button(0, true);  // dragging the slider: it holds mouse and keyboard
  g.key(GLFW_KEY_O);
  g.button(0, false);
  EXPECT_EQ(wb.camera().projection, p) << "O reached the view while a slider was held";
}

// [SECTION] fields and representations (defects 9 and 11)

TEST(GuiInput, RepresentationStaysOpenAfterItsSelectionChanges) {
  Workbench wb;
  GuiState gui;
  GuiDriver g(wb, gui);
  auto& d = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/pdb/1crn.pdb")));
  g.frames(3);
  g.click(g.center("rep0"));
  ASSERT_TRUE(g.has("rep0.selection"));
  const auto r = g.rect("rep0.selection");
  g.click(ImVec2(r.x0 + 30, (r.y0 + r.y1) / 2));
  for (int i = 0; i < 4; ++i) g.key(GLFW_KEY_BACKSPACE);
  g.type("protein");
  g.key(GLFW_KEY_ENTER);
  ASSERT_EQ(d.atom_layers()[0]->representation().selection, "protein");
  g.frames(2);
  EXPECT_TRUE(g.has("rep0.selection")) << "the entry collapsed after its label changed";
}

TEST(GuiInput, BadSelectionKeepsTheTextAndShowsWhereItIsWrong) {
  Workbench wb;
  GuiState gui;
  GuiDriver g(wb, gui);
  auto& d = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/pdb/1crn.pdb")));
  g.frames(3);
  g.click(g.center("rep0"));
  const auto r = g.rect("rep0.selection");
  g.click(ImVec2(r.x0 + 30, (r.y0 + r.y1) / 2));
  for (int i = 0; i < 4; ++i) g.key(GLFW_KEY_BACKSPACE);
  g.type("protein and resname");
  g.key(GLFW_KEY_ENTER);
  g.frames(2);
  EXPECT_EQ(d.atom_layers()[0]->representation().selection, "all") << "the document keeps its valid selection";
  ASSERT_TRUE(gui.fields.count("rep0.selection"));
  const auto& f = gui.fields["rep0.selection"];
  EXPECT_EQ(f.text, "protein and resname") << "the typed text stays";
  EXPECT_FALSE(f.error.empty());
  EXPECT_GT(f.error_column, 12) << f.error;  // past "protein and "
  ASSERT_TRUE(g.has("rep0.selection.error")) << "the message is drawn under the field";
  EXPECT_GT(g.rect("rep0.selection.error").y0, g.rect("rep0.selection").y1 - 1);
  ASSERT_TRUE(g.has("rep0.selection.mark")) << "the column is marked in the field";
  const auto mark = g.rect("rep0.selection.mark");
  EXPECT_GT(mark.x0, g.rect("rep0.selection").x0 + ImGui::CalcTextSize("protein and").x);
}

// [SECTION] picking (defect 7)

TEST(GuiInput, PickedElementIsOutlinedAndItsInspectorIsInView) {
  Workbench wb;
  GuiState gui;
  GuiDriver g(wb, gui);
  auto& d = open_mesh(wb, test::shared_data(kW1000));
  g.frames(3);
  // Click on the pixel of an element's centroid, picked by a ray in the test's own terms.
  const auto& m = d.model();
  const auto r = g.rect("viewport");
  ImVec2 p;
  std::optional<MeshPick> expected;
  for (std::size_t s = 0; s < m.shell_count() && !expected; s += 97) {
    if (!to_pixel(wb, r, centroid(m, s), p)) continue;
    p = ImVec2(std::floor(p.x), std::floor(p.y));
    glm::dvec3 o, dir;
    const double aspect = double(wb.viewport_width) / wb.viewport_height;
    wb.camera().ray(2.0 * (p.x - r.x0) / wb.viewport_width - 1.0, 1.0 - 2.0 * (p.y - r.y0) / wb.viewport_height, aspect, o, dir);
    expected = pick(d, o, dir);
  }
  ASSERT_TRUE(expected);
  g.click(p);
  ASSERT_TRUE(gui.pick);
  EXPECT_EQ(gui.pick->shell, expected->shell);
  ASSERT_TRUE(g.has("viewport.pick")) << "the picked element is outlined in the viewport";
  const auto o = g.rect("viewport.pick");
  EXPECT_TRUE(o.x0 <= p.x + 1 && p.x - 1 <= o.x1 && o.y0 <= p.y + 1 && p.y - 1 <= o.y1) << "around the clicked pixel";
  EXPECT_TRUE(g.has("viewport.pick_node")) << "its nearest node is marked";
  ASSERT_TRUE(g.has("quality.pick"));
  const ImRect q = window_rect("Quality");
  EXPECT_LE(g.rect("quality.pick").y1, q.Max.y) << "the inspector is above the fold of its panel";
  EXPECT_GE(g.rect("quality.pick").y0, q.Min.y);
}
