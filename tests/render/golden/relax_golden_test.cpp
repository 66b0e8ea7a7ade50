// Issue 10's golden pair: W1000 coloured by minimum angle before (the w1000_min_angle session) and
// after spring-mass relaxation. The "after" deck is made here by fe::relax and written beside a
// copy of the session that names it, so the reference follows the relaxation code: a change in
// relax that moves nodes shows up as a changed picture.
#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

#include "golden.hpp"
#include "golden_content.hpp"
#include "relaxed_deck.hpp"
#include "tessera/app/headless.hpp"
#include "test_paths.hpp"

using namespace tessera;

namespace {

// Smallest interior angle of a shell from its corners, degrees: the angle between the two edges
// at each corner (what docs/quality.md calls min_angle), counted here rather than by fe/quality.
double min_corner_angle(const fe::FeModel& m, std::size_t s) {
  const int n = m.shell_corner_count(s);
  const auto c = m.shell_corners(s);
  double worst = 180;
  for (int k = 0; k < n; ++k) {
    const glm::dvec3 p = m.node_position(std::size_t(c[k]));
    const glm::dvec3 a = m.node_position(std::size_t(c[(k + 1) % n])) - p, b = m.node_position(std::size_t(c[(k + n - 1) % n])) - p;
    const double cosine = glm::dot(a, b) / (glm::length(a) * glm::length(b));
    worst = std::min(worst, glm::degrees(std::acos(std::clamp(cosine, -1.0, 1.0))));
  }
  return worst;
}

int shells_below(const fe::FeModel& m, double deg) {
  int n = 0;
  for (std::size_t s = 0; s < m.shell_count(); ++s) n += min_corner_angle(m, s) < deg;
  return n;
}

}  // namespace

class RelaxGolden : public ::testing::TestWithParam<render::Backend> {};

// Before and after on one ramp (min angle 30 .. 90 deg, violet to yellow): relaxation evens the
// elements out, so fewer shells lie in the lower half of the ramp (below 60 deg, counted from the
// corners above) and fewer pixels are bluish; the nodes stay on the surface, so the silhouette is
// the same.
TEST_P(RelaxGolden, MinAngleBeforeAndAfter) {
  const auto backend = GetParam();
  const auto before_session = test::source_dir("tests/sessions/w1000_min_angle.json");
  const test::RelaxedDeck relaxed = test::relax_w1000(test::case_dir("golden"));
  const auto after_session = relaxed.dir / "w1000_relaxed_min_angle.json";
  test::write_session_for(before_session, relaxed.deck, after_session);

  const Image before = app::render_session(before_session, {.backend = backend});
  const Image after = app::render_session(after_session, {.backend = backend});
  if (!(test::updating_goldens() && backend != render::Backend::egl)) {
    const auto outcome = test::compare_with_golden(after, "w1000_relaxed_min_angle");
    EXPECT_TRUE(outcome.matched) << "w1000_relaxed_min_angle on " << render::to_string(backend) << ": " << outcome.message;
  }

  const int low_before = shells_below(relaxed.original, 60.0), low_after = shells_below(relaxed.relaxed, 60.0);
  ASSERT_LT(low_after, low_before) << "the premise: relaxation leaves fewer shells below 60 deg";
  const auto fg_before = test::foreground(before), fg_after = test::foreground(after);
  const double area = double(before.width) * before.height;
  EXPECT_GT(double(fg_before), 0.05 * area);
  EXPECT_GT(double(fg_after), 0.05 * area);
  EXPECT_NEAR(double(fg_after), double(fg_before), 0.03 * double(fg_before)) << "same silhouette";
  const auto bad_before = test::count(before, test::is_bluish), bad_after = test::count(after, test::is_bluish);
  EXPECT_GT(bad_before, 500u);
  EXPECT_LT(double(bad_after), 0.95 * double(bad_before)) << low_before << " -> " << low_after << " shells below 60 deg";
  // No shell's smallest angle is below the 10 deg hard limit (docs/quality.md) before or after: no red.
  EXPECT_EQ(shells_below(relaxed.original, 10.0), 0);
  EXPECT_EQ(shells_below(relaxed.relaxed, 10.0), 0);
  EXPECT_EQ(test::count(after, test::is_red), 0u);
}

INSTANTIATE_TEST_SUITE_P(Backends, RelaxGolden, ::testing::Values(render::Backend::egl, render::Backend::osmesa),
                         [](const auto& info) { return std::string(render::to_string(info.param)); });
