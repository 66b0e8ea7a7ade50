// End to end: `tessera fe deviation DECK --reference REF` on meshes written here with a known
// offset, and on a real deck against itself; bad input is one line and exit 1.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "test_paths.hpp"

using tessera::test::run_command;
using tessera::test::tessera_cmd;

namespace {

// n x n quads over [0, 10]^2 at height z, as an OBJ file.
std::string plane_obj(const std::string& name, int n, double z) {
  const auto path = tessera::test::out_dir("fe_deviation") / name;
  std::ofstream f(path);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) f << "v " << 10.0 * i / n << " " << 10.0 * j / n << " " << z << "\n";
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i + 1;
      f << "f " << a << " " << a + 1 << " " << a + n + 2 << " " << a + n + 1 << "\n";
    }
  return "'" + path.string() + "'";
}

std::string deck(const char* name) { return "'" + tessera::test::shared_data(std::string("fe/") + name).string() + "'"; }

}  // namespace

TEST(FeDeviationCli, JsonReportsTheKnownOffset) {
  const auto r = run_command(tessera_cmd() + " fe deviation " + plane_obj("z025.obj", 6, 0.25) + " --reference " +
                             plane_obj("z0.obj", 4, 0.0) + " --json --samples 3");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"seconds", "node_count", "max", "mean", "rms", "hausdorff_forward", "hausdorff_backward", "hausdorff"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["node_count"], 49);
  for (const char* k : {"max", "mean", "rms", "hausdorff_forward", "hausdorff_backward", "hausdorff"})
    EXPECT_NEAR(j[k].get<double>(), 0.25, 1e-12) << k;
  EXPECT_EQ(j["forward_point_count"], 49 + 36 * 2 * 9);  // --samples 3 took effect
}

TEST(FeDeviationCli, RealDeckAgainstItselfIsZeroAndTextHasTheTable) {
  const auto r = run_command(tessera_cmd() + " fe deviation " + deck("pydyna__beer_can_mesh.k") + " --ref " +
                             deck("pydyna__beer_can_mesh.k"));
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("hausdorff (symmetric)"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(run_command(tessera_cmd() + " fe deviation " + deck("pydyna__beer_can_mesh.k") +
                                                   " --ref " + deck("pydyna__beer_can_mesh.k") + " --json").out);
  EXPECT_LT(j["max"].get<double>(), 1e-9);
  EXPECT_GT(j["node_count"].get<int>(), 3000);
}

TEST(FeDeviationCli, BadInputIsOneLineAndExit1) {
  const auto missing = run_command(tessera_cmd() + " fe deviation " + deck("pydyna__beer_can_mesh.k") + " --ref /no/such.k");
  EXPECT_EQ(missing.rc, 1);
  EXPECT_NE(missing.err.find("/no/such.k"), std::string::npos) << missing.err;
  EXPECT_EQ(tessera::test::line_count(missing.err), 1) << missing.err;
  const auto range = run_command(tessera_cmd() + " fe deviation " + deck("pydyna__beer_can_mesh.k") + " --ref " +
                                 deck("pydyna__beer_can_mesh.k") + " --samples 0");
  EXPECT_EQ(range.rc, 2) << range.err;  // a usage error naming the flag
  EXPECT_NE(range.err.find("samples"), std::string::npos) << range.err;
  const auto order = run_command(tessera_cmd() + " fe deviation " + deck("pydyna__beer_can_mesh.k") + " --ref " +
                                 deck("pydyna__beer_can_mesh.k") + " --lower 2 --upper 1");
  EXPECT_EQ(order.rc, 1);
  EXPECT_NE(order.err.find("\"lower\" is above \"upper\""), std::string::npos) << order.err;
}
