// The workbench under Xvfb driven by real X input events (xdotool): open W1000, orbit, box-select,
// Move, undo, save, and compare the saved deck with the original byte for byte; and the molecular
// workspace: RMSD computed and its plot clicked. The runs' screenshots are the ones in docs/
// (TESSERA_UPDATE_DOCS=1 copies them there).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "run_command.hpp"
#include "tessera/app/layers/remesh_before_layer.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/png.hpp"

using namespace tessera;
using namespace tessera::test;
using tessera::app::RemeshBeforeLayer;

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

CommandResult run_once(const std::string& mode, const std::filesystem::path& input, const std::filesystem::path& out, int w, int h,
                       const std::string& env);

CommandResult drive(const std::string& mode, const std::filesystem::path& input, const std::filesystem::path& out, int w, int h,
                    const std::string& env = "") {
  // xvfb-run -a can pick a display number another Xvfb takes at the same moment: try again then.
  for (int attempt = 0;; ++attempt) {
    auto r = run_once(mode, input, out, w, h, env);
    if (r.rc == 0 || attempt == 2 || slurp(out / "stderr.txt").find("cannot open a display") == std::string::npos) return r;
  }
}

// `env`: assignments for the script (VAR=value ...), before the command.
CommandResult run_once(const std::string& mode, const std::filesystem::path& input, const std::filesystem::path& out, int w, int h,
                       const std::string& env) {
  // Appended word by word (a chain of operator+ trips GCC 12's -Wrestrict, see shell_quoted).
  std::string cmd = env;
  cmd.append(env.empty() ? "" : " ").append("xvfb-run -a -s '-screen 0 1920x1080x24' bash");
  for (const std::string& word : {shell_quoted(source_dir("tests/e2e/gui/drive_workbench.sh").string()), mode, tessera_cmd(),
                                  shell_quoted(input.string()), shell_quoted(out.string()), std::to_string(w), std::to_string(h)})
    cmd.append(1, ' ').append(word);
  return run_command(cmd);
}

struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // window pixels, x1 and y1 excluded
  int area() const { return (x1 - x0) * (y1 - y0); }
};

// The script's "viewport rect x0 y0 x1 y1" step: where the 3D view is in the screenshots.
PixelRect viewport_rect(const std::string& steps) {
  std::smatch m;
  if (!std::regex_search(steps, m, std::regex("viewport rect ([0-9.]+) ([0-9.]+) ([0-9.]+) ([0-9.]+)"))) return {};
  return {int(std::stof(m[1])), int(std::stof(m[2])), int(std::stof(m[3])), int(std::stof(m[4]))};
}

bool near(const std::uint8_t* p, int r, int g, int b) { return std::abs(p[0] - r) <= 8 && std::abs(p[1] - g) <= 8 && std::abs(p[2] - b) <= 8; }

struct Change {
  int pixels = 0;    // of the rectangle, where a channel differs by more than 8 (the golden tests' tolerance)
  int in_color = 0;  // of those, the ones that are `color` in the second image
};

Change changed_pixels(const Image& a, const Image& b, const PixelRect& r, Rgba color) {
  Change c;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) {
      const std::uint8_t *p = a.pixel(x, y), *q = b.pixel(x, y);
      if (near(p, q[0], q[1], q[2])) continue;
      ++c.pixels;
      c.in_color += near(q, red(color), green(color), blue(color));
    }
  return c;
}

void update_docs(const std::filesystem::path& png, const std::string& name) {
  if (!std::getenv("TESSERA_UPDATE_DOCS")) return;
  std::filesystem::copy_file(png, source_dir("docs/" + name), std::filesystem::copy_options::overwrite_existing);
}

}  // namespace

TEST(GuiXdotool, BoxSelectMoveUndoSaveGivesTheOriginalDeck) {
  if (run_command("command -v xdotool && command -v xvfb-run").rc != 0) GTEST_SKIP() << "xdotool or xvfb-run missing (scripts/install-deps.sh)";
  for (auto [w, h] : {std::pair{1000, 700}, std::pair{1920, 1080}}) {
    const auto out = out_dir("gui_xdotool/fe_" + std::to_string(w));
    const auto deck = out / "W1000.dat";
    std::filesystem::copy_file(shared_data("fe/pynastran__W1000BOstat.dat"), deck, std::filesystem::copy_options::overwrite_existing);
    const std::string original = io::read_file(deck);
    auto r = drive("fe", deck, out, w, h);
    const std::string steps = slurp(out / "steps.txt"), log = slurp(out / "stderr.txt");
    ASSERT_EQ(r.rc, 0) << steps << "\n" << log << r.err;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(steps, m, std::regex("selected ([0-9]+) element"))) << steps;
    EXPECT_GT(std::stoi(m[1]), 0);
    ASSERT_TRUE(std::regex_search(steps, m, std::regex("moved ([0-9]+) node"))) << steps;
    EXPECT_GT(std::stoi(m[1]), 0) << "the move changed the model before the undo";
    EXPECT_NE(log.find("saved "), std::string::npos) << log;
    EXPECT_TRUE(io::read_file(deck) == original) << "move, undo, save wrote the original bytes";
    for (const char* shot : {"fe_selected.png", "fe_moved.png"}) {
      const Image img = io::read_png(out / shot);
      EXPECT_EQ(img.width, w) << shot;
      EXPECT_EQ(img.height, h) << shot;
    }
    if (w == 1000) update_docs(out / "fe_selected.png", "workbench_fe.png");
  }
}

// The Repair panel as a user meets it: Quality's button switches the column, Relax runs on the
// whole bracket as a job, the failing count falls, Ctrl+Z takes it back and Save writes the
// original bytes.
TEST(GuiXdotool, RelaxFromTheRepairPanelThenUndoSaveGivesTheOriginalDeck) {
  if (run_command("command -v xdotool && command -v xvfb-run").rc != 0) GTEST_SKIP() << "xdotool or xvfb-run missing (scripts/install-deps.sh)";
  const auto out = out_dir("gui_xdotool/repair");
  const auto deck = out / "W1000.dat";
  std::filesystem::copy_file(shared_data("fe/pynastran__W1000BOstat.dat"), deck, std::filesystem::copy_options::overwrite_existing);
  const std::string original = io::read_file(deck);
  auto r = drive("repair", deck, out, 1200, 800);
  const std::string steps = slurp(out / "steps.txt"), log = slurp(out / "stderr.txt");
  ASSERT_EQ(r.rc, 0) << steps << "\n" << log << r.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(steps, m, std::regex("Relax: ([0-9]+) nodes moved, failing ([0-9]+) -> ([0-9]+)"))) << steps;
  EXPECT_GT(std::stoi(m[1]), 0);
  EXPECT_LT(std::stoi(m[3]), std::stoi(m[2])) << "relaxation lowers the hard-failing element count of W1000";
  EXPECT_NE(log.find("saved "), std::string::npos) << log;
  EXPECT_TRUE(io::read_file(deck) == original) << "relax, undo, save wrote the original bytes";
  const Image img = io::read_png(out / "fe_relaxed.png");
  EXPECT_EQ(img.width, 1200);
  update_docs(out / "fe_relaxed.png", "workbench_repair.png");
}

TEST(GuiXdotool, TheHolesListFramesAHoleWhenClickedAndRejectsIt) {
  if (run_command("command -v xdotool && command -v xvfb-run").rc != 0) GTEST_SKIP() << "xdotool or xvfb-run missing (scripts/install-deps.sh)";
  const auto out = out_dir("gui_xdotool/holes");
  auto r = drive("holes", shared_data("fe/pynastran__W1000BOstat.dat"), out, 1200, 800);
  const std::string steps = slurp(out / "steps.txt"), log = slurp(out / "stderr.txt");
  ASSERT_EQ(r.rc, 0) << steps << "\n" << log << r.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(steps, m, std::regex("loop ([0-9]+): hole, ([0-9]+) nodes"))) << steps;
  EXPECT_EQ(std::stoi(m[2]), 8) << "W1000's holes are 8-node loops (docs/holes.md)";
  // Its reject button takes it off the 18 holes, a second click puts it back.
  EXPECT_TRUE(std::regex_search(steps, std::regex("rejected loop from node [0-9]+: 17 holes left"))) << steps;
  EXPECT_TRUE(std::regex_search(steps, std::regex("restored loop from node [0-9]+: 18 holes left"))) << steps;
  // Two neighbouring nodes box-selected in the view are a seed edge: the loop through it is the
  // clicked hole, 3rd in the list; two opposite ones split the hole (thesis §2.4.4).
  EXPECT_TRUE(std::regex_search(steps, std::regex("loop 3 runs through the selected edge: hole"))) << steps;
  EXPECT_TRUE(std::regex_search(steps, std::regex("loop [0-9]+ split into 2 sub-holes"))) << steps;
  // Fill: the 16 lightening holes; the two large openings refused (docs/holes.md), then undone.
  EXPECT_TRUE(std::regex_search(steps, std::regex("Fill holes: 16 filled, 2 not; [0-9]+ triangles, 0 quads"))) << steps;
  EXPECT_NE(log.find("not filled: front fill: the front cannot close"), std::string::npos) << log;
  // Weld at the default 1e-4: the 136 coincident nodes `tessera fe holes --weld 1e-4` finds too.
  EXPECT_TRUE(std::regex_search(steps, std::regex("welded 136 coincident nodes: [1-9][0-9]* shells changed"))) << steps;
  const Image img = io::read_png(out / "fe_holes.png");
  EXPECT_EQ(img.width, 1200);
  update_docs(out / "fe_holes.png", "workbench_holes.png");
  update_docs(out / "fe_filled.png", "workbench_fill.png");
  update_docs(out / "fe_hole_split.png", "workbench_hole_split.png");
}

// Remeshing in the window: the beer can's part under the view's centre, box-selected, replaced by
// the dual quads of its distance volume (docs/remesh.md), the old part shown over it from the layer
// tree and hidden again, then undone (the layer then shows nothing); then its volume shown.
TEST(GuiXdotool, RemeshThePartOfTheSelectionThenUndo) {
  if (run_command("command -v xdotool && command -v xvfb-run").rc != 0) GTEST_SKIP() << "xdotool or xvfb-run missing (scripts/install-deps.sh)";
  const auto out = out_dir("gui_xdotool/remesh");
  auto r = drive("remesh", source_dir("data/samples/beer_can_mesh.k"), out, 1200, 800);
  const std::string steps = slurp(out / "steps.txt"), log = slurp(out / "stderr.txt");
  ASSERT_EQ(r.rc, 0) << steps << "\n" << log << r.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(steps, m, std::regex("Remesh part [0-9]+: ([0-9]+) quads, ([0-9]+) triangles"))) << steps;
  EXPECT_GT(std::stoi(m[1]), 50 * std::stoi(m[2])) << "at least 98% quads (the issue's bar)";
  ASSERT_TRUE(std::regex_search(log, m, std::regex("the old mesh is the layer 'part [0-9]+ before the remesh \\(([0-9]+) edges\\)'"))) << log;
  const int old_edges = std::stoi(m[1]);
  EXPECT_NE(steps.find("undo"), std::string::npos);
  update_docs(out / "fe_remeshed.png", "workbench_remesh.png");
  // The remesh_before layer ticked in the layer tree draws the old part's edges over the new
  // quads: the view changes, and only to the layer's edge colour (nothing else is drawn anew);
  // unticked, the view is as it was.
  EXPECT_NE(steps.find("ticked remesh_before"), std::string::npos) << steps;
  const PixelRect view = viewport_rect(steps);
  ASSERT_GT(view.area(), 0) << steps;
  const Image hidden = io::read_png(out / "fe_remesh_layer_hidden.png"), shown = io::read_png(out / "fe_remesh_layer_shown.png"),
              again = io::read_png(out / "fe_remesh_layer_hidden_again.png");
  ASSERT_TRUE(hidden.width == 1200 && shown.width == 1200 && again.width == 1200 && hidden.height == 800);
  const Change drawn = changed_pixels(hidden, shown, view, RemeshBeforeLayer::edge_color);
  const Change left = changed_pixels(hidden, again, view, RemeshBeforeLayer::edge_color);
  std::printf("remesh_before: %d of %d view pixels changed when shown (%d in its colour), %d after hiding it again\n", drawn.pixels,
              view.area(), drawn.in_color, left.pixels);
  // At least a pixel per old edge (this VM: 14334 pixels for 2120 edges, 1.5 px wide).
  EXPECT_GT(drawn.pixels, old_edges) << "the old part's " << old_edges << " edges are drawn over the new mesh";
  EXPECT_GE(drawn.in_color * 100, drawn.pixels * 99) << "what changed is the old edges, in the layer's colour";
  EXPECT_LE(left.pixels, view.area() / 1000) << "unticked, the layer is gone from the view";
  update_docs(out / "fe_remesh_layer_shown.png", "workbench_remesh_before.png");
  // After Ctrl+Z the layer follows the model: ticked, it draws nothing (it drew the old edges over
  // the same old mesh before).
  EXPECT_NE(steps.find("ticked remesh_before after the undo"), std::string::npos) << steps;
  const Change undone = changed_pixels(io::read_png(out / "fe_remesh_undone_hidden.png"), io::read_png(out / "fe_remesh_undone_shown.png"), view,
                                       RemeshBeforeLayer::edge_color);
  std::printf("remesh_before after the undo: %d view pixels changed when ticked (%d in its colour)\n", undone.pixels, undone.in_color);
  EXPECT_LE(undone.pixels, view.area() / 1000) << "the undone remesh's old part is still drawn";
  // Show volume: the same part's distance volume as a layer (docs/remesh_volume_layer.md), its
  // figures in the log; the plate's open rim leaves voxels beyond it and invalid ones where the
  // mesh stops.
  ASSERT_TRUE(std::regex_search(steps, m, std::regex("Volume of part ([0-9]+): ([0-9]+) valid voxels, ([0-9]+) beyond the rim, ([0-9]+) invalid at the edge")))
      << steps;
  EXPECT_GT(std::stoi(m[2]), 0);
  EXPECT_GT(std::stoi(m[3]), 0);
  EXPECT_GT(std::stoi(m[4]), 0);
  EXPECT_EQ(io::read_png(out / "fe_volume.png").width, 1200);
  update_docs(out / "fe_volume.png", "workbench_remesh_volume.png");
}

namespace {

// The figures of the first "Remesh part" line of a window's log (quads -1: none).
struct LoggedRemesh {
  int quads = -1, trias = -1;
  double min_angle = 0, max_angle = 0;
};
LoggedRemesh logged_remesh(const std::string& log) {
  std::smatch m;
  LoggedRemesh r;
  if (std::regex_search(log, m, std::regex("Remesh part [0-9]+: ([0-9]+) quads, ([0-9]+) triangles; angles ([0-9.]+) \\.\\. ([0-9.]+) deg")))
    r = {std::stoi(m[1]), std::stoi(m[2]), std::stod(m[3]), std::stod(m[4])};
  return r;
}

// The window's remesh scenario (drive_workbench.sh) on `sample`, into test-out/gui_xdotool/`name`:
// the run ends well, and its log names the remesh's figures, at least 98% quads.
struct WindowRemesh {
  std::string steps, log;
  LoggedRemesh done;
};
void remesh_in_window(const char* sample, const char* name, WindowRemesh& w, const std::string& env = "") {
  const auto out = out_dir(std::string("gui_xdotool/") + name);
  auto r = drive("remesh", source_dir(sample), out, 1200, 800, env);
  w.steps = slurp(out / "steps.txt"), w.log = slurp(out / "stderr.txt");
  ASSERT_EQ(r.rc, 0) << w.steps << "\n" << w.log << r.err;
  w.done = logged_remesh(w.log);
  ASSERT_GE(w.done.quads, 0) << w.log;
  EXPECT_GE(w.done.quads, 49 * w.done.trias) << "at least 98% quads";
}

}  // namespace

// Remeshing a part with T-joints in the window: one wall of the ISat's part 7 with four brackets
// standing on it (data/samples/isat_wall_brackets.off), box-selected and remeshed sheet by sheet
// (docs/remesh.md, step 0): the log names the sheets and T-joint edges, and the joined mesh keeps
// the bars.
TEST(GuiXdotool, RemeshAWallWithBracketsJoinsItsSheets) {
  if (run_command("command -v xdotool && command -v xvfb-run").rc != 0) GTEST_SKIP() << "xdotool or xvfb-run missing (scripts/install-deps.sh)";
  WindowRemesh w;
  ASSERT_NO_FATAL_FAILURE(remesh_in_window("data/samples/isat_wall_brackets.off", "remesh_sheets", w));
  const std::string& log = w.log;
  const LoggedRemesh& done = w.done;
  std::smatch m;
  EXPECT_GE(done.min_angle, 30.0);
  EXPECT_LE(done.max_angle, 150.0);
  ASSERT_TRUE(std::regex_search(log, m, std::regex("([0-9]+) sheets at ([0-9]+) T-joint edges, remeshed one by one and joined"))) << log;
  EXPECT_EQ(m[1], "5") << "the wall and its four brackets";
  EXPECT_EQ(m[2], "20");
  EXPECT_NE(log.find("4 of 5 sheets between T-joints are too small or thin"), std::string::npos) << log;
}

// A part whose median edge loses a strip (W1000 part 1, data/samples/w1000_part1.off: a tab about
// a voxel wide) remeshed in the window: the log says the voxel was halved, the panel shows it,
// and the result covers the part at the shapes; it meets every quality bar.
TEST(GuiXdotool, RemeshAPartThatLosesAStripAtTheMedianEdgeHalvesTheVoxel) {
  if (run_command("command -v xdotool && command -v xvfb-run").rc != 0) GTEST_SKIP() << "xdotool or xvfb-run missing (scripts/install-deps.sh)";
  WindowRemesh w;
  ASSERT_NO_FATAL_FAILURE(remesh_in_window("data/samples/w1000_part1.off", "remesh_refine", w));
  const std::string& log = w.log;
  const LoggedRemesh& done = w.done;
  std::smatch m;
  EXPECT_LE(done.max_angle, 150.0);
  ASSERT_TRUE(std::regex_search(log, m, std::regex("median edge's voxel ([0-9.]+) the new mesh lost strips .*remeshed at half that voxel, ([0-9.]+)")))
      << log;
  EXPECT_NEAR(std::stod(m[1]), 12.98, 0.01);
  EXPECT_NEAR(std::stod(m[2]), 6.49, 0.01);
  EXPECT_EQ(log.find("strips narrower than about a voxel are lost"), std::string::npos) << "no lost-strip warning once refined\n" << log;
  EXPECT_NE(log.find("meets every quality bar"), std::string::npos) << log;
}

// A part that misses the boundary bar (ISat part 2, data/samples/isat_part2.off: a frame of strips
// whose floor's new rim cuts across a notch about two voxels wide near (-9.0, 13.9, -40), 0.65
// voxel off): "Show the boundary miss" frames that spot and the log gives its position.
TEST(GuiXdotool, AMissedBoundaryIsFramedByItsButton) {
  if (run_command("command -v xdotool && command -v xvfb-run").rc != 0) GTEST_SKIP() << "xdotool or xvfb-run missing (scripts/install-deps.sh)";
  WindowRemesh w;
  // A frame round an empty middle: a box over the whole view reaches its strips.
  ASSERT_NO_FATAL_FAILURE(remesh_in_window("data/samples/isat_part2.off", "remesh_show_miss", w, "SHOW_MISS=boundary SELECT_BOX=280,160"));
  const std::string& log = w.log;
  std::smatch m;
  EXPECT_TRUE(std::regex_search(log, std::regex("misses .*boundary [0-9.]+ > 0.5 voxel"))) << log;
  ASSERT_TRUE(std::regex_search(log, m, std::regex("framed the boundary miss at \\(([-0-9.]+), ([-0-9.]+), ([-0-9.]+)\\): ([0-9.]+) voxel"))) << log;
  EXPECT_NEAR(std::stod(m[1]), -9.0, 0.5);
  EXPECT_NEAR(std::stod(m[2]), 13.9, 0.5);
  EXPECT_NEAR(std::stod(m[3]), -40.0, 0.5);
  EXPECT_GT(std::stod(m[4]), 0.5);
}

// A part whose remesh on the grid at its corner keeps triangles (W1000 part 3,
// data/samples/w1000_part3.off: 92.7% quads) remeshed in the window: the grid tries keep a grid
// moved by half a voxel, which the log names, and the log says every quality bar is met.
TEST(GuiXdotool, RemeshAPartOnAGridMovedByHalfAVoxelMeetsEveryBar) {
  if (run_command("command -v xdotool && command -v xvfb-run").rc != 0) GTEST_SKIP() << "xdotool or xvfb-run missing (scripts/install-deps.sh)";
  // The part is two flanges with a gap at the centre of the view: a wide box reaches them.
  WindowRemesh w;
  ASSERT_NO_FATAL_FAILURE(remesh_in_window("data/samples/w1000_part3.off", "remesh_grid", w, "SELECT_BOX=290,20"));
  const std::string& log = w.log;
  const LoggedRemesh& done = w.done;
  EXPECT_GE(done.min_angle, 30.0);
  EXPECT_LE(done.max_angle, 150.0);
  EXPECT_TRUE(std::regex_search(log, std::regex("the voxel grid moved by \\([0-9.]+, [0-9.]+, [0-9.]+\\) voxels misses fewer quality bars"))) << log;
  EXPECT_NE(log.find("meets every quality bar"), std::string::npos) << log;
}

// Two dishes with flanges one element high standing on them (ISat part 46,
// data/samples/isat_part46.off) remeshed in the window: the triangles the round rims leave are
// merged with node moves and paired by strips across the flanges, so every quality bar is met.
TEST(GuiXdotool, RemeshTwoDishesWithFlangesMeetsEveryBar) {
  if (run_command("command -v xdotool && command -v xvfb-run").rc != 0) GTEST_SKIP() << "xdotool or xvfb-run missing (scripts/install-deps.sh)";
  WindowRemesh w;
  // The dishes lie left and right of the view's centre: a wide box reaches them.
  ASSERT_NO_FATAL_FAILURE(remesh_in_window("data/samples/isat_part46.off", "remesh_dishes", w, "SELECT_BOX=290,60"));
  const std::string& log = w.log;
  const LoggedRemesh& done = w.done;
  EXPECT_GE(done.min_angle, 30.0);
  EXPECT_LE(done.max_angle, 150.0);
  EXPECT_GE(double(done.quads) / double(done.quads + done.trias), 0.98) << log;
  EXPECT_TRUE(std::regex_search(log, std::regex("[0-9]+ sheets at [0-9]+ T-joint edges, remeshed one by one and joined"))) << log;
  EXPECT_NE(log.find("meets every quality bar"), std::string::npos) << log;
}

// A part holding one element twice (W1000 part 12, data/samples/w1000_part12.off) remeshed in the
// window: the log says the duplicate was remeshed as one surface, and every quality bar is met
// (with the duplicate, its T-joint lines gave a bubble and the rim 2.35 voxels off).
TEST(GuiXdotool, RemeshAPartWithADuplicateElementSaysSoAndMeetsEveryBar) {
  if (run_command("command -v xdotool && command -v xvfb-run").rc != 0) GTEST_SKIP() << "xdotool or xvfb-run missing (scripts/install-deps.sh)";
  WindowRemesh w;
  // A U of three strips round an empty middle: a box over the whole view reaches them.
  ASSERT_NO_FATAL_FAILURE(remesh_in_window("data/samples/w1000_part12.off", "remesh_duplicate", w, "SELECT_BOX=280,160"));
  const std::string& log = w.log;
  EXPECT_GE(w.done.min_angle, 30.0);
  EXPECT_LE(w.done.max_angle, 150.0);
  EXPECT_NE(log.find("1 element has the nodes of another element of the part (a duplicate)"), std::string::npos) << log;
  EXPECT_EQ(log.find("T-joint edges, remeshed one by one"), std::string::npos) << "one sheet\n" << log;
  EXPECT_NE(log.find("meets every quality bar"), std::string::npos) << log;
}

// The wingbox's airfoil skin (data/samples/wingbox_skin.off), whose trailing edge is a wedge of
// 15.5 degrees, remeshed in the window: the log says its fold's two sides were remeshed apart,
// and every quality bar is met (as one volume the wedge's last 6 mm were lost).
TEST(GuiXdotool, RemeshAPartThatFoldsBackOntoItselfKeepsItsTrailingEdge) {
  if (run_command("command -v xdotool && command -v xvfb-run").rc != 0) GTEST_SKIP() << "xdotool or xvfb-run missing (scripts/install-deps.sh)";
  WindowRemesh w;
  ASSERT_NO_FATAL_FAILURE(remesh_in_window("data/samples/wingbox_skin.off", "remesh_fold", w));
  const std::string& log = w.log;
  EXPECT_GE(w.done.min_angle, 30.0);
  EXPECT_LE(w.done.max_angle, 150.0);
  EXPECT_NE(log.find("the part folds back onto itself at 32 edges"), std::string::npos) << log;
  EXPECT_EQ(log.find("strips narrower than about a voxel are lost"), std::string::npos) << "nothing lost\n" << log;
  EXPECT_NE(log.find("meets every quality bar"), std::string::npos) << log;
}

// The shark, cut from a closed model by two planes, remeshed in the window: the slivers of its cut
// rims are no creases (the log says how many edges), and every quality bar is met.
TEST(GuiXdotool, RemeshTheSharkMeetsEveryBarAndLeavesItsSliversOutOfTheCreases) {
  if (run_command("command -v xdotool && command -v xvfb-run").rc != 0) GTEST_SKIP() << "xdotool or xvfb-run missing (scripts/install-deps.sh)";
  WindowRemesh w;
  const std::string shark = shared_data("fe/cgal__mech-holes-shark.off").string();
  ASSERT_NO_FATAL_FAILURE(remesh_in_window(shark.c_str(), "remesh_shark", w));
  const std::string& log = w.log;
  EXPECT_GE(w.done.min_angle, 30.0);
  EXPECT_LE(w.done.max_angle, 150.0);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(log, m, std::regex("([0-9]+) edges at slivers of the part are no creases"))) << log;
  EXPECT_EQ(m[1], "14");
  EXPECT_NE(log.find("meets every quality bar"), std::string::npos) << log;
}

TEST(GuiXdotool, RmsdPlotAppearsAndAClickShowsThatFrame) {
  if (run_command("command -v xdotool && command -v xvfb-run").rc != 0) GTEST_SKIP() << "xdotool or xvfb-run missing (scripts/install-deps.sh)";
  const auto out = out_dir("gui_xdotool/mol");
  auto r = drive("mol", source_dir("tests/sessions/tem1_rmsf.json"), out, 1000, 700);
  const std::string steps = slurp(out / "steps.txt"), log = slurp(out / "stderr.txt");
  ASSERT_EQ(r.rc, 0) << steps << "\n" << log << r.err;
  EXPECT_NE(steps.find("RMSD (protein and name CA) over 200 frames"), std::string::npos) << "the typed selection was used\n" << steps;
  EXPECT_EQ(log.find("projection (O)"), std::string::npos) << "the o typed into the selection reached the view\n" << log;
  const Image img = io::read_png(out / "mol_rmsd.png");
  EXPECT_EQ(img.width, 1000);
  update_docs(out / "mol_rmsd.png", "workbench_mol.png");
}

// The SES layer in the window: its entry in the layer tree opens on what it measured, the surface
// is drawn in residue-type colours, and it follows the trajectory (three frames on, the picture moves).
TEST(GuiXdotool, SesLayerShowsItsMeasuresAndFollowsTheTrajectory) {
  if (run_command("command -v xdotool && command -v xvfb-run").rc != 0) GTEST_SKIP() << "xdotool or xvfb-run missing (scripts/install-deps.sh)";
  const auto out = out_dir("gui_xdotool/ses");
  auto r = drive("ses", source_dir("tests/sessions/tem1_ses_frame100.json"), out, 1000, 700);
  const std::string steps = slurp(out / "steps.txt"), log = slurp(out / "stderr.txt");
  ASSERT_EQ(r.rc, 0) << steps << "\n" << log << r.err;
  const Image a = io::read_png(out / "ses_a.png"), b = io::read_png(out / "ses_b.png");
  const PixelRect view = viewport_rect(steps);
  ASSERT_GT(view.area(), 0) << steps;
  int green = 0;  // residue type: polar residues green
  for (int y = view.y0; y < view.y1; ++y)
    for (int x = view.x0; x < view.x1; ++x) {
      const std::uint8_t* p = a.pixel(x, y);
      green += p[1] > p[0] + 40 && p[1] > p[2] + 40;
    }
  EXPECT_GT(green, 2000) << "the SES in residue-type colours";
  EXPECT_GT(changed_pixels(a, b, view, pack_rgba(0, 0, 0)).pixels, 500) << "the surface follows the frames";
  update_docs(out / "ses_a.png", "workbench_ses.png");
}

// The haptics layer in the window (docs/haptics.md): Start runs the servo on the virtual device,
// holding its button (G) grabs the atom under the stylus, playing the trajectory drags it along
// (the force plot fills), releasing lets go, Stop reports the servo's rate.
TEST(GuiXdotool, HapticsGrabsAnAtomAndFeelsTheTrajectory) {
  if (run_command("command -v xdotool && command -v xvfb-run").rc != 0) GTEST_SKIP() << "xdotool or xvfb-run missing (scripts/install-deps.sh)";
  const auto out = out_dir("gui_xdotool/haptics");
  auto r = drive("haptics", source_dir("tests/sessions/tem1_haptics.json"), out, 1100, 760);
  const std::string steps = slurp(out / "steps.txt"), log = slurp(out / "stderr.txt");
  ASSERT_EQ(r.rc, 0) << steps << "\n" << log << r.err;
  EXPECT_NE(steps.find("haptics: grabbed SER 45 OG"), std::string::npos) << steps;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(log, m, std::regex("stopped after ([0-9]+) ticks: ([0-9]+) Hz"))) << log;
  EXPECT_GT(std::stoi(m[1]), 2000) << "the servo ran the whole time";
  EXPECT_GT(std::stoi(m[2]), 900) << "about 1 kHz (a loaded machine may lose some; docs/performance.md has the figures)";
  const Image start = io::read_png(out / "haptics_start.png"), a = io::read_png(out / "haptics_a.png"),
              b = io::read_png(out / "haptics_b.png");
  const PixelRect view = viewport_rect(steps);
  ASSERT_GT(view.area(), 0) << steps;
  int orange = 0;  // the stylus at the session's place, in front of Ser70 (later frames may hide it behind a helix)
  for (int y = view.y0; y < view.y1; ++y)
    for (int x = view.x0; x < view.x1; ++x) {
      const std::uint8_t* p = start.pixel(x, y);
      orange += p[0] > 180 && p[1] > 0.4 * p[0] && p[1] < 0.75 * p[0] && p[2] < 40;
    }
  EXPECT_GT(orange, 30) << "the stylus is drawn";
  EXPECT_GT(changed_pixels(a, b, view, pack_rgba(0, 0, 0)).pixels, 200) << "the trajectory moved on";
  update_docs(out / "haptics_a.png", "workbench_haptics.png");
}

// The pathlines layer in the window (docs/pathlines.md, "In the workbench"): "+ pathlines" on TEM-1,
// a ROI missing its radius is refused in red, a sphere of 8 Å around Ser70 OG runs the extraction
// job (the MDAnalysis oracle's 147 visits of 36 waters), direct mode draws the time map's red,
// yellow, cyan and blue over the grey cartoon, Clustered changes the picture to the green
// clusters and yellow-to-blue edges, and clustering values typed into the sliders change it again.
TEST(GuiXdotool, PathlinesLayerExtractsAndClustersTheWatersOfTem1) {
  if (run_command("command -v xdotool && command -v xvfb-run").rc != 0) GTEST_SKIP() << "xdotool or xvfb-run missing (scripts/install-deps.sh)";
  const auto out = out_dir("gui_xdotool/pathlines");
  auto r = drive("pathlines", source_dir("tests/sessions/tem1_cartoon_roi.json"), out, 1000, 700);
  const std::string steps = slurp(out / "steps.txt"), log = slurp(out / "stderr.txt");
  ASSERT_EQ(r.rc, 0) << steps << "\n" << log << r.err;
  EXPECT_NE(steps.find("bad ROI refused"), std::string::npos) << steps;
  EXPECT_NE(steps.find("pathlines: 147 paths of 36 molecules over 200 frames"), std::string::npos) << steps;
  const Image before = io::read_png(out / "pathlines_before.png"), direct = io::read_png(out / "pathlines_direct.png"),
              defaults = io::read_png(out / "pathlines_clustered_defaults.png"), clustered = io::read_png(out / "pathlines_clustered.png");
  const PixelRect view = viewport_rect(steps);
  ASSERT_GT(view.area(), 0) << steps;
  // Pixels of a hue (max - min channel > 80), by the time map's stops: red, yellow, cyan, blue.
  auto hue_count = [&](const Image& img, auto pred) {
    int n = 0;
    for (int y = view.y0; y < view.y1; ++y)
      for (int x = view.x0; x < view.x1; ++x) {
        const std::uint8_t* p = img.pixel(x, y);
        const int r = p[0], g = p[1], b = p[2];
        n += std::max({r, g, b}) - std::min({r, g, b}) > 80 && pred(r, g, b);
      }
    return n;
  };
  auto reddish = [](int r, int g, int b) { return r > g + 60 && r > b + 60; };
  auto yellowish = [](int r, int g, int b) { return r > b + 60 && g > b + 60 && std::abs(r - g) < 50; };
  auto cyanish = [](int r, int g, int b) { return g > r + 60 && b > r + 60 && std::abs(g - b) < 50; };
  auto blueish = [](int r, int g, int b) { return b > r + 60 && b > g + 60; };
  EXPECT_EQ(hue_count(before, reddish) + hue_count(before, blueish), 0) << "a grey cartoon before";
  for (auto* pred : {+reddish, +yellowish, +cyanish, +blueish}) EXPECT_GT(hue_count(direct, pred), 30);
  auto greenish = [](int r, int g, int b) { return g > r + 60 && g > b + 40; };
  EXPECT_GT(changed_pixels(direct, clustered, view, pack_rgba(0, 0, 0)).pixels, 500) << "clustered draws something else";
  EXPECT_GT(hue_count(clustered, greenish), hue_count(direct, greenish) + 100) << "the green slow clusters";
  EXPECT_NE(steps.find("typed 1.5 into pathlines0.helper_merge"), std::string::npos) << steps;
  EXPECT_GT(changed_pixels(defaults, clustered, view, pack_rgba(0, 0, 0)).pixels, 500) << "the sliders clustered again";
  EXPECT_GT(hue_count(clustered, yellowish), 30) << "edges leave their cluster yellow";
  update_docs(out / "pathlines_clustered.png", "workbench_pathlines.png");
}

// The solvent filter layer in the window (docs/solvent_filters.md, "In the workbench"): "+ solvent
// filter" on TEM-1 draws the first hydration shell (3 Å) coloured blue to red by the distance over
// the grey cartoon, three frames on the shell has moved, and 1.5 Å typed into the distance slider
// leaves fewer waters (less colour).
TEST(GuiXdotool, SolventFilterShowsTheHydrationShellAndFollowsTheFrames) {
  if (run_command("command -v xdotool && command -v xvfb-run").rc != 0) GTEST_SKIP() << "xdotool or xvfb-run missing (scripts/install-deps.sh)";
  const auto out = out_dir("gui_xdotool/filter");
  auto r = drive("filter", source_dir("tests/sessions/tem1_cartoon_fit.json"), out, 1000, 700);
  const std::string steps = slurp(out / "steps.txt"), log = slurp(out / "stderr.txt");
  ASSERT_EQ(r.rc, 0) << steps << "\n" << log << r.err;
  EXPECT_NE(steps.find("typed 1.5 into filter0.distance"), std::string::npos) << steps;
  const Image a = io::read_png(out / "filter_a.png"), b = io::read_png(out / "filter_b.png"), c = io::read_png(out / "filter_c.png");
  const PixelRect view = viewport_rect(steps);
  ASSERT_GT(view.area(), 0) << steps;
  auto count = [&](const Image& img, auto pred) {
    int n = 0;
    for (int y = view.y0; y < view.y1; ++y)
      for (int x = view.x0; x < view.x1; ++x) {
        const std::uint8_t* p = img.pixel(x, y);
        n += pred(int(p[0]), int(p[1]), int(p[2]));
      }
    return n;
  };
  auto blueish = [](int r, int g, int b) { return b > r + 50 && b > g + 20; };
  auto reddish = [](int r, int g, int b) { return r > b + 50 && r > g + 40; };
  EXPECT_GT(count(a, blueish), 500) << "waters touching the protein are blue";
  EXPECT_GT(count(a, reddish), 500) << "waters 3 Å out are red";
  EXPECT_GT(changed_pixels(a, b, view, pack_rgba(0, 0, 0)).pixels, 500) << "the shell follows the frames";
  // Colour (not the grey cartoon, the white background or the ramp's white middle) shrinks with
  // the shell: 3 Å keeps about 1,100 waters, 1.5 Å about 580.
  auto coloured = [](int r, int g, int b) { return std::max({r, g, b}) - std::min({r, g, b}) > 40; };
  EXPECT_LT(count(c, coloured), 0.8 * count(b, coloured)) << "a smaller distance keeps fewer waters";
  update_docs(out / "filter_b.png", "workbench_solvent_filter.png");
}

// A DTI volume in the window (docs/dti.md, "In the workbench"): small_64D's tensors open into the
// molecular viewer over their FA slice, a typed turning angle and Track (a job) draw the fibres
// coloured by direction, and unticking the fibres layer leaves the slice as it was.
TEST(GuiXdotool, DtiTracksFibresOverTheFaSliceAndHidesThem) {
  if (run_command("command -v xdotool && command -v xvfb-run").rc != 0) GTEST_SKIP() << "xdotool or xvfb-run missing (scripts/install-deps.sh)";
  const auto out = out_dir("gui_xdotool/dti");
  auto r = drive("dti", shared_data("dti/small_64D_tensor/small_64D_dti.nhdr"), out, 1000, 700);
  const std::string steps = slurp(out / "steps.txt"), log = slurp(out / "stderr.txt");
  ASSERT_EQ(r.rc, 0) << steps << "\n" << log << r.err;
  EXPECT_NE(steps.find("typed 40 into dti.max_angle"), std::string::npos) << steps;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(steps, m, std::regex("tracking: ([0-9]+) tracks"))) << steps;
  EXPECT_GT(std::stoi(m[1]), 300) << "small_64D seeded at FA 0.2 gives several hundred tracks (docs/dti.md)";
  const Image a = io::read_png(out / "dti_before.png"), b = io::read_png(out / "dti_tracks.png"), c = io::read_png(out / "dti_hidden.png");
  const PixelRect view = viewport_rect(steps);
  ASSERT_GT(view.area(), 0) << steps;
  EXPECT_GT(changed_pixels(a, b, view, pack_rgba(0, 0, 0)).pixels, 3000) << "the fibres are drawn";
  EXPECT_LT(changed_pixels(a, c, view, pack_rgba(0, 0, 0)).pixels, 50) << "hidden fibres leave the slice as it was";
  update_docs(out / "dti_tracks.png", "workbench_dti.png");
}
