// Bad input: reported and skipped or refused with a message; never NaN, a crash or a hang.
#include <gtest/gtest.h>

#include <cmath>

#include "relax_support.hpp"
#include "tessera/fe/relax/relax.hpp"
#include "tessera/fe/relax/relax_local.hpp"

using namespace tessera;
using namespace tessera::fe;

namespace {

double flat(double, double) { return 0.0; }

void expect_finite(const RelaxResult& r) {
  for (const auto& p : r.positions) EXPECT_TRUE(std::isfinite(p.x + p.y + p.z));
}

}  // namespace

TEST(RelaxBadInput, NanNodeIsKeptAndItsShellsSkipped) {
  FeModel m = test::grid_model(6, 6, 0.3, flat);
  const std::int32_t bad = 3 * 7 + 3;  // an interior node
  m.apply_node_moves(std::vector<std::int32_t>{bad}, std::vector<glm::dvec3>{{std::nan(""), 0, 0}});
  const RelaxResult r = relax(m, test::boundary_features(m));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.input.nonfinite_node_count, 1);
  EXPECT_EQ(r.input.skipped_shell_count, 4);
  EXPECT_FALSE(r.input.warnings.empty());
  for (std::int32_t v : r.nodes) EXPECT_NE(v, bad);
  expect_finite(r);
  EXPECT_GT(r.nodes_moved_count, 0);
}

TEST(RelaxBadInput, CollapsedAndDuplicateShellsAreReported) {
  FeModel m = test::grid_model(6, 6, 0.3, flat);
  const auto c = m.shell_corners(7);
  m.add_shell({.corners = {c[0], c[1], c[2], c[3]}, .part = 0});  // duplicate of shell 7
  m.add_shell({.corners = {c[0], c[0], c[1], -1}, .part = 0});     // collapsed triangle
  const RelaxResult r = relax(m, test::boundary_features(m));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.input.duplicate_shell_count, 1);
  EXPECT_EQ(r.input.skipped_shell_count, 1);
  for (std::int32_t v : r.nodes) EXPECT_TRUE(v != c[0] && v != c[1]);  // corners of the collapsed shell stay
  expect_finite(r);
}

TEST(RelaxBadInput, SingleElementPartAndNoFreeNodeAreRefusedWithAMessage) {
  FeModel one;
  const int part = one.push_part({.id = 1});
  for (int i = 0; i < 4; ++i) one.push_node(i + 1, {double(i == 1 || i == 2), double(i >= 2), 0});
  one.push_shell(1, part, {0, 1, 2, 3}, "CQUAD4");
  one.finish_read(nullptr);
  const RelaxResult r = relax(one);
  EXPECT_EQ(r.status.code, StatusCode::invalid_input);
  EXPECT_NE(r.status.message.find("no node can move"), std::string::npos) << r.status.message;
  EXPECT_TRUE(r.positions.empty());

  const FeModel m = test::grid_model(6, 6, 0.3, flat);
  const FeatureResult f = test::boundary_features(m);
  std::vector<std::int32_t> corners = f.corner_nodes;  // a selection of corners only
  RelaxParams p;
  p.only_nodes = corners;
  const RelaxResult rc = relax(m, f, p);
  EXPECT_EQ(rc.status.code, StatusCode::invalid_input);
  EXPECT_NE(rc.status.message.find("no node can move"), std::string::npos);
  std::vector<std::int32_t> out_of_range{99999};
  p.only_nodes = out_of_range;
  EXPECT_EQ(relax(m, f, p).status.code, StatusCode::invalid_input);
}

TEST(RelaxBadInput, LocalRelaxRefusesABadStartNode) {
  const FeModel m = test::grid_model(6, 6, 0.3, flat);
  RelaxLocalParams p;
  p.start_node = -1;
  EXPECT_EQ(relax_local(m, test::boundary_features(m), p).status.code, StatusCode::invalid_input);
  p.start_node = 100000;
  EXPECT_EQ(relax_local(m, test::boundary_features(m), p).status.code, StatusCode::invalid_input);
}
