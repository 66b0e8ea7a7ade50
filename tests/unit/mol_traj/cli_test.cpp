// End-to-end: tessera mol rmsd / rmsf --json against the MDAnalysis references.
#include <cstdio>
#include <memory>

#include "oracle.hpp"

namespace tessera {
namespace {

std::string run(const std::string& args, int& rc) {
  std::string cmd = "'" + test::exe().string() + "' " + args + " 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p.get())) > 0) out.append(buf, n);
  rc = pclose(p.release());
  return out;
}

TEST(TrajCli, RmsdAndRmsfJsonMatchMDAnalysis) {
  auto manifest = test::oracle_manifest();
  ASSERT_TRUE(manifest.contains("analyses"));
  const auto& adk = manifest["analyses"][0];
  const std::string top = test::shared_data("mol/traj/adk.psf").string(), traj = test::shared_data("mol/traj/adk_dims.dcd").string();
  int rc = -1;
  auto j = nlohmann::json::parse(run("mol rmsd '" + top + "' '" + traj + "' --sel backbone --json", rc));
  ASSERT_EQ(rc, 0);
  EXPECT_EQ(j["atoms"], adk["selection"].size());
  auto want = adk["rmsd"].get<std::vector<double>>();
  auto got = j["rmsd_angstrom"].get<std::vector<double>>();
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-3);

  auto f = nlohmann::json::parse(run("mol rmsf '" + top + "' '" + traj + "' --sel 'name CA' --fit backbone --json", rc));
  ASSERT_EQ(rc, 0);
  auto want_f = adk["rmsf_fit"].get<std::vector<double>>();
  ASSERT_EQ(f["atoms"].size(), want_f.size());
  for (std::size_t i = 0; i < want_f.size(); ++i) EXPECT_NEAR(double(f["atoms"][i]["rmsf_angstrom"]), want_f[i], 1e-3);

  run("mol rmsd '" + top + "' '" + traj + "' --sel 'resname NOSUCH'", rc);
  EXPECT_NE(rc, 0);
  run("mol rmsd '" + top + "' '" + test::shared_data("mol/traj/md.xtc").string() + "'", rc);
  EXPECT_NE(rc, 0);  // atom counts differ
}

}  // namespace
}  // namespace tessera
