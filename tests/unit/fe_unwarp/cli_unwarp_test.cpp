// End to end: `tessera fe unwarp` on W1000 with a lowered limit writes a deck in which no quad is
// above the limit unless reported, every card but the moved GRIDs is byte-identical, and the
// failing counts never rise; bad arguments exit 1 with a message.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <sstream>

#include "run_command.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "test_paths.hpp"

using namespace tessera;

namespace {

const std::string w1000 = test::shared_data("fe/pynastran__W1000BOstat.dat").string();

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

double warp_deg(const fe::FeModel& m, std::size_t s) {
  const auto c = m.shell_corners(s);
  glm::dvec3 p[4];
  for (int i = 0; i < 4; ++i) p[i] = m.node_position(c[i]);
  auto ang = [](glm::dvec3 u, glm::dvec3 v) { return std::acos(std::clamp(glm::dot(glm::normalize(u), glm::normalize(v)), -1.0, 1.0)) * 180 / std::numbers::pi; };
  return std::max(ang(glm::cross(p[1] - p[0], p[2] - p[0]), glm::cross(p[3] - p[2], p[0] - p[2])),
                  ang(glm::cross(p[2] - p[1], p[3] - p[1]), glm::cross(p[0] - p[3], p[1] - p[3])));
}

}  // namespace

TEST(CliUnwarp, W1000BelowTenDegreesKeepsEveryOtherCardAndNeverRaisesFailures) {
  const auto out = (test::case_dir("cli_unwarp") / "w1000_unwarped.dat").string();
  const auto r = test::run_command(test::tessera_cmd() + " fe unwarp '" + w1000 + "' -o '" + out + "' --json --warping-limit 10");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"seconds", "nodes_moved", "max_displacement", "max_surface_distance", "failing_before", "failing_after"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_GT(j["nodes_moved"].get<int>(), 0);
  for (const auto& [k, v] : j["failing_before"].items()) EXPECT_LE(j["failing_after"][k].get<int>(), v.get<int>()) << k;
  std::set<std::int64_t> reported;
  for (const auto& q : j["remaining"]) reported.insert(q["element"].get<std::int64_t>());

  const fe::FeModel before = io::read_fe_model(w1000), after = io::read_fe_model(out);
  ASSERT_EQ(after.shell_count(), before.shell_count());
  int above_before = 0, above_after = 0;
  for (std::size_t s = 0; s < after.shell_count(); ++s) {
    if (after.shell_corner_count(s) != 4) continue;
    above_before += warp_deg(before, s) > 10;
    if (warp_deg(after, s) > 10 + 1e-6) {
      ++above_after;
      EXPECT_TRUE(reported.count(after.shell_id(s))) << "element " << after.shell_id(s) << " above the limit but not reported";
    }
  }
  EXPECT_GT(above_before, 0);
  EXPECT_LT(above_after, above_before);
  int moved = 0;
  for (std::size_t n = 0; n < after.node_count(); ++n) moved += glm::length(after.node_position(n) - before.node_position(n)) > 1e-9;
  EXPECT_GT(moved, 0);

  // Every line that is not part of a GRID card (a moved one is rewritten as GRID* with its "*"
  // continuation) is byte-identical and in the same order.
  auto non_grid = [](const std::vector<std::string>& v) {
    std::vector<std::string> o;
    bool in_grid = false;
    for (const auto& l : v) {
      const bool grid = l.rfind("GRID", 0) == 0 || (in_grid && l.rfind("*", 0) == 0);
      in_grid = grid;
      if (!grid) o.push_back(l);
    }
    return o;
  };
  const auto in_lines = lines_of(w1000), out_lines = lines_of(out);
  EXPECT_EQ(non_grid(in_lines), non_grid(out_lines));
  std::multiset<std::string> in_grids(in_lines.begin(), in_lines.end());
  int changed_grids = 0;
  for (const auto& l : out_lines)
    if (l.rfind("GRID", 0) == 0 && !in_grids.count(l)) ++changed_grids;
  EXPECT_GT(changed_grids, 0);
  EXPECT_LE(changed_grids, j["nodes_moved"].get<int>());
}

TEST(CliUnwarp, PartRestrictionMovesOnlyThatPartsNodes) {
  const fe::FeModel before = io::read_fe_model(w1000);
  // The part with the most warped quads above 10 deg.
  std::vector<int> per_part(before.part_count(), 0);
  for (std::size_t s = 0; s < before.shell_count(); ++s)
    if (before.shell_corner_count(s) == 4 && warp_deg(before, s) > 10) ++per_part[std::size_t(before.shell_part(s))];
  const auto p = std::size_t(std::max_element(per_part.begin(), per_part.end()) - per_part.begin());
  ASSERT_GT(per_part[p], 0);
  const auto out = (test::case_dir("cli_unwarp") / "w1000_part.dat").string();
  const auto r = test::run_command(test::tessera_cmd() + " fe unwarp '" + w1000 + "' -o '" + out + "' --warping-limit 10 --part " +
                                   std::to_string(before.part(p).id));
  ASSERT_EQ(r.rc, 0) << r.err;
  const fe::FeModel after = io::read_fe_model(out);
  std::vector<std::uint8_t> in_part(before.node_count(), 0);
  for (auto s : before.part_shells(std::int32_t(p))) {
    const auto c = before.shell_corners(std::size_t(s));
    for (int i = 0; i < before.shell_corner_count(std::size_t(s)); ++i) in_part[std::size_t(c[i])] = 1;
  }
  int moved = 0;
  for (std::size_t n = 0; n < after.node_count(); ++n)
    if (glm::length(after.node_position(n) - before.node_position(n)) > 1e-9) {
      ++moved;
      EXPECT_TRUE(in_part[n]) << "node " << before.node_id(n) << " outside the part moved";
    }
  EXPECT_GT(moved, 0);
}

TEST(CliUnwarp, BadArgumentsExitOneWithAMessage) {
  const auto out = (test::case_dir("cli_unwarp") / "x.dat").string();
  auto r = test::run_command(test::tessera_cmd() + " fe unwarp '" + w1000 + "' -o '" + out + "' --part 987654");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("987654"), std::string::npos) << r.err;
  r = test::run_command(test::tessera_cmd() + " fe unwarp /nonexistent/deck.bdf -o '" + out + "'");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("/nonexistent/deck.bdf"), std::string::npos) << r.err;
  r = test::run_command(test::tessera_cmd() + " fe unwarp '" + w1000 + "' -o '" + out + "' --warping-limit 200");
  EXPECT_NE(r.rc, 0);
  EXPECT_FALSE(std::filesystem::exists(out));
}
