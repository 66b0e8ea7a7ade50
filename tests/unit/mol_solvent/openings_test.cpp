// Openings of a pathline ROI (AQUA-DUCT inlets): entry / exit points grouped by single linkage,
// IN counted only for visits that came in, OUT only for visits that went out.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "tessera/mol/solvent/pathline_openings.hpp"

namespace tessera::mol {
namespace {

TEST(PathlineOpenings, EntriesAndExitsGroupIntoOpeningsWithInAndOutCounts) {
  const std::vector<OpeningVisit> visits = {
      {.entry = {10, 0, 0}, .exit = {-10, 0, 0}, .entered = true, .left = true},
      {.entry = {10, 0.5, 0}, .exit = {-10, 0.4, 0}, .entered = true, .left = true},
      {.entry = {0, 3, 0}, .exit = {10, -0.5, 0}, .entered = false, .left = true},  // inside at frame 0
      {.entry = {-10, -0.5, 0}, .exit = {0, 10, 0}, .entered = true, .left = false},  // inside at the end
  };
  const auto r = find_openings(visits);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_EQ(r.openings.size(), 4u);  // +x, -x, the frame-0 point, the last-frame point
  const auto& px = r.openings[0];
  const auto& mx = r.openings[1];
  EXPECT_NEAR(glm::length(px.centre - glm::dvec3(10, 0, 0)), 0.0, 1e-12);  // (10,0) (10,.5) (10,-.5)
  EXPECT_EQ(px.point_count, 3u);
  EXPECT_EQ(px.in_count, 2u);
  EXPECT_EQ(px.out_count, 1u);
  EXPECT_EQ(mx.point_count, 3u);
  EXPECT_EQ(mx.in_count, 1u);
  EXPECT_EQ(mx.out_count, 2u);
  EXPECT_EQ(r.openings[2].in_count + r.openings[2].out_count, 0u) << "a frame-0 point is no entry";
  EXPECT_EQ(r.openings[3].in_count + r.openings[3].out_count, 0u) << "a last-frame point is no exit";
  EXPECT_EQ(r.entry_opening, (std::vector<std::uint32_t>{0, 0, 2, 1}));
  EXPECT_EQ(r.exit_opening, (std::vector<std::uint32_t>{1, 1, 0, 3}));
  std::size_t in = 0, out = 0, points = 0;
  for (const auto& o : r.openings) {
    in += o.in_count;
    out += o.out_count;
    points += o.point_count;
  }
  EXPECT_EQ(in, 3u);
  EXPECT_EQ(out, 3u);
  EXPECT_EQ(points, 8u);
}

TEST(PathlineOpenings, SingleLinkageChainsPointsWithinTheMergeDistance) {
  std::vector<OpeningVisit> visits;
  for (int k = 0; k < 3; ++k) visits.push_back({.entry = {3.0 * k, 0, 0}, .exit = {3.0 * k, 50, 0}, .entered = true, .left = true});
  PathlineOpeningParams p;
  p.merge_distance = 3.5;  // 0-3-6 chain into one opening although 0 and 6 are 6 Å apart
  const auto chained = find_openings(visits, p);
  ASSERT_TRUE(chained.status.ok());
  EXPECT_EQ(chained.openings.size(), 2u);
  EXPECT_EQ(chained.openings[0].in_count, 3u);
  EXPECT_NEAR(chained.openings[0].centre.x, 3.0, 1e-12);
  p.merge_distance = 2.5;
  const auto apart = find_openings(visits, p);
  EXPECT_EQ(apart.openings.size(), 6u);
  p.merge_distance = 3.0;  // inclusive: exactly 3 Å apart still links
  EXPECT_EQ(find_openings(visits, p).openings.size(), 2u);
}

TEST(PathlineOpenings, VisitPointsComeFromTheInsideFramesOfAnExtendedPath) {
  Pathline v;
  v.path_first_frame = 3;
  v.first_frame = 5;
  v.last_frame = 7;
  for (int f = 3; f <= 9; ++f) v.positions.push_back({float(f), 0, 0});  // extended 2 frames each side
  const OpeningVisit o = opening_visit(v, 20);
  EXPECT_EQ(o.entry, glm::dvec3(5, 0, 0));
  EXPECT_EQ(o.exit, glm::dvec3(7, 0, 0));
  EXPECT_TRUE(o.entered);
  EXPECT_TRUE(o.left);
  v.first_frame = v.path_first_frame = 0;
  v.last_frame = 7;
  const OpeningVisit o2 = opening_visit(v, 8);
  EXPECT_FALSE(o2.entered);
  EXPECT_FALSE(o2.left);
}

TEST(PathlineOpenings, BadInputGivesAStatus) {
  std::vector<OpeningVisit> visits = {{.entry = {0, 0, 0}, .exit = {1, 1, 1}}};
  PathlineOpeningParams p;
  p.merge_distance = -1.0;
  EXPECT_EQ(find_openings(visits, p).status.code, StatusCode::invalid_input);
  visits[0].exit.y = std::nan("");
  const auto r = find_openings(visits);
  EXPECT_EQ(r.status.code, StatusCode::invalid_input);
  EXPECT_NE(r.status.message.find("visit 0"), std::string::npos);
  EXPECT_TRUE(find_openings({}).status.ok());
}

}  // namespace
}  // namespace tessera::mol
