// End to end: `tessera fe check` prints the report and gates on hard limits with exit 3.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "tessera/io/atomic_file.hpp"
#include "test_paths.hpp"

namespace {

struct CliRun {
  int rc = -1;
  std::string out;
};

CliRun run(const std::string& args) {
  CliRun r;
  const std::string cmd = tessera::test::exe().string() + " fe check " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = pclose(p);
  r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

std::string deck(const char* name) { return tessera::test::shared_data(std::string("fe/") + name).string(); }

}  // namespace

TEST(FeCheckCli, JsonHasModelTopologyAndQualityKeys) {
  const CliRun r = run(deck("pynastran__W1000BOstat.dat") + " --json");
  ASSERT_EQ(r.rc, 3) << r.out;  // 866 elements below the thesis aspect ratio 0.5
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["shells"], 5740);
  EXPECT_EQ(j["quads"], 5641);
  EXPECT_EQ(j["trias"], 99);
  EXPECT_EQ(j["parts"], 14);
  EXPECT_EQ(j["components"], 12);       // README topology table
  EXPECT_EQ(j["boundary_loops"], 28);
  EXPECT_EQ(j["nonmanifold_edges"], 99);
  EXPECT_TRUE(j["nodes"].is_number());
  for (const char* m : {"distortion", "aspect", "min_angle", "max_angle", "warping", "skew", "taper", "scaled_jacobian"}) {
    EXPECT_TRUE(j["failing"][m].is_number_integer()) << m;
    EXPECT_TRUE(j["worst"][m].is_number()) << m;
  }
  EXPECT_NEAR(j["worst"]["warping"].get<double>(), 38.0, 0.5);
  EXPECT_EQ(j["failing"]["warping"], 0);
  EXPECT_GT(j["failing"]["aspect"].get<int>(), 0);
  EXPECT_EQ(j["per_part"].size(), 14u);
}

TEST(FeCheckCli, ProfileFileRelaxesTheGateAndTextReportRuns) {
  const auto path = tessera::test::out_dir("fe_quality") / "lax.json";
  tessera::io::write_file_atomic(path, R"({"name": "lax", "base": "none", "limits": {"warping": {"hard_max": 45}}})");
  const CliRun lax = run(deck("pynastran__W1000BOstat.dat") + " --profile " + path.string());
  EXPECT_EQ(lax.rc, 0) << lax.out;
  EXPECT_NE(lax.out.find("profile \"lax\""), std::string::npos) << lax.out;
  EXPECT_NE(lax.out.find("warping"), std::string::npos);
  const CliRun can = run(deck("pydyna__beer_can_mesh.k") + " --histograms");
  EXPECT_EQ(can.rc, 0) << can.out;  // well-shaped can: no hard violation with the thesis profile
  EXPECT_NE(can.out.find("histogram"), std::string::npos);
}

TEST(FeCheckCli, BadInputsFailWithAMessage) {
  const auto path = tessera::test::out_dir("fe_quality") / "typo.json";
  tessera::io::write_file_atomic(path, R"({"limits": {"warpage": {"hard_max": 45}}})");
  const CliRun bad = run(deck("pynastran__a101x.dat") + " --profile " + path.string());
  EXPECT_EQ(bad.rc, 1);
  EXPECT_NE(bad.out.find("unknown metric \"warpage\""), std::string::npos) << bad.out;
  const CliRun missing = run("/nonexistent/deck.bdf");
  EXPECT_EQ(missing.rc, 1);
  EXPECT_NE(missing.out.find("error"), std::string::npos) << missing.out;
}
