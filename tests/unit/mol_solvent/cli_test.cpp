// End-to-end: tessera mol pathlines on TEM-1 (counts cross-checked by the MDAnalysis oracle,
// tests/scripts/mol_solvent_oracle.py), its JSON/CSV output, and bad input refused with exit 1.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace tessera {
namespace {

const std::string kTop = test::shared_data("mol/traj/tem1/tem1_water.pqr").string();
const std::string kTraj = test::shared_data("mol/traj/tem1/tem1_water_40ps.xtc").string();
const std::string kSphere6 = "sphere 61.060005 61.140003 32.25 6";  // Ser70 OG at frame 0

test::CommandResult pathlines(const std::string& top, const std::string& traj, const std::string& args) {
  return test::run_command(test::shell_quoted(test::exe().string()) + " mol pathlines " + test::shell_quoted(top) + " " +
                           test::shell_quoted(traj) + " " + args);
}

TEST(PathlineCli, JsonAndCsvOnTem1) {
  if (!std::filesystem::exists(kTraj)) GTEST_SKIP() << "no TEM-1 trajectory";
  const auto csv = test::out_dir("mol_solvent") / "visits.csv";
  const auto r = pathlines(kTop, kTraj, "--roi " + test::shell_quoted(kSphere6) + " --json --csv " + test::shell_quoted(csv.string()));
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frames"], 200);
  EXPECT_EQ(j["molecule_count"], 20);  // = MDAnalysis (oracle)
  EXPECT_EQ(j["path_count"], 114);
  EXPECT_EQ(j["entries"], 107);
  EXPECT_EQ(j["exits"], 104);
  EXPECT_GT(double(j["mean_residence_ps"]), 0.0);
  EXPECT_TRUE(j.contains("seconds"));
  ASSERT_EQ(j["molecules"].size(), 20u);
  for (const auto& m : j["molecules"]) {
    EXPECT_EQ(m["resname"], "SOL");
    for (const auto& v : m["visits"]) EXPECT_LE(int(v[0]), int(v[1]));
  }
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "resid,resname,first_frame,last_frame,residence_ps,path_length,entry_opening,exit_opening");
  int rows = 0;
  while (std::getline(in, line)) rows += !line.empty();
  EXPECT_EQ(rows, 114);

  const auto p3 = pathlines(kTop, kTraj, "--roi " + test::shell_quoted(kSphere6) + " --persist 3 --json");
  ASSERT_EQ(p3.rc, 0) << p3.err;
  EXPECT_LT(int(nlohmann::json::parse(p3.out)["path_count"]), 114);
}

TEST(PathlineCli, BadInputExitsOneWithTheReason) {
  const auto bad = pathlines(kTop, kTraj, "--roi 'sphere 1 2 3'");
  EXPECT_EQ(bad.rc, 1);
  EXPECT_NE(bad.err.find("expected \"sphere x y z r\""), std::string::npos) << bad.err;
  EXPECT_TRUE(bad.out.empty());

  const auto nan = pathlines(kTop, kTraj, "--roi 'box 0 0 0 1 1 y'");
  EXPECT_EQ(nan.rc, 1);
  EXPECT_NE(nan.err.find("\"y\" is not a number"), std::string::npos) << nan.err;

  const auto missing = pathlines(kTop, "/nonexistent/md.xtc", "--roi " + test::shell_quoted(kSphere6));
  EXPECT_EQ(missing.rc, 1);
  EXPECT_NE(missing.err.find("/nonexistent/md.xtc"), std::string::npos) << missing.err;

  const auto persist = pathlines(kTop, kTraj, "--roi " + test::shell_quoted(kSphere6) + " --persist 0");
  EXPECT_EQ(persist.rc, 1);
  EXPECT_NE(persist.err.find("--persist must be at least 1"), std::string::npos) << persist.err;

  const auto protein = pathlines(kTop, kTraj, "--roi " + test::shell_quoted(kSphere6) + " --solvent protein");
  EXPECT_EQ(protein.rc, 1);
  EXPECT_NE(protein.err.find("protein or nucleic-acid atoms"), std::string::npos) << protein.err;

  const auto points = pathlines(kTop, kTraj, "--roi 'points /nonexistent/pts.txt 2'");
  EXPECT_EQ(points.rc, 1);
  EXPECT_NE(points.err.find("cannot open points file"), std::string::npos) << points.err;
}

TEST(PathlineCli, TruncatedTrajectoryFollowsTheDamagePolicy) {
  if (!std::filesystem::exists(kTraj)) GTEST_SKIP() << "no TEM-1 trajectory";
  const auto cut = test::out_dir("mol_solvent") / "tem1_cut.xtc";
  {
    std::ifstream in(kTraj, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string all = ss.str();
    std::ofstream(cut, std::ios::binary) << all.substr(0, all.size() / 2);
  }
  const auto strict = pathlines(kTop, cut.string(), "--roi " + test::shell_quoted(kSphere6) + " --json");
  EXPECT_EQ(strict.rc, 1);
  EXPECT_NE(strict.err.find("--skip-bad-frames"), std::string::npos) << strict.err;
  EXPECT_TRUE(strict.out.empty());
  const auto skip = pathlines(kTop, cut.string(), "--roi " + test::shell_quoted(kSphere6) + " --json --skip-bad-frames");
  ASSERT_EQ(skip.rc, 0) << skip.err;
  const auto j = nlohmann::json::parse(skip.out);
  EXPECT_GT(int(j["frames"]), 50);
  EXPECT_LT(int(j["frames"]), 200);
  EXPECT_GT(int(j["path_count"]), 0);
}

}  // namespace
}  // namespace tessera
