// End-to-end: the tessera binary's `mol info` and `mol select` JSON.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <memory>
#include <string>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "test_paths.hpp"

namespace {

struct Run { int rc; std::string out; };

Run run_tessera(const std::string& args) {
  const std::string cmd = tessera::test::exe().string() + " " + args + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p.get())) > 0) out.append(buf.data(), n);
  const int status = pclose(p.release());
  return {WEXITSTATUS(status), out};
}

std::string data(const char* rel) { return "'" + tessera::test::shared_data(rel).string() + "'"; }

}  // namespace

TEST(MolCli, InfoJson_CountsAndFrames) {
  auto r = run_tessera("mol info " + data("mol/traj/adk.psf") + " " + data("mol/traj/adk_dims.dcd") + " --json");
  ASSERT_EQ(r.rc, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["atoms"], 3341);
  EXPECT_EQ(j["residues"], 214);
  EXPECT_EQ(j["chains"], 1);
  EXPECT_EQ(j["frames"], 98);  // data README
  EXPECT_EQ(j["bonds"], 3365);

  r = run_tessera("mol info " + data("mol/pdb/nmr_neopetrosiamide.pdb") + " --json");
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(nlohmann::json::parse(r.out)["frames"], 24);
  r = run_tessera("mol info " + data("mol/dcd-cases/water.pdb") + " --json");
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(nlohmann::json::parse(r.out)["frames"], 100);  // END-separated frames
  r = run_tessera("mol info " + data("mol/pdb/1aon.pdb.gz") + " --json");
  ASSERT_EQ(r.rc, 0) << r.out;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["atoms"], 58870);
  EXPECT_EQ(j["chains"], 21);
  EXPECT_EQ(j["frames"], 1);
}

TEST(MolCli, SelectJson_CountIndicesAndErrors) {
  auto r = run_tessera("mol select " + data("mol/pdb/1crn.pdb") + " 'name CA and resid 1 to 3' --json");
  ASSERT_EQ(r.rc, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["count"], 3);
  EXPECT_EQ(j["indices"], nlohmann::json::array({1, 8, 15}));
  r = run_tessera("mol select " + data("mol/pdb/1crn.pdb") + " 'name CA or' --json");
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.out.find("selection:1:11"), std::string::npos) << r.out;
  r = run_tessera("mol info /nonexistent/x.pdb");
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.out.find("x.pdb"), std::string::npos) << r.out;
}
