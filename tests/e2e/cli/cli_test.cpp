// The tessera executable as users and CI call it: conventions, exit codes, one-line errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../../render/golden/golden_content.hpp"
#include "run_command.hpp"
#include "tessera/io/png.hpp"

using namespace tessera;
using namespace tessera::test;
namespace fs = std::filesystem;

static std::string session(const std::string& name) { return "'" + source_dir("tests/sessions/" + name).string() + "'"; }

TEST(Cli, HelpAndVersionExitZero) {
  auto h = run_command(tessera_cmd() + " --help");
  EXPECT_EQ(h.rc, 0);
  EXPECT_NE(h.out.find("render"), std::string::npos);
  EXPECT_NE(h.out.find("fe"), std::string::npos);
  auto sub = run_command(tessera_cmd() + " render --help");
  EXPECT_EQ(sub.rc, 0);
  EXPECT_NE(sub.out.find("--size"), std::string::npos);
  auto v = run_command(tessera_cmd() + " --version");
  EXPECT_EQ(v.rc, 0);
  EXPECT_EQ(v.out.rfind("tessera ", 0), 0u) << v.out;
}

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(run_command(tessera_cmd() + " render").rc, 2);  // missing session and -o
  EXPECT_EQ(run_command(tessera_cmd() + " render x.json -o y.png --size 12by3").rc, 2);
  EXPECT_EQ(run_command(tessera_cmd() + " render x.json -o y.png --gl vulkan").rc, 2);
  EXPECT_EQ(run_command(tessera_cmd() + " frobnicate").rc, 2);
}

TEST(Cli, RenderWritesPngOfRequestedSize) {
  auto out = out_dir("cli") / "crn.png";
  fs::remove(out);
  auto r = run_command(tessera_cmd() + " render " + session("crn_spacefill.json") + " -o '" + out.string() + "' --size 200x150 --gl osmesa");
  ASSERT_EQ(r.rc, 0) << r.err;
  Image img = io::read_png(out);
  EXPECT_EQ(img.width, 200);
  EXPECT_EQ(img.height, 150);
  // Crambin in CPK colours on the white background: oxygens red, nitrogens blue, corners empty.
  for (auto [x, y] : {std::pair{0, 0}, {199, 0}, {0, 149}, {199, 149}}) {
    const auto* p = img.pixel(x, y);
    EXPECT_TRUE(is_background(p[0], p[1], p[2])) << "corner " << x << "," << y;
  }
  EXPECT_GT(foreground(img), 200u * 150u / 20);
  EXPECT_GT(count(img, is_red), 20u);
  EXPECT_GT(count(img, is_blue), 10u);
}

TEST(Cli, MissingFileGivesOneLineErrorExitOne) {
  auto r = run_command(tessera_cmd() + " render /nonexistent/s.json -o /tmp/x.png");
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("/nonexistent/s.json"), std::string::npos) << r.err;
}

TEST(Cli, MalformedSessionGivesLocatedOneLineError) {
  auto p = out_dir("cli") / "broken.json";
  std::ofstream(p) << "{\n  \"format\": \"tessera-session\",\n  \"version\": 1,\n  \"camera\": {\"distance\": 3,,}\n}\n";
  auto r = run_command(tessera_cmd() + " render '" + p.string() + "' -o /tmp/x.png");
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("broken.json:4:"), std::string::npos) << r.err;
}

TEST(Cli, NewerSessionVersionIsRefused) {
  auto p = out_dir("cli") / "future.json";
  std::ofstream(p) << R"({"format": "tessera-session", "version": 99})";
  auto r = run_command(tessera_cmd() + " render '" + p.string() + "' -o /tmp/x.png");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("newer"), std::string::npos) << r.err;
}

TEST(Cli, SessionNamingAMissingDataFileFails) {
  auto p = out_dir("cli") / "missing_data.json";
  std::ofstream(p) << R"({"format": "tessera-session", "version": 1, "workspace": "mol",
    "mol": {"documents": [{"path": "no_such.pdb"}]}})";
  auto r = run_command(tessera_cmd() + " render '" + p.string() + "' -o /tmp/x.png");
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("no_such.pdb"), std::string::npos) << r.err;
}

TEST(Cli, BrokenShaderGivesOneLineErrorExitOne) {
  auto dir = out_dir("cli") / "shaders";
  fs::remove_all(dir);
  fs::copy(source_dir("shaders"), dir, fs::copy_options::recursive);
  std::ofstream(dir / "mesh" / "surface.frag.glsl", std::ios::app) << "\nvoid broken( {\n";
  auto r = run_command("TESSERA_SHADER_DIR='" + dir.string() + "' " + tessera_cmd() + " render " + session("crn_spacefill.json") + " -o /tmp/x.png");
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("shaders/mesh/surface.frag.glsl:"), std::string::npos) << r.err;
}

TEST(Cli, InfoPrintsCounts) {
  auto r = run_command(tessera_cmd() + " info --json '" + shared_data("mol/pdb/1crn.pdb").string() + "'");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("\"atoms\": 327"), std::string::npos) << r.out;
  auto m = run_command(tessera_cmd() + " info '" + shared_data("fe/pynastran__W1000BOstat.dat").string() + "'");
  ASSERT_EQ(m.rc, 0) << m.err;
  EXPECT_NE(m.out.find("5740 shells"), std::string::npos) << m.out;
  EXPECT_NE(m.out.find("14 parts"), std::string::npos) << m.out;
}

TEST(Cli, WithoutDisplaySaysSoAndRendersTheSampleSession) {
  auto out = out_dir("cli") / "preview.png";
  fs::remove(out);
  auto r = run_command("env -u DISPLAY -u WAYLAND_DISPLAY " + tessera_cmd() + " '" + source_dir("data/samples/sample.json").string() +
                       "' --screenshot '" + out.string() + "'");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.err.find("no display"), std::string::npos) << r.err;
  Image img = io::read_png(out);
  EXPECT_EQ(img.width, 1280);
  EXPECT_EQ(img.height, 800);
  // The sample's beer can, coloured by part (can and lid): drawn, in two colours, with dark edges.
  EXPECT_GT(foreground(img), std::size_t(1280 * 800 / 50));
  EXPECT_GE(hues_with_at_least(img, 500), 2);
  EXPECT_GT(count(img, is_dark), 1000u);
}
