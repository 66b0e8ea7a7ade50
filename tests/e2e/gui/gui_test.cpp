// The real workbench in a real GLFW window under Xvfb: it starts, runs frames, draws the panels
// and the viewport, and writes a screenshot.
#include <gtest/gtest.h>

#include <set>

#include "run_command.hpp"
#include "tessera/io/png.hpp"

using namespace tessera;
using namespace tessera::test;

TEST(Gui, RunsFramesUnderXvfbAndWritesScreenshot) {
  ASSERT_EQ(run_command("command -v xvfb-run").rc, 0) << "xvfb-run missing: scripts/install-deps.sh installs xvfb";
  auto out = out_dir("gui") / "window.png";
  std::filesystem::remove(out);
  auto r = run_command("xvfb-run -a -s '-screen 0 1600x1000x24' " + tessera_cmd() + " --frames 8 --screenshot '" + out.string() +
                       "' '" + source_dir("tests/sessions/crn_spacefill.json").string() + "'");
  ASSERT_EQ(r.rc, 0) << r.err;
  Image img = io::read_png(out);
  EXPECT_EQ(img.width, 1600);
  EXPECT_EQ(img.height, 1000);
  // Panels (dark ImGui chrome) and the molecule (CPK red oxygens) are both on screen.
  std::set<std::uint32_t> colors;
  int red = 0, dark = 0;
  for (int y = 0; y < img.height; y += 2)
    for (int x = 0; x < img.width; x += 2) {
      const auto* p = img.pixel(x, y);
      colors.insert(std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16);
      red += p[0] > 150 && p[1] < 60 && p[2] < 60;
      dark += p[0] < 60 && p[1] < 60 && p[2] < 70;
    }
  EXPECT_GT(colors.size(), 100u);
  EXPECT_GT(red, 100);
  EXPECT_GT(dark, 10000);
}
