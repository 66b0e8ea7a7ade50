// tessera fe holes end to end: the JSON report of the shark (4 holes) agrees with detect_holes in
// process loop by loop, the region filter works from the command line, and a bad deck fails.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "tessera/fe/holes/holes.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "test_paths.hpp"

using namespace tessera;

TEST(HolesCli, ReportsEveryLoopWithItsClass) {
  const auto deck = test::shared_data("fe/cgal__mech-holes-shark.off");
  const auto r = test::run_command(test::exe().string() + " fe holes " + deck.string() + " --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["holes"], 4);
  EXPECT_EQ(j["outer_boundaries"], 0);
  ASSERT_EQ(j["loops"].size(), 4u);
  const fe::FeModel m = io::read_fe_file(deck).model;
  const fe::HoleResult in_process = fe::detect_holes(m);
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& l = j["loops"][i];
    EXPECT_EQ(l["class"], "hole") << l["reason"];
    EXPECT_EQ(l["nodes"].get<std::size_t>(), in_process.loops[i].nodes.size());
    EXPECT_DOUBLE_EQ(l["perimeter"].get<double>(), in_process.loops[i].perimeter);
    EXPECT_FALSE(l["reason"].get<std::string>().empty());
  }
}

TEST(HolesCli, RegionOfInterestAndCellSizeFromTheCommandLine) {
  const auto deck = test::shared_data("fe/cgal__mech-holes-shark.off");
  // A box far away: every hole is outside it.
  auto r = test::run_command(test::exe().string() + " fe holes " + deck.string() + " --json --region 100 100 100 101 101 101");
  ASSERT_EQ(r.rc, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["holes"], 0);
  EXPECT_EQ(j["ignored"], 4);
  r = test::run_command(test::exe().string() + " fe holes " + deck.string() + " --json --cell-size 0.5");
  ASSERT_EQ(r.rc, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  int small = 0;
  for (const auto& l : j["loops"]) small += l["class"] == "too_small";
  EXPECT_EQ(small, 1);  // one opening is 0.39 across
}

TEST(HolesCli, AMissingDeckFailsWithItsName) {
  const auto r = test::run_command(test::exe().string() + " fe holes /nonexistent/deck.bdf");
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("deck.bdf"), std::string::npos) << r.err;
}
