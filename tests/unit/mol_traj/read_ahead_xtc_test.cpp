// ReadAheadReader on the real TEM-1 XTC with two decoding threads: bit-identical frames.
#include <gtest/gtest.h>

#include <memory>

#include "tessera/io/traj/open_trajectory.hpp"
#include "tessera/mol/traj/read_ahead.hpp"
#include "test_paths.hpp"

namespace tessera::mol {
namespace {

TEST(ReadAhead, RealXtcFramesAreBitIdenticalWithTwoThreads) {
  const auto xtc = test::shared_data("mol/traj/tem1/tem1_water_40ps.xtc");
  auto direct = io::open_trajectory(xtc);
  std::vector<std::unique_ptr<TrajectoryReader>> rs;
  rs.push_back(io::open_trajectory(xtc));
  rs.push_back(io::open_trajectory(xtc));
  ReadAheadReader ahead(std::move(rs), 6);
  ASSERT_EQ(ahead.frame_count(), direct->frame_count());
  Frame a, b;
  for (std::size_t i = 0; i < direct->frame_count(); i += 1) {
    direct->read_frame(i, a);
    ahead.read_frame(i, b);
    ASSERT_EQ(a.positions, b.positions) << "frame " << i;
    ASSERT_EQ(a.time_ps, b.time_ps);
    ASSERT_EQ(a.box.lengths, b.box.lengths);
  }
}

}  // namespace
}  // namespace tessera::mol
