// Whole-model quality: typed arrays, flags, report, warp highlight data, profiles and colours on
// small models built in code.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tessera/fe/quality/quality.hpp"
#include "tessera/fe/quality/quality_analysis.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "tessera/fe/quality/quality_colors.hpp"
#include "tessera/io/fe/quality_json.hpp"
#include "tessera/fe/quality/quality_report.hpp"
#include "tessera/fe/quality/quality_warp.hpp"
#include "test_paths.hpp"
#include "vtk_oracle.hpp"

using namespace tessera;
using namespace tessera::fe;

namespace {

// Part 1: a flat unit square and a square with corner 3 lifted by `lift`; part 2: one sliver triangle.
FeModel small_model(double lift) {
  FeModel m;
  const int p1 = m.push_part({.id = 1, .name = "flat"});
  const int p2 = m.push_part({.id = 2, .name = "sliver"});
  const glm::dvec3 pts[] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}, {2, 1, lift}, {3, 0, 0}, {3, 0.05, 0}};
  for (int i = 0; i < 8; ++i) m.push_node(i + 1, pts[i]);
  m.push_shell(10, p1, {0, 1, 2, 3}, "CQUAD4");
  m.push_shell(11, p1, {1, 4, 5, 2}, "CQUAD4");
  m.push_shell(12, p2, {4, 6, 7, -1}, "CTRIA3");
  return m;
}

}  // namespace

TEST(ModelQuality, ArraysMatchVtkAndHandValues) {
  const FeModel m = small_model(1.0);
  const QualityResult r = compute_quality(m);
  ASSERT_TRUE(r.status.ok());
  ASSERT_EQ(r.field.size(), 3u);
  EXPECT_EQ(r.quad_count, 2);
  EXPECT_EQ(r.tria_count, 1);
  // VTK's vtkMeshQuality (and the oracle script's numpy diagonal/median ratios) on the same corners.
  auto at = [&](int n) { return m.node_position(std::size_t(n)); };
  std::vector<test::VtkQuad> vq;
  std::vector<test::VtkTria> vt;
  test::run_vtk_oracle({{at(0), at(1), at(2), at(3)}, {at(1), at(4), at(5), at(2)}}, {{at(4), at(6), at(7)}}, "model_quality", vq, vt);
  ASSERT_EQ(vq.size(), 2u);
  ASSERT_EQ(vt.size(), 1u);
  for (std::size_t s = 0; s < 2; ++s) {
    SCOPED_TRACE("quad " + std::to_string(s));
    const auto& v = vq[s];
    EXPECT_NEAR(r.field[Metric::distortion][s], v.diagonal_ratio, 1e-12);
    EXPECT_NEAR(r.field[Metric::aspect][s], 1.0 / v.edge_ratio, 1e-12);
    EXPECT_NEAR(r.field[Metric::edge_ratio][s], v.edge_ratio, 1e-12);
    EXPECT_NEAR(r.field[Metric::min_angle][s], v.min_angle, 1e-9);
    EXPECT_NEAR(r.field[Metric::max_angle][s], v.max_angle, 1e-9);
    EXPECT_NEAR(r.field[Metric::warping][s], std::acos(std::clamp(std::cbrt(v.warpage), -1.0, 1.0)) * 180 / M_PI, 1e-5);
    EXPECT_NEAR(r.field[Metric::skew][s], v.skew, 1e-12);
    EXPECT_NEAR(r.field[Metric::taper][s], v.taper, 1e-12);
    EXPECT_NEAR(r.field[Metric::scaled_jacobian][s], v.scaled_jacobian, 1e-12);
  }
  EXPECT_NEAR(r.field[Metric::distortion][2], vt[0].median_ratio, 1e-12);
  EXPECT_NEAR(r.field[Metric::edge_ratio][2], vt[0].edge_ratio, 1e-12);
  EXPECT_NEAR(r.field[Metric::min_angle][2], vt[0].min_angle, 1e-9);
  EXPECT_NEAR(r.field[Metric::max_angle][2], vt[0].max_angle, 1e-9);
  EXPECT_NEAR(r.field[Metric::scaled_jacobian][2], vt[0].scaled_jacobian, 1e-12);
  EXPECT_EQ(r.field[Metric::warping][2], 0.0);  // a triangle is flat
  EXPECT_TRUE(std::isnan(r.field[Metric::skew][2]) && std::isnan(r.field[Metric::taper][2]));  // not defined for triangles
  // By hand: the unit square is ideal; the lifted quad has edges 1, sqrt 2, sqrt 2, 1 and diagonals
  // sqrt 3, sqrt 2; the sliver's smallest angle is atan(0.05).
  for (Metric k : {Metric::distortion, Metric::aspect, Metric::edge_ratio, Metric::scaled_jacobian}) EXPECT_NEAR(r.field[k][0], 1.0, 1e-12) << metric_name(k);
  EXPECT_NEAR(r.field[Metric::min_angle][0], 90.0, 1e-12);
  EXPECT_NEAR(r.field[Metric::warping][0], 0.0, 1e-12);
  EXPECT_NEAR(r.field[Metric::aspect][1], 1 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(r.field[Metric::distortion][1], std::sqrt(2.0 / 3.0), 1e-12);
  EXPECT_NEAR(r.field[Metric::min_angle][2], std::atan(0.05) * 180 / M_PI, 1e-9);
  // Lifted square: warping 60 deg (> 45 hard); sliver: min angle ~2.9 deg (< 10 hard).
  EXPECT_NEAR(r.field[Metric::warping][1], 60.0, 1e-10);
  EXPECT_TRUE(r.field.hard_fail[1] & metric_bit(Metric::warping));
  EXPECT_TRUE(r.field.hard_fail[2] & metric_bit(Metric::min_angle));
  EXPECT_EQ(r.field.hard_fail[0], 0);
  EXPECT_EQ(r.hard_failing_counts[int(Metric::warping)], 1);
  EXPECT_EQ(r.hard_failing_element_count, 2);
}

// A trapezoid: principal axes of different lengths (|X1| = 3, |X2| = 2) and |X12| = 1, so taper
// 1/min = 0.5 tells min from max (1/3) and from the other axis; the squares above cannot.
TEST(ModelQuality, TrapezoidTaperAgainstVtkAndHand) {
  FeModel m;
  const int p = m.push_part({.id = 1, .name = "trapezoid"});
  const glm::dvec3 pts[] = {{0, 0, 0}, {2, 0, 0}, {1.5, 1, 0}, {0.5, 1, 0}};
  for (int i = 0; i < 4; ++i) m.push_node(i + 1, pts[i]);
  m.push_shell(1, p, {0, 1, 2, 3}, "CQUAD4");
  const QualityResult r = compute_quality(m);
  ASSERT_TRUE(r.status.ok());
  EXPECT_NEAR(r.field[Metric::taper][0], 0.5, 1e-12);
  EXPECT_NEAR(r.field[Metric::skew][0], 0.0, 1e-12);
  std::vector<test::VtkQuad> vq;
  std::vector<test::VtkTria> vt;
  test::run_vtk_oracle({{pts[0], pts[1], pts[2], pts[3]}}, {}, "trapezoid_taper", vq, vt);
  ASSERT_EQ(vq.size(), 1u);
  EXPECT_NEAR(r.field[Metric::taper][0], vq[0].taper, 1e-12);
}

TEST(ModelQuality, ReportCountsWorstAndHistogramsPerPart) {
  const FeModel m = small_model(0.2);  // warping acos(1/1.04) = 15.9 deg: beyond target, within hard
  const QualityResult r = compute_quality(m);
  const QualityReport rep = build_quality_report(m, r);
  EXPECT_EQ(rep.shell_count, 3);
  const CriterionStats& w = rep.criteria[int(Metric::warping)];
  EXPECT_EQ(w.element_count, 3);
  EXPECT_EQ(w.hard_failing_count, 0);
  EXPECT_EQ(w.target_failing_count, 1);
  EXPECT_NEAR(w.worst, std::acos(1 / 1.04) * 180 / M_PI, 1e-10);
  EXPECT_EQ(w.worst_shell, 1);
  EXPECT_EQ(w.histogram.counts[0], 2);  // 0 deg twice (flat quad, triangle) in [0, 5)
  EXPECT_EQ(w.histogram.counts[3], 1);  // 15.9 deg in [15, 20)
  int total = w.histogram.below + w.histogram.above;
  for (int c : w.histogram.counts) total += c;
  EXPECT_EQ(total, w.element_count);
  EXPECT_EQ(rep.criteria[int(Metric::skew)].element_count, 2);  // not applicable to the triangle
  ASSERT_EQ(rep.parts.size(), 2u);
  EXPECT_EQ(rep.parts[0].shell_count, 2);
  EXPECT_EQ(rep.parts[1].tria_count, 1);
  EXPECT_EQ(rep.parts[1].criteria[int(Metric::min_angle)].hard_failing_count, 1);
  EXPECT_EQ(rep.parts[0].criteria[int(Metric::min_angle)].hard_failing_count, 0);
  EXPECT_EQ(rep.parts[0].criteria[int(Metric::min_angle)].worst, r.field[Metric::min_angle][1]);  // lifted quad
  EXPECT_LT(r.field[Metric::min_angle][1], 90.0);
  EXPECT_TRUE(rep.hard_violation());
}

TEST(ModelQuality, ApplyProfileRecountsWithoutRecomputing) {
  const FeModel m = small_model(1.0);
  QualityResult r = compute_quality(m);
  QualityProfile lax = QualityProfile::thesis();
  lax[Metric::warping].hard_max = 70.0;
  lax[Metric::min_angle].hard_min = 1.0;
  apply_profile(r, lax);
  EXPECT_EQ(r.hard_failing_element_count, 1);  // the sliver's aspect and distortion still fail
  EXPECT_EQ(r.hard_failing_counts[int(Metric::warping)], 0);
  EXPECT_EQ(r.target_failing_counts[int(Metric::warping)], 1);
  EXPECT_EQ(r.profile, lax);
}

TEST(ModelQuality, NonFiniteCornersFailEveryCriterion) {
  FeModel m = small_model(0);
  const std::int32_t bad = m.push_node(99, {std::nan(""), 0, 0});
  m.push_shell(13, 0, {0, 1, bad, 3}, "CQUAD4");
  const QualityResult r = compute_quality(m);
  EXPECT_EQ(r.field.hard_fail[3], (1u << metric_count) - 1);
  EXPECT_EQ(r.hard_failing_element_count, 2);  // the sliver and the NaN quad
  const QualityReport rep = build_quality_report(m, r);
  EXPECT_EQ(rep.criteria[int(Metric::warping)].hard_failing_count, 1);
  EXPECT_EQ(rep.criteria[int(Metric::warping)].element_count, 3);  // NaN values are not in the statistics
}

TEST(ModelQuality, CancelledComputationReportsCancelled) {
  const FeModel m = small_model(0);
  Progress p;
  p.cancel();
  EXPECT_EQ(compute_quality(m, {}, p).status.code, StatusCode::cancelled);
}

TEST(WarpHighlight, ThickDiagonalIsTheMoreWarpedSplitAndColoursFollowLimits) {
  const FeModel m = small_model(1.0);
  const auto hl = warp_highlights(m, WarpHighlightParams::from_profile(QualityProfile::thesis())).highlights;
  ASSERT_EQ(hl.size(), 1u);  // the flat quad is not warped, triangles never are
  const WarpHighlight& h = hl[0];
  EXPECT_EQ(h.shell, 1);
  // Corners 1 4 5 2 with node 5 (corner 2) lifted: the split along the diagonal through the lifted
  // corner, 1-5, gives 60 deg, the split along 4-2 gives 54.7 deg.
  EXPECT_EQ(h.thick.nodes, (std::array<std::int32_t, 2>{1, 5}));
  EXPECT_EQ(h.thin.nodes, (std::array<std::int32_t, 2>{4, 2}));
  EXPECT_NEAR(h.thick.warping_deg, 60.0, 1e-10);
  EXPECT_NEAR(h.thin.warping_deg, std::acos(1 / std::sqrt(3.0)) * 180 / M_PI, 1e-10);
  EXPECT_EQ(h.severity(), WarpSeverity::beyond_limit);                   // red
  EXPECT_EQ(h.thin.severity, WarpSeverity::beyond_limit);
  WarpHighlightParams lax{.warped_above_deg = 15, .hard_limit_deg = 58};
  const auto hl2 = warp_highlights(m, lax).highlights;
  ASSERT_EQ(hl2.size(), 1u);
  EXPECT_EQ(hl2[0].thick.severity, WarpSeverity::beyond_limit);
  EXPECT_EQ(hl2[0].thin.severity, WarpSeverity::within_limit);  // yellow
  EXPECT_TRUE(warp_highlights(m, {.warped_above_deg = 61, .hard_limit_deg = 90}).highlights.empty());
}

TEST(QualityProfile, ThesisDefaults) {
  const QualityProfile p = QualityProfile::thesis();
  EXPECT_EQ(p[Metric::distortion].hard_min, 0.4);
  EXPECT_EQ(p[Metric::aspect].hard_min, 0.5);
  EXPECT_EQ(p[Metric::min_angle].hard_min, 10.0);
  EXPECT_EQ(p[Metric::min_angle].target_min, 40.0);
  EXPECT_EQ(p[Metric::max_angle].target_max, 140.0);
  EXPECT_EQ(p[Metric::warping].hard_max, 45.0);
  EXPECT_EQ(p[Metric::warping].target_max, 15.0);
  EXPECT_EQ(check_limits(p[Metric::warping], 45.0), LimitCheck::outside_target);  // the limit itself is allowed
  EXPECT_EQ(check_limits(p[Metric::warping], 45.01), LimitCheck::beyond_hard);
  EXPECT_EQ(check_limits(p[Metric::warping], 15.0), LimitCheck::ok);
  EXPECT_EQ(check_limits(p[Metric::skew], std::nan("")), LimitCheck::ok);
}

TEST(QualityProfile, JsonRoundTripAndFile) {
  QualityProfile p = QualityProfile::thesis();
  p.name = "strict";
  p[Metric::warping].hard_max = 10.0;
  p[Metric::taper] = {};
  EXPECT_EQ(quality_profile_from_json(to_json(p)), p);
  const auto path = test::out_dir("fe_quality") / "strict.json";
  io::write_file_atomic(path, to_json(p).dump(2));
  EXPECT_EQ(load_quality_profile(path), p);
}

TEST(QualityProfile, PartialJsonOverridesTheThesisBase) {
  const QualityProfile p = quality_profile_from_json(
      nlohmann::json::parse(R"({"name":"w30","limits":{"warping":{"hard_max":30}}})"));
  EXPECT_EQ(p.name, "w30");
  EXPECT_EQ(p[Metric::warping].hard_max, 30.0);
  EXPECT_FALSE(p[Metric::warping].target_max.has_value());  // a listed metric is replaced whole
  EXPECT_EQ(p[Metric::min_angle], QualityProfile::thesis()[Metric::min_angle]);
  const QualityProfile none = quality_profile_from_json(nlohmann::json::parse(R"({"base":"none"})"));
  EXPECT_EQ(none[Metric::min_angle], MetricLimits{});
}

TEST(QualityProfile, BadJsonIsRejectedWithWhereAndWhat) {
  auto err = [](const char* text) {
    try {
      quality_profile_from_json(nlohmann::json::parse(text), "p.json");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(err(R"({"limits":{"warpage":{}}})").find("unknown metric \"warpage\""), std::string::npos);
  EXPECT_NE(err(R"({"limits":{"warping":{"max":3}}})").find("unknown bound \"max\""), std::string::npos);
  EXPECT_NE(err(R"({"limits":{"warping":{"hard_max":"x"}}})").find("expected a number"), std::string::npos);
  EXPECT_NE(err(R"({"base":"ansa"})").find("\"base\""), std::string::npos);
  EXPECT_NE(err(R"([1])").find("p.json"), std::string::npos);
  const auto path = test::out_dir("fe_quality") / "broken.json";
  io::write_file_atomic(path, "{\n  \"name\": \"x\",\n  \"limits\": {,}\n}\n");
  try {
    load_quality_profile(path);
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.where().line, 3);
  }
}

TEST(QualityColors, RampEndsNaNAndFailingOverride) {
  const std::vector<double> v{0.0, 1.0, 0.5, std::nan(""), -5.0, 7.0, 0.25};
  QualityColorParams p;  // viridis over [0, 1]
  std::vector<std::uint16_t> flags(v.size(), 0);
  flags[6] = metric_bit(Metric::warping);
  p.hard_fail = flags.data();
  p.fail_mask = metric_bit(Metric::warping);
  const std::vector<Rgba> c = quality_colors(v, p);
  EXPECT_EQ(c[0], pack_rgbaf(0.2670f, 0.0049f, 0.3294f));  // viridis(0), matplotlib
  EXPECT_EQ(c[1], pack_rgbaf(0.9932f, 0.9062f, 0.1439f));  // viridis(1)
  const Rgba mid = ramp_color(ColorRamp::viridis, 0.5);  // through the 256-entry table: within 1 step
  EXPECT_LE(std::abs(int(green(c[2])) - int(green(mid))), 1);
  EXPECT_LE(std::abs(int(blue(c[2])) - int(blue(mid))), 1);
  EXPECT_EQ(c[3], p.not_applicable);
  EXPECT_EQ(c[4], c[0]);  // clamped
  EXPECT_EQ(c[5], c[1]);
  EXPECT_EQ(c[6], p.fail_color);
  // Reversed range: warping 45 -> 0 puts 0 deg at the bright end.
  const QualityColorParams w = default_color_params(Metric::warping);
  EXPECT_EQ(quality_colors(std::vector<double>{0.0}, w)[0], c[1]);
  // Viridis lightness rises monotonically (perceptual ramp).
  double last = -1;
  for (int i = 0; i <= 32; ++i) {
    const Rgba x = ramp_color(ColorRamp::viridis, i / 32.0);
    const double lum = 0.2126 * red(x) + 0.7152 * green(x) + 0.0722 * blue(x);
    EXPECT_GT(lum, last);
    last = lum;
  }
}

TEST(QualityColors, LegendTicksAreNiceAndInsideTheRange) {
  const Legend l = make_legend(default_color_params(Metric::warping), "warping [deg]");
  ASSERT_GE(l.ticks.size(), 3u);
  EXPECT_EQ(l.ticks.front().value, 0.0);
  EXPECT_EQ(l.ticks.front().label, "0");
  EXPECT_EQ(l.ticks.back().value, 40.0);
  EXPECT_DOUBLE_EQ(l.ticks.front().position, 1.0);  // 0 deg is the hi end of 45 -> 0
  for (const LegendTick& t : l.ticks) {
    EXPECT_EQ(std::fmod(t.value, 10.0), 0.0);
    EXPECT_EQ(t.color, ramp_color(l.ramp, t.position));
  }
  const Legend r = make_legend({.lo = 0, .hi = 1}, "aspect");
  EXPECT_EQ(r.ticks[1].label, "0.2");
  EXPECT_EQ(r.ticks.size(), 6u);
}

TEST(QualityAnalysis, OneCallGivesArraysReportAndHighlightsConsistently) {
  const FeModel m = io::read_fe_model(test::shared_data("fe/pynastran__W1000BOstat.dat"));
  const QualityAnalysis a = analyze_quality(m);
  ASSERT_TRUE(a.status.ok());
  EXPECT_EQ(a.report.shell_count, int(m.shell_count()));
  // Every quad over the 15 deg target is highlighted, and only those; red exactly above 45 deg.
  const auto w = a.quality.field[Metric::warping];
  std::size_t warped = 0;
  for (std::size_t s = 0; s < m.shell_count(); ++s) warped += w[s] > 15.0;
  ASSERT_EQ(a.warped.size(), warped);
  EXPECT_EQ(int(warped), a.report.criteria[int(Metric::warping)].target_failing_count);
  for (const WarpHighlight& h : a.warped) {
    EXPECT_DOUBLE_EQ(h.thick.warping_deg, w[std::size_t(h.shell)]);
    EXPECT_GE(h.thick.warping_deg, h.thin.warping_deg);
    EXPECT_EQ(h.severity(), WarpSeverity::within_limit);  // max 38 deg: all yellow
    const auto c = m.shell_corners(std::size_t(h.shell));
    EXPECT_TRUE((h.thick.nodes == std::array<std::int32_t, 2>{c[0], c[2]}) ||
                (h.thick.nodes == std::array<std::int32_t, 2>{c[1], c[3]}));
    EXPECT_NE(h.thick.nodes, h.thin.nodes);
  }
}
