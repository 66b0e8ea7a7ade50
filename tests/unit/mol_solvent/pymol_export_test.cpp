// The PyMOL export, run in PyMOL itself (python3-pymol, headless): the objects exist and hold
// the CGO primitives the scene asks for, counted from PyMOL's session (tests/scripts/pymol_cgo_count.py).
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "tessera/io/mol/pathline_export.hpp"

namespace tessera {
namespace {

/// The last stdout line of the counter as JSON; rc 3 means no pymol.
test::CommandResult count_in_pymol(const std::filesystem::path& script) {
  return test::run_command("/usr/bin/python3 " + test::shell_quoted(test::source_dir("tests/scripts/pymol_cgo_count.py").string()) + " " +
                           test::shell_quoted(script.string()));
}

nlohmann::json last_line_json(const std::string& out) {
  const auto end = out.find_last_not_of('\n');
  const auto begin = out.rfind('\n', end);
  return nlohmann::json::parse(out.substr(begin == std::string::npos ? 0 : begin + 1, end - (begin == std::string::npos ? 0 : begin + 1) + 1));
}

TEST(PymolExport, ObjectsAndPrimitiveCountsAsPymolLoadsThem) {
  const std::vector<glm::vec3> a = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  const std::vector<glm::vec3> b = {{0, 5, 0}, {0, 6, 0}};
  const std::vector<glm::vec3> c = {{9, 9, 9}, {9, 9, 10}, {9, 9, 11}};
  mol::PathlineClusterResult clusters;
  clusters.clusters = {{.centre = {0, 0, 0}, .radius = 1.0}, {.centre = {10, 0, 0}, .radius = 0.0, .helper = true}, {.centre = {0, 10, 0}, .radius = 2.0}};
  clusters.edges = {{.from = 0, .to = 1, .weight = 3, .bezier = {glm::dvec3(0, 0, 0), glm::dvec3(3, 2, 0), glm::dvec3(7, 2, 0), glm::dvec3(10, 0, 0)}},
                    {.from = 1, .to = 0, .weight = 1, .bezier = {glm::dvec3(10, 0, 0), glm::dvec3(7, -2, 0), glm::dvec3(3, -2, 0), glm::dvec3(0, 0, 0)}}};
  mol::PathlineOpeningResult openings;
  openings.openings = {{.centre = {20, 0, 0}, .point_count = 4}, {.centre = {-20, 0, 0}, .point_count = 1}};
  io::PymolPathlineScene scene;
  scene.paths = {{.positions = a, .first_frame = 0, .resid = 7}, {.positions = b, .first_frame = 2, .resid = 9}, {.positions = c, .first_frame = 5, .resid = 7}};
  scene.frame_count = 10;
  scene.clusters = &clusters;
  scene.openings = &openings;
  scene.edge_samples = 8;

  const auto dir = test::out_dir("mol_solvent");
  for (const char* name : {"scene.py", "scene.pml"}) {
    const auto script = dir / name;
    io::write_pymol_pathlines(script, scene);
    const auto r = count_in_pymol(script);
    if (r.rc == 3) GTEST_SKIP() << "pymol is not installed (Debian python3-pymol): " << r.err;
    ASSERT_EQ(r.rc, 0) << r.err;
    const auto j = last_line_json(r.out);
    const auto& o = j["objects"];
    for (const char* object : {"pathlines", "pathline_7", "pathline_9", "clusters", "edges", "openings"})
      EXPECT_TRUE(o.contains(object)) << name << ": no object " << object << "\n" << j.dump();
    EXPECT_EQ(o["pathlines"]["CYLINDER"], 3 + 1 + 2) << "one cylinder per step of every path";
    EXPECT_EQ(o["pathline_7"]["CYLINDER"], 3 + 2);
    EXPECT_EQ(o["pathline_9"]["CYLINDER"], 1);
    EXPECT_EQ(o["clusters"]["SPHERE"], 3);
    EXPECT_EQ(o["edges"]["CYLINDER"], 2 * 8);
    EXPECT_EQ(o["openings"]["SPHERE"], 2);
    // PyMOL's own extent: the openings at x = ±20 with radius 0.4 + 0.2·√points.
    EXPECT_NEAR(double(j["extent"]["openings"][1][0]), 20.0 + 0.4 + 0.2 * 2.0, 1e-3);
    EXPECT_NEAR(double(j["extent"]["openings"][0][0]), -20.0 - 0.6, 1e-3);
  }
}

TEST(PymolExport, TimeColourRunsRedYellowCyanBlue) {
  EXPECT_EQ(io::pathline_time_colour(0.0), glm::vec3(1, 0, 0));
  EXPECT_EQ(io::pathline_time_colour(1.0 / 3.0), glm::vec3(1, 1, 0));
  EXPECT_EQ(io::pathline_time_colour(2.0 / 3.0), glm::vec3(0, 1, 1));
  EXPECT_EQ(io::pathline_time_colour(1.0), glm::vec3(0, 0, 1));
  EXPECT_EQ(io::pathline_time_colour(-1.0), glm::vec3(1, 0, 0));
  const glm::vec3 mid = io::pathline_time_colour(1.0 / 6.0);
  EXPECT_NEAR(mid.y, 0.5f, 1e-5f);
}

TEST(PymolExport, AnUnwritableTargetThrowsAndLeavesNothing) {
  io::PymolPathlineScene scene;
  EXPECT_THROW(io::write_pymol_pathlines("/nonexistent-dir/x.py", scene), Error);
}

}  // namespace
}  // namespace tessera
