// `tessera haptics track` as a user runs it: the servo for real on the virtual device, the JSON
// the issue names, and bad input refused with a message (no crash, no hang).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "test_paths.hpp"

using namespace tessera;
using nlohmann::json;

namespace {

std::string track(const std::string& args) {
  const auto dir = test::shared_data("mol/traj/tem1");
  return test::exe().string() + " haptics track " + (dir / "tem1_water_40ps.gro").string() + " " +
         (dir / "tem1_water_40ps.xtc").string() + " " + args;
}

}  // namespace

TEST(HapticsTrackCli, FollowsTem1Ser70AndReportsTheServo) {
  const auto r = test::run_command(track("--atom \"resid 70 and name OG\" --seconds 1 --fps 40 --json"));
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(r.out);
  for (const char* k : {"rate_hz", "jitter_p99_us", "max_force", "max_tracking_error", "energy_drift", "ticks", "realtime"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["atom"]["resname"], "SER");
  EXPECT_EQ(j["atom"]["resid"], 70);
  EXPECT_EQ(j["atom"]["index"], 716);
  EXPECT_EQ(j["frames"], 200);
  EXPECT_GT(j["ticks"].get<int>(), 500);  // a loose floor: rates are docs/performance.md's business
  EXPECT_GT(j["max_force"].get<double>(), 0.0);
  EXPECT_LE(j["max_force"].get<double>(), 3.0);
  // 40 frames/s is four times the default: still within a few tenths of an Å.
  EXPECT_LT(j["max_tracking_error"].get<double>(), 0.6);
  EXPECT_EQ(j["faults"], 0);
}

TEST(HapticsTrackCli, BadInputIsRefusedWithAMessage) {
  auto r = test::run_command(track("--atom \"resname XYZ\" --seconds 0.1"));
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("selects no atom"), std::string::npos) << r.err;
  r = test::run_command(track("--atom \"resid 70 and name OG\" --device spacemouse --seconds 0.1"));
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("only the virtual device"), std::string::npos) << r.err;
  r = test::run_command(track("--atom \"resid 70 and\" --seconds 0.1"));
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("--atom \"resid 70 and\": selection:1:13"), std::string::npos) << r.err;
  r = test::run_command(track("--atom \"resid 70\" --stiffness 99"));
  EXPECT_EQ(r.rc, 2) << "out of range is a usage error";
  EXPECT_NE(r.err.find("--stiffness"), std::string::npos) << r.err;
}
