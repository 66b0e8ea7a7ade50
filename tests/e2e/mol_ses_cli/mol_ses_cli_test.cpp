// `tessera mol ses` as a user runs it: crambin from its .xyzr and from its PDB, a trajectory
// (one JSON object per frame, the surface updated piecewise equal to a fresh build), and bad input
// refused with a message and a non-zero exit.
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "test_paths.hpp"

using namespace tessera;
using nlohmann::json;

namespace {

std::string tessera_cmd(const std::string& args) { return test::exe().string() + " " + args; }

}  // namespace

TEST(MolSesCli, CrambinXyzrMatchesNanoShaper) {
  const auto r = test::run_command(tessera_cmd("mol ses " + test::shared_data("mol/pdb/1crn.xyzr").string() + " --json"));
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["atoms"], 327);
  EXPECT_NEAR(j["area"].get<double>(), 2371.0, 0.005 * 2371.0);
  EXPECT_NEAR(j["volume"].get<double>(), 5144.1, 0.005 * 5144.1);
  EXPECT_EQ(j["convex"], 221);
  EXPECT_EQ(j["toroidal"], 671);
  EXPECT_EQ(j["concave"], 460);
  for (const char* k : {"outer_area", "outer_volume", "components", "singular", "seconds"}) EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_GE(j["components"].get<int>(), 2) << "the outer surface and crambin's cavity";
  EXPECT_GT(j["outer_volume"].get<double>(), j["volume"].get<double>()) << "the cavity filled";
}

TEST(MolSesCli, CavitiesAreListedWithTheirResidues) {
  const auto r = test::run_command(tessera_cmd("mol ses " + test::shared_data("mol/pdb/1crn.pdb").string() + " --cavities --json"));
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_GE(j["cavity_list"].size(), 1u);
  const json& c = j["cavity_list"][0];
  EXPECT_GT(c["volume"].get<double>(), 0.0);
  EXPECT_GE(c["residues"].size(), 2u);
}

TEST(MolSesCli, TrajectoryGivesOneObjectPerFrame) {
  const auto r = test::run_command(tessera_cmd("mol ses " + test::shared_data("mol/traj/adk.psf").string() + " " +
                                               test::shared_data("mol/traj/adk_dims.dcd").string() + " --json"));
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j.size(), 98u);
  for (const auto& f : j) {
    EXPECT_EQ(f["atoms"], 3341);
    EXPECT_GT(f["area"].get<double>(), 1000.0);
  }
  // The closed-to-open transition of adenylate kinase opens the lids: the surface grows.
  EXPECT_GT(j.back()["area"].get<double>(), j.front()["area"].get<double>());
}

TEST(MolSesCli, BadInputIsRefusedWithAReason) {
  const auto dir = test::case_dir("mol_ses");
  const auto bad = dir / "bad.xyzr";
  FILE* f = std::fopen(bad.c_str(), "w");
  std::fputs("1 2 3 1.5\n4 5 six 1.5\n", f);
  std::fclose(f);
  auto r = test::run_command(tessera_cmd("mol ses " + bad.string()));
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("bad.xyzr:2:"), std::string::npos) << r.err;
  r = test::run_command(tessera_cmd("mol ses " + test::shared_data("mol/pdb/1crn.pdb").string() + " --sel 'resname XYZ'"));
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("no atoms"), std::string::npos) << r.err;
  r = test::run_command(tessera_cmd("mol ses " + test::shared_data("mol/pdb/1crn.pdb").string() + " --probe -1"));
  EXPECT_NE(r.rc, 0);
}

TEST(MolSesCli, MeshIsWrittenAndReported) {
  const auto dir = test::case_dir("mol_ses_mesh");
  const auto out = dir / "1crn.ply";
  auto r = test::run_command(tessera_cmd("mol ses " + test::shared_data("mol/pdb/1crn.xyzr").string() + " --json --mesh " + out.string()));
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_GT(j["mesh_triangles"].get<int>(), 10000);
  EXPECT_NEAR(j["mesh_area"].get<double>(), j["area"].get<double>(), 0.015 * j["area"].get<double>());
  EXPECT_TRUE(std::filesystem::exists(out));
  r = test::run_command(tessera_cmd("mol ses " + test::shared_data("mol/pdb/1crn.xyzr").string() + " --mesh " + (dir / "x.stl").string()));
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find(".obj or .ply"), std::string::npos) << r.err;
  r = test::run_command(tessera_cmd("mol ses " + test::shared_data("mol/traj/adk.psf").string() + " " +
                                    test::shared_data("mol/traj/adk_dims.dcd").string() + " --mesh " + (dir / "t.obj").string()));
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("trajectory"), std::string::npos) << r.err;
}
