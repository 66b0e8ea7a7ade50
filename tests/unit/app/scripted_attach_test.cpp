// `tessera top.gro traj.xtc --frames N` under Xvfb: the structure opens, the trajectory attaches
// to it, and the scripted run writes the log to stderr, naming the file and its frame count.
#include <gtest/gtest.h>

#include "run_command.hpp"

using namespace tessera::test;

TEST(ScriptedRun, AttachesTheTrajectoryGivenAfterTheStructureAndLogsItsFrames) {
  if (run_command("command -v xvfb-run").rc != 0) GTEST_SKIP() << "xvfb-run missing: scripts/install-deps.sh installs xvfb";
  if (!std::filesystem::exists(exe())) GTEST_SKIP() << "build the tessera target first";
  const auto gro = shared_data("mol/traj/tem1/tem1_water_40ps.gro"), xtc = shared_data("mol/traj/tem1/tem1_water_40ps.xtc");
  auto r = run_command("xvfb-run -a -s '-screen 0 1280x800x24' " + tessera_cmd() + " --frames 2 '" + gro.string() + "' '" + xtc.string() + "'");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.err.find("tem1_water_40ps.xtc: 200 frames"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("unknown file type"), std::string::npos) << r.err;
}
