// `tessera mol filter` as a user runs it: TEM-1 in water with and without its trajectory, and bad
// input (no solvent, a bad interval, a selection that is not solvent, a damaged trajectory)
// refused with a message and a non-zero exit, never a crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "test_paths.hpp"

using namespace tessera;
using nlohmann::json;

namespace {

std::string tem1(const char* f) { return test::shared_data(std::string("mol/traj/tem1/") + f).string(); }
test::CommandResult filter(const std::string& args) { return test::run_command(test::tessera_cmd() + " mol filter " + args); }

}  // namespace

TEST(MolFilterCli, TrajectoryGivesOneObjectPerFrame) {
  const auto r = filter(tem1("tem1_water.pqr") + " " + tem1("tem1_water_40ps.xtc") + " --distance 3 --no-ions --json --values");
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j.size(), 200u);
  EXPECT_EQ(j[0]["frame"], 0);
  EXPECT_EQ(j[0]["passed"], 1097);  // MDAnalysis agrees (tests/scripts/mol_solvent_filter_oracle.py)
  EXPECT_EQ(j[0]["resids"].size(), 1097u);
  EXPECT_EQ(j[0]["value_criterion"], "distance");
  for (const auto& v : j[0]["values"]) EXPECT_LE(v.get<double>(), 3.0 + 1e-6);
  EXPECT_GT(j[199]["time_ps"].get<double>(), j[0]["time_ps"].get<double>());
}

TEST(MolFilterCli, SummaryAndOrCombination) {
  const std::string base = tem1("tem1_water.pqr") + " " + tem1("tem1_water_40ps.xtc") + " --summary --json ";
  const auto a = filter(base + "--distance 3 --speed 0 5");
  const auto o = filter(base + "--distance 3 --speed 0 5 --combine or");
  ASSERT_EQ(a.rc, 0) << a.err;
  ASSERT_EQ(o.rc, 0) << o.err;
  const json ja = json::parse(a.out), jo = json::parse(o.out);
  EXPECT_EQ(ja["frames"], 200);
  EXPECT_EQ(ja["passed_min"], 0) << "frame 0 has no previous frame: speed unknown";
  EXPECT_GT(jo["passed_mean"].get<double>(), ja["passed_mean"].get<double>());
  EXPECT_LT(ja["seconds_mean"].get<double>(), 0.05);
}

TEST(MolFilterCli, BadInputIsRefusedWithAMessage) {
  const std::string pqr = tem1("tem1_water.pqr");
  struct Case { std::string args, says; int rc; };
  const Case cases[] = {
      {test::shared_data("mol/pdb/1crn.pdb").string() + " --distance 3", "no solvent molecules", 1},
      {pqr + " --radius 3 1", "radius interval", 1},
      {pqr + " --charge 1 nan", "NaN", 1},
      {pqr + " --radius 3", "--radius", 2},
      {pqr + " --distance -1", "--distance", 2},
      {pqr + " --sel protein", "none of them in a solvent molecule", 1},
      {pqr + " --sel \"name (\"", "selection", 1},
      {pqr + " --speed 0 1", "needs a trajectory", 1},
      {pqr, "no criterion", 1},
      {pqr + " --combine xor --distance 3", "--combine", 2},
      {pqr + " /nonexistent.xtc --distance 3", "nonexistent", 1},
  };
  for (const Case& c : cases) {
    const auto r = filter(c.args);
    EXPECT_EQ(r.rc, c.rc) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args;
  }
}

TEST(MolFilterCli, DamagedTrajectoryNamesTheFrameUnlessSkipped) {
  const auto dir = test::case_dir("mol_filter_cli");
  const auto cut = dir / "tem1_cut.xtc";
  {
    std::ifstream in(tem1("tem1_water_40ps.xtc"), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(cut, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size() * 2 / 3));
  }
  const std::string args = tem1("tem1_water.pqr") + " " + cut.string() + " --distance 3 --summary --json";
  const auto r = filter(args);
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("--skip-bad-frames"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  const auto s = filter(args + " --skip-bad-frames");
  ASSERT_EQ(s.rc, 0) << s.err;
  const json j = json::parse(s.out);
  EXPECT_GT(j["frames"].get<int>(), 100);
  EXPECT_LT(j["frames"].get<int>(), 200);
}
