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

namespace {

// The flat part (every shell normal within about 2.5 deg of their mean) with the most shells, and that mean normal.
std::pair<std::int32_t, glm::dvec3> largest_flat_part(const fe::FeModel& m) {
  std::vector<glm::dvec3> sum(m.part_count(), glm::dvec3(0));
  std::vector<std::vector<glm::dvec3>> normals(m.part_count());
  for (std::size_t s = 0; s < m.shell_count(); ++s) {
    const auto c = m.shell_corners(s);
    glm::dvec3 n = glm::cross(m.node_position(std::size_t(c[1])) - m.node_position(std::size_t(c[0])),
                              m.node_position(std::size_t(c[2])) - m.node_position(std::size_t(c[0])));
    n = glm::normalize(n);
    if (!normals[std::size_t(m.shell_part(s))].empty() && glm::dot(n, normals[std::size_t(m.shell_part(s))][0]) < 0) n = -n;
    normals[std::size_t(m.shell_part(s))].push_back(n);
    sum[std::size_t(m.shell_part(s))] += n;
  }
  std::int32_t best = -1;
  std::size_t best_count = 0;
  for (std::size_t p = 0; p < m.part_count(); ++p) {
    if (normals[p].size() <= best_count) continue;
    const glm::dvec3 mean = glm::normalize(sum[p]);
    double spread = 0;
    for (const auto& n : normals[p]) spread = std::max(spread, 1.0 - glm::dot(n, mean));
    if (spread < 1e-3) best_count = normals[p].size(), best = std::int32_t(p);
  }
  return {best, glm::normalize(sum[std::size_t(best)])};
}

bool is_neutral(int r, int g, int b) { return std::abs(r - g) <= 6 && b >= r && b - r <= 15 && !test::is_background(r, g, b); }  // 200,200,205 lit
bool is_ramp_top(int r, int g, int b) { return r > 100 && g > 90 && r > b + 80 && g > b + 80; }  // viridis' yellow end #fde725, lit

}  // namespace

// The deviation map (thesis Fig. 2.18) of the relaxed deck against the original, named by the
// session key "reference". Relaxation keeps every node on the original surface, so with the
// lower limit at 0.05 model units the map is neutral grey throughout; then the test lifts the
// largest flat part of the relaxed deck by 2 units along its normal (nodes found and moved
// here, not by the code under test), and the map takes the ramp's top end (upper limit 2) there.
TEST_P(RelaxGolden, DeviationMapOfRelaxedDeck) {
  const auto backend = GetParam();
  const test::RelaxedDeck relaxed = test::relax_w1000(test::case_dir("golden"));
  auto session = [&](const std::filesystem::path& deck, const std::string& name) {
    nlohmann::json s = {{"format", "tessera-session"}, {"version", 1}, {"workspace", "fe"},
                        {"viewport", {{"width", 640}, {"height", 480}}}, {"camera", {{"view", "iso"}, {"fit", true}, {"fov_y_deg", 30}}}};
    s["fe"]["documents"] = {{{"path", deck.filename().string()}, {"layers", {{{"type", "deviation"}}}},
                             {"reference", std::filesystem::relative(test::w1000_deck(), relaxed.dir).string()},
                             {"lower", 0.05}, {"upper", 2.0}}};
    const auto path = relaxed.dir / (name + ".json");
    io::write_file_atomic(path, s.dump(2));
    return path;
  };
  const Image on_surface = app::render_session(session(relaxed.deck, "w1000_relaxed_deviation"), {.backend = backend});

  fe::FeModel lifted = relaxed.relaxed;
  const auto [part, normal] = largest_flat_part(lifted);
  std::vector<std::int32_t> nodes;
  for (std::size_t s = 0; s < lifted.shell_count(); ++s)
    if (lifted.shell_part(s) == part)
      for (int k = 0; k < lifted.shell_corner_count(s); ++k) nodes.push_back(lifted.shell_corners(s)[k]);
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  std::vector<glm::dvec3> moved;
  for (auto n : nodes) moved.push_back(lifted.node_position(std::size_t(n)) + 2.0 * normal);
  lifted.apply_node_moves(nodes, moved);
  const auto lifted_deck = relaxed.dir / "w1000_lifted.dat";
  io::write_fe_model(lifted, lifted_deck);
  const Image off_surface = app::render_session(session(lifted_deck, "w1000_lifted_deviation"), {.backend = backend});

  if (!(test::updating_goldens() && backend != render::Backend::egl)) {
    for (auto [img, name] : {std::pair{&on_surface, "w1000_relaxed_deviation"}, std::pair{&off_surface, "w1000_lifted_deviation"}}) {
      const auto outcome = test::compare_with_golden(*img, name);
      EXPECT_TRUE(outcome.matched) << name << " on " << render::to_string(backend) << ": " << outcome.message;
    }
  }
  const double fg = double(test::foreground(on_surface));
  EXPECT_GT(fg, 0.05 * on_surface.width * on_surface.height);
  EXPECT_GT(double(test::count(on_surface, is_neutral)), 0.97 * fg) << "relaxed nodes stay on the surface: below the lower limit";
  EXPECT_EQ(test::count(on_surface, is_ramp_top), 0u);
  EXPECT_GT(test::count(off_surface, is_ramp_top), 500u) << nodes.size() << " nodes of part index " << part << " lifted by 2";
  EXPECT_GT(double(test::count(off_surface, is_neutral)), 0.3 * fg) << "the rest stays neutral";
}
