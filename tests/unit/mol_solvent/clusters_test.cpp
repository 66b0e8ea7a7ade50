// Pathline clustering (thesis §3.6.2, Figs. 3.30–3.32) on synthetic paths with known answers:
// slow runs become clusters, path ends helpers, segments between clusters weighted edges with
// Bézier curves that fit the paths and are pushed apart.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "tessera/mol/solvent/pathline_clusters.hpp"

namespace tessera::mol {
namespace {

using Path = std::vector<glm::vec3>;

/// `n` vertices resting at `at`, jittering 0, -j, 0, +j, ... along `axis`: with n = 4m + 1 the
/// first and last vertex lie at `at` and so does the mean of the jitter.
void rest(Path& p, glm::vec3 at, int n, glm::vec3 axis = {0, 0, 1}, float j = 0.2f) {
  constexpr float c[4] = {0.0f, -1.0f, 0.0f, 1.0f};
  for (int k = 0; k < n; ++k) p.push_back(at + c[k % 4] * j * axis);
}
/// `n` vertices moving from the last vertex towards `to` in equal steps (the last one at `to`).
void move(Path& p, glm::vec3 to, int n) {
  const glm::vec3 from = p.back();
  for (int k = 1; k <= n; ++k) p.push_back(from + (to - from) * (float(k) / float(n)));
}

std::vector<PathlineInput> inputs(const std::vector<Path>& paths) {
  std::vector<PathlineInput> in;
  for (const Path& p : paths) in.push_back({.positions = p});
  return in;
}

PathlineClusterParams raw_params() {
  PathlineClusterParams p;
  p.smooth_half_width = 0;  // exact positions: the expected centres hold to rounding
  p.separation = 0.0;
  p.slow_speed = 2.0;  // the synthetic paths rest a few vertices at a time (the defaults are TEM-1's)
  p.min_run = 3;
  return p;
}

const PathEdge* find_edge(const PathlineClusterResult& r, std::uint32_t from, std::uint32_t to) {
  for (const PathEdge& e : r.edges)
    if (e.from == from && e.to == to) return &e;
  return nullptr;
}

TEST(PathlineClusters, TwoPathsRestingTogetherThenLeavingApartGiveOneClusterTwoHelpersTwoEdges) {
  Path a, b;
  rest(a, {0, 0, 0}, 9, {1, 0, 0});
  move(a, {24, 0, 0}, 8);  // 3 Å per ps: fast
  rest(b, {0, 0, 0}, 9, {0, 1, 0});
  move(b, {0, 24, 0}, 8);
  for (int smooth : {0, 2}) {
    PathlineClusterParams p = raw_params();
    p.smooth_half_width = smooth;
    const auto r = cluster_pathlines(inputs({a, b}), 1.0, p);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    ASSERT_EQ(r.clusters.size(), 3u) << "smooth " << smooth;
    EXPECT_FALSE(r.clusters[0].helper);
    EXPECT_NEAR(glm::length(r.clusters[0].centre), 0.0, smooth ? 0.6 : 1e-6);
    EXPECT_EQ(r.clusters[0].path_count, 2u);
    EXPECT_TRUE(r.clusters[1].helper);
    EXPECT_TRUE(r.clusters[2].helper);
    EXPECT_NEAR(glm::length(r.clusters[1].centre - glm::dvec3(24, 0, 0)), 0.0, 1e-5);
    EXPECT_NEAR(glm::length(r.clusters[2].centre - glm::dvec3(0, 24, 0)), 0.0, 1e-5);
    ASSERT_EQ(r.edges.size(), 2u);
    const PathEdge* ea = find_edge(r, 0, 1);
    const PathEdge* eb = find_edge(r, 0, 2);
    ASSERT_TRUE(ea && eb);
    EXPECT_EQ(ea->weight, 1u);
    EXPECT_EQ(eb->weight, 1u);
    EXPECT_EQ(ea->bezier[0], r.clusters[0].centre);
    EXPECT_EQ(ea->bezier[3], r.clusters[1].centre);
    EXPECT_EQ(r.segment_count, 2u);
    ASSERT_EQ(r.vertex_cluster.size(), 2u);
    if (smooth == 0) {
      EXPECT_EQ(r.vertex_cluster[0].front(), 0);
    }
    EXPECT_EQ(r.vertex_cluster[0].back(), 1);
    EXPECT_EQ(r.vertex_cluster[1].back(), 2);
    ASSERT_EQ(r.smoothed.size(), 2u);
    EXPECT_EQ(r.smoothed[0].size(), a.size());
  }
}

TEST(PathlineClusters, PathEndsCloserThanTheMergeDistanceShareOneHelper) {
  std::vector<Path> paths(3);
  for (int k = 0; k < 3; ++k) {
    rest(paths[std::size_t(k)], {0, 0, 0}, 9);
    move(paths[std::size_t(k)], {20, 0.5f * float(k), 0}, 8);  // ends 0.5 Å apart
  }
  PathlineClusterParams p = raw_params();
  const auto r = cluster_pathlines(inputs(paths), 1.0, p);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_EQ(r.clusters.size(), 2u);
  EXPECT_TRUE(r.clusters[1].helper);
  EXPECT_EQ(r.clusters[1].path_count, 3u);
  ASSERT_EQ(r.edges.size(), 1u);
  EXPECT_EQ(r.edges[0].weight, 3u);

  // Ends chained 2.5 Å apart over 10 Å: one helper by single linkage, its sphere capped at the
  // merge distance rather than covering 90 % of the chain.
  std::vector<Path> chain(5);
  for (int k = 0; k < 5; ++k) {
    rest(chain[std::size_t(k)], {0, 0, 0}, 9);
    move(chain[std::size_t(k)], {20, 2.5f * float(k), 0}, 8);
  }
  const auto rc = cluster_pathlines(inputs(chain), 1.0, p);
  ASSERT_EQ(rc.clusters.size(), 2u);
  EXPECT_TRUE(rc.clusters[1].helper);
  EXPECT_NEAR(rc.clusters[1].centre.y, 5.0, 1e-5);
  EXPECT_DOUBLE_EQ(rc.clusters[1].radius, p.helper_merge_distance);
  EXPECT_EQ(rc.edges.at(0).weight, 5u);

  p.helper_merge_distance = 0.4;  // below the spacing of the ends: three helpers, three edges
  const auto apart = cluster_pathlines(inputs(paths), 1.0, p);
  EXPECT_EQ(apart.clusters.size(), 4u);
  EXPECT_EQ(apart.edges.size(), 3u);
}

/// N paths resting at A, crossing to B along a bow, resting at B; one path going back B -> A
/// along the same bow.
std::vector<Path> parallel_paths(int n) {
  std::vector<Path> paths;
  auto cross = [](Path& p, glm::vec3 from, glm::vec3 to, float side) {
    for (int k = 1; k <= 10; ++k) {
      const float t = float(k) / 11.0f;
      p.push_back(from + (to - from) * t + glm::vec3(0, side * 4.0f * std::sin(float(M_PI) * t), 0));
    }
  };
  for (int k = 0; k < n; ++k) {
    const glm::vec3 o(0, 0.1f * float(k), 0);
    Path p;
    rest(p, glm::vec3(0, 0, 0) + o, 9, {0, 0, 1}, 0.5f);
    cross(p, p.back(), glm::vec3(22, 0, 0) + o, 1.0f);
    rest(p, glm::vec3(22, 0, 0) + o, 9, {0, 0, 1}, 0.5f);
    paths.push_back(p);
  }
  Path back;
  rest(back, {22, 0, 0}, 9, {0, 0, 1}, 0.5f);
  cross(back, back.back(), {0, 0, 0}, 1.0f);
  rest(back, {0, 0, 0}, 9, {0, 0, 1}, 0.5f);
  paths.push_back(back);
  return paths;
}

TEST(PathlineClusters, ParallelPathsGiveOneEdgeOfWeightNAndTheReverseASeparateEdge) {
  const auto paths = parallel_paths(5);
  const auto r = cluster_pathlines(inputs(paths), 0.5, raw_params());
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_EQ(r.clusters.size(), 2u) << "both rest spots; every path end lies in one: no helpers";
  EXPECT_FALSE(r.clusters[0].helper);
  EXPECT_FALSE(r.clusters[1].helper);
  EXPECT_EQ(r.clusters[0].path_count, 6u);
  const std::uint32_t a = r.clusters[0].centre.x < 11 ? 0 : 1, b = 1 - a;
  const PathEdge* ab = find_edge(r, a, b);
  const PathEdge* ba = find_edge(r, b, a);
  ASSERT_TRUE(ab && ba);
  EXPECT_EQ(ab->weight, 5u);
  EXPECT_EQ(ba->weight, 1u);
  EXPECT_EQ(r.edges.size(), 2u);
  // The fitted curve follows the bow: its middle lies near y = 4 (the paths' middle), not on the chord.
  EXPECT_NEAR(bezier_point(ab->bezier, 0.5).y, 4.2, 0.5);

  PathlineClusterParams sep = raw_params();
  sep.separation = 1.0;
  const auto s = cluster_pathlines(inputs(paths), 0.5, sep);
  ASSERT_TRUE(s.status.ok());
  const PathEdge* sab = find_edge(s, a, b);
  const PathEdge* sba = find_edge(s, b, a);
  ASSERT_TRUE(sab && sba);
  auto inner_gap = [](const PathEdge& x, const PathEdge& y) {
    return glm::length((x.bezier[1] + x.bezier[2]) - (y.bezier[1] + y.bezier[2])) / 2.0;
  };
  EXPECT_GT(inner_gap(*sab, *sba), inner_gap(*ab, *ba) + 0.5) << "opposite curves pushed apart";
  EXPECT_EQ(sab->bezier[0], ab->bezier[0]) << "end points stay at the cluster centres";
  EXPECT_EQ(sab->bezier[3], ab->bezier[3]);
  // The light edge is pushed more by the heavy one than the heavy one by the light one.
  EXPECT_GT(glm::length(sba->bezier[1] - ba->bezier[1]), glm::length(sab->bezier[1] - ab->bezier[1]));
}

TEST(PathlineClusters, DropSingleEdgesRemovesWeightOneEdges) {
  PathlineClusterParams p = raw_params();
  p.drop_single_edges = true;
  const auto r = cluster_pathlines(inputs(parallel_paths(4)), 0.5, p);
  ASSERT_TRUE(r.status.ok());
  ASSERT_EQ(r.edges.size(), 1u);
  EXPECT_EQ(r.edges[0].weight, 4u);
  EXPECT_EQ(r.dropped_edges, 1u);
  EXPECT_EQ(r.segment_count, 5u);
}

TEST(PathlineClusters, BaseRadiusCoversCeilCoverageOfTheRunsVertices) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-0.6f, 0.6f);
  for (std::size_t n : {10u, 15u, 20u, 37u}) {
    for (double coverage : {0.9, 0.5, 1.0}) {
      Path path;
      for (std::size_t k = 0; k < n; ++k) path.push_back({u(rng), u(rng), u(rng)});  // all slow: one run
      PathlineClusterParams p = raw_params();
      p.coverage = coverage;
      p.slow_speed = 100.0;
      const auto r = cluster_pathlines(inputs({path}), 1.0, p);
      ASSERT_TRUE(r.status.ok());
      ASSERT_GE(r.clusters.size(), 1u);
      ASSERT_FALSE(r.clusters[0].helper);
      glm::dvec3 mean(0.0);
      for (const auto& q : path) mean += glm::dvec3(q);
      mean /= double(n);
      EXPECT_NEAR(glm::length(r.clusters[0].centre - mean), 0.0, 1e-9);
      std::size_t covered = 0;
      for (const auto& q : path) covered += glm::length(glm::dvec3(q) - r.clusters[0].centre) <= r.clusters[0].radius;
      EXPECT_EQ(covered, std::size_t(std::ceil(coverage * double(n) - 1e-9))) << "n " << n << " coverage " << coverage;
    }
  }
}

TEST(PathlineClusters, ShortSlowRunsFormNoCluster) {
  Path p{glm::vec3(0, 0, 0)};
  move(p, {60, 0, 0}, 10);  // 6 Å/ps
  rest(p, p.back(), 3);     // a slow run of two: the last rest vertex moves on fast
  move(p, {60, 60, 0}, 10);
  PathlineClusterParams params = raw_params();
  params.min_run = 3;
  const auto r = cluster_pathlines(inputs({p}), 1.0, params);
  ASSERT_TRUE(r.status.ok());
  for (const auto& c : r.clusters) EXPECT_TRUE(c.helper);
  EXPECT_GT(r.slow_vertices, 0u);
  params.min_run = 2;
  const auto r2 = cluster_pathlines(inputs({p}), 1.0, params);
  EXPECT_FALSE(r2.clusters.at(0).helper);
}

TEST(PathlineClusters, RandomWalksClusterDeterministically) {
  std::mt19937 rng(3);
  std::normal_distribution<float> step(0.0f, 0.8f);
  std::vector<Path> paths(60);
  for (auto& p : paths) {
    p.push_back({step(rng) * 5, step(rng) * 5, step(rng) * 5});
    for (int k = 0; k < 40; ++k) p.push_back(p.back() + glm::vec3(step(rng), step(rng), step(rng)));
  }
  PathlineClusterParams params;
  params.slow_speed = 0.6;
  const auto r1 = cluster_pathlines(inputs(paths), 0.2 * 5, params);
  const auto r2 = cluster_pathlines(inputs(paths), 0.2 * 5, params);
  ASSERT_TRUE(r1.status.ok());
  ASSERT_GT(r1.edges.size(), 3u);
  ASSERT_EQ(r1.clusters.size(), r2.clusters.size());
  for (std::size_t c = 0; c < r1.clusters.size(); ++c) {
    EXPECT_EQ(r1.clusters[c].centre, r2.clusters[c].centre);
    EXPECT_EQ(r1.clusters[c].radius, r2.clusters[c].radius);
  }
  ASSERT_EQ(r1.edges.size(), r2.edges.size());
  std::size_t weights = 0;
  for (std::size_t e = 0; e < r1.edges.size(); ++e) {
    EXPECT_EQ(r1.edges[e].bezier, r2.edges[e].bezier);
    EXPECT_NE(r1.edges[e].from, r1.edges[e].to);
    weights += r1.edges[e].weight;
  }
  EXPECT_EQ(weights, r1.segment_count);
  EXPECT_EQ(r1.vertex_cluster, r2.vertex_cluster);
  // Every vertex's cluster contains it, and the counts add up.
  std::vector<std::size_t> count(r1.clusters.size());
  for (std::size_t i = 0; i < paths.size(); ++i)
    for (std::size_t v = 0; v < paths[i].size(); ++v)
      if (const int c = r1.vertex_cluster[i][v]; c >= 0) {
        ++count[std::size_t(c)];
        const bool end = v == 0 || v + 1 == paths[i].size();
        if (!end || !r1.clusters[std::size_t(c)].helper) {
          EXPECT_LE(glm::length(glm::dvec3(r1.smoothed[i][v]) - r1.clusters[std::size_t(c)].centre), r1.clusters[std::size_t(c)].radius + 1e-4);
        }
      }
  for (std::size_t c = 0; c < count.size(); ++c) EXPECT_EQ(count[c], r1.clusters[c].vertex_count);
}

TEST(PathlineClusters, BezierFitReproducesAPathThatIsACubic) {
  const std::array<glm::dvec3, 4> cubic{glm::dvec3(0, 0, 0), glm::dvec3(4, 9, -2), glm::dvec3(14, -5, 3), glm::dvec3(20, 1, 0)};
  std::vector<glm::dvec3> q;
  for (int k = 0; k <= 24; ++k) q.push_back(bezier_point(cubic, std::pow(double(k) / 24.0, 1.3)));  // uneven spacing
  const std::span<const glm::dvec3> segs[1] = {q};
  const auto fit = fit_bezier(cubic[0], cubic[3], segs);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(glm::length(fit[std::size_t(i)] - cubic[std::size_t(i)]), 0.0, 1e-6) << i;
  // Every point of the path lies on the fitted curve, and the curve's points on the path's cubic.
  auto gap = [](const std::array<glm::dvec3, 4>& b, const glm::dvec3& x) {
    double best = 1e300;
    for (int k = 0; k <= 4000; ++k) best = std::min(best, glm::length(bezier_point(b, k / 4000.0) - x));
    return best;
  };
  for (const auto& x : q) EXPECT_LT(gap(fit, x), 0.01);
  for (int k = 0; k <= 20; ++k) EXPECT_LT(gap(cubic, bezier_point(fit, k / 20.0)), 0.01) << k;
  // A curve a little off is told apart by the gap measure.
  const std::array<glm::dvec3, 4> wrong{cubic[0], cubic[1] + glm::dvec3(0.5, 0, 0), cubic[2], cubic[3]};
  EXPECT_GT(gap(wrong, q[12]) + gap(wrong, q[6]) + gap(wrong, q[18]), 0.05);

  // The same through the clustering: rest exactly at both ends, cross along the cubic.
  Path p;
  for (int k = 0; k < 6; ++k) p.push_back(glm::vec3(cubic[0]));
  for (int k = 1; k < 24; ++k) p.push_back(glm::vec3(q[std::size_t(k)]));
  for (int k = 0; k < 6; ++k) p.push_back(glm::vec3(cubic[3]));
  PathlineClusterParams params = raw_params();
  params.slow_speed = 0.3;  // the crossing moves about 1 Å per ps
  const auto r = cluster_pathlines(inputs({p}), 1.0, params);
  ASSERT_TRUE(r.status.ok());
  ASSERT_EQ(r.edges.size(), 1u);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(glm::length(r.edges[0].bezier[std::size_t(i)] - cubic[std::size_t(i)]), 0.0, 1e-3) << i;  // float input
  for (const auto& x : q) EXPECT_LT(gap(r.edges[0].bezier, x), 0.01);

  // Bunched, jagged points (the normal equations nearly singular): the control points stay
  // near the data instead of running off (TEM-1 had one at 1,500 Å before this was guarded).
  const std::vector<glm::dvec3> bunched{{0, 0, 0}, {0.01, 0.3, 0}, {0.02, -0.3, 0.1}, {5.0, 0.2, 0}, {5.01, -0.2, 0}, {5, 0, 0}};
  const std::span<const glm::dvec3> sb[1] = {bunched};
  const auto tame = fit_bezier(bunched.front(), bunched.back(), sb);
  for (int i = 1; i < 3; ++i) EXPECT_LT(glm::length(tame[std::size_t(i)] - glm::dvec3(2.5, 0, 0)), 7.0) << i;

  // Two points only: nothing to fit, the straight line in thirds.
  const std::vector<glm::dvec3> two{cubic[0], cubic[3]};
  const std::span<const glm::dvec3> s2[1] = {two};
  const auto line = fit_bezier(cubic[0], cubic[3], s2);
  EXPECT_NEAR(glm::length(line[1] - (cubic[0] + (cubic[3] - cubic[0]) / 3.0)), 0.0, 1e-12);
}

/// Sum over `q` of the squared distance to the curve (dense sampling: no foot-point solver).
double squared_gap_sum(const std::array<glm::dvec3, 4>& b, const std::vector<glm::dvec3>& q) {
  double sum = 0.0;
  for (const auto& x : q) {
    double best = 1e300;
    for (int k = 0; k <= 4000; ++k) best = std::min(best, glm::length(bezier_point(b, k / 4000.0) - x));
    sum += best * best;
  }
  return sum;
}

/// The inner control points lie in the box of the points and the ends, grown by the chord.
void expect_within_grown_box(const std::array<glm::dvec3, 4>& b, const std::vector<glm::dvec3>& q, const std::string& what) {
  glm::dvec3 lo = glm::min(b[0], b[3]), hi = glm::max(b[0], b[3]);
  for (const auto& x : q) {
    lo = glm::min(lo, x);
    hi = glm::max(hi, x);
  }
  const double chord = glm::distance(b[0], b[3]);
  for (int k = 1; k < 3; ++k)
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(b[std::size_t(k)][a], lo[a] - chord - 1e-9) << what << ": P" << k << " axis " << a;
      EXPECT_LE(b[std::size_t(k)][a], hi[a] + chord + 1e-9) << what << ": P" << k << " axis " << a;
    }
}

// Three weight-1 edges of TEM-1 (8 Å at Ser70 OG, persist 5, extended 5 frames, slow 1.2 Å/ps,
// min run 15, helper merge 1.5 Å: the workbench session), their end clusters' centres and the
// smoothed vertices of their one segment. Short, looping segments whose chord is under 1.5 Å:
// the fit before Levenberg–Marquardt put inner control points 0.25–0.9 Å beyond the box grown by
// the chord (and, before that guard, up to 1e8 Å away). The fit must stay in the box and still
// fit the points better than the straight line does.
TEST(PathlineClusters, BezierFitOfTem1LoopsKeepsControlPointsWithinTheGrownBox) {
  struct Case {
    glm::dvec3 p0, p3;
    std::vector<glm::dvec3> q;
  };
  const std::vector<Case> cases{
    {{61.780504, 62.768978, 33.803291}, {60.739041, 63.794009, 33.604585},
     {{60.986671, 63.049171, 33.505836}, {60.968338, 63.068336, 33.475002}, {60.906670, 63.065002, 33.567501},
      {60.815002, 63.196671, 33.706669}, {60.769173, 63.524170, 33.705833}}},
    {{64.390617, 61.095354, 32.008379}, {64.793781, 61.417170, 32.505668},
     {{64.138336, 61.225838, 32.018333}, {64.085838, 61.472504, 32.111668}, {63.984169, 61.791672, 32.399166},
      {63.908337, 61.976669, 32.709999}, {63.933334, 61.887505, 32.874168}, {64.041672, 61.665005, 32.890003},
      {64.190002, 61.489170, 32.830833}, {64.358337, 61.444168, 32.744167}, {64.538338, 61.450005, 32.650002},
      {64.664169, 61.429169, 32.588337}}},
    {{64.290001, 65.460007, 32.480003}, {64.378288, 65.357700, 33.822257},
     {{64.290001, 65.460007, 32.480003}, {64.077003, 65.445000, 32.526001}, {63.832500, 65.473335, 32.815002},
      {63.651669, 65.473335, 33.133335}, {63.473335, 65.445007, 33.374168}, {63.286671, 65.408340, 33.487503},
      {63.146667, 65.307503, 33.529167}, {63.109169, 65.175003, 33.555000}, {63.138336, 65.186668, 33.581669},
      {63.154167, 65.430008, 33.540001}, {63.110836, 65.717506, 33.409168}, {62.997501, 65.810005, 33.320835},
      {62.885838, 65.700005, 33.393333}, {62.906670, 65.573341, 33.645832}, {63.157501, 65.540009, 33.912502},
      {63.563335, 65.545006, 34.043335}, {63.963337, 65.519173, 33.974171}, {64.280838, 65.541672, 33.650837}}},
  };
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const Case& k = cases[c];
    const std::span<const glm::dvec3> segs[1] = {k.q};
    const auto fit = fit_bezier(k.p0, k.p3, segs);
    EXPECT_EQ(fit[0], k.p0);
    EXPECT_EQ(fit[3], k.p3);
    expect_within_grown_box(fit, k.q, "TEM-1 edge " + std::to_string(c));
    const std::array<glm::dvec3, 4> line{k.p0, k.p0 + (k.p3 - k.p0) / 3.0, k.p0 + 2.0 * (k.p3 - k.p0) / 3.0, k.p3};
    EXPECT_LT(squared_gap_sum(fit, k.q), 0.9 * squared_gap_sum(line, k.q)) << "edge " << c << ": the fit still bends towards the points";
  }

  // Nearly collinear, evenly spread points: moving a control point along the line changes the
  // distances hardly at all (the direction a projected residual does not see). It stays put.
  std::vector<glm::dvec3> flat;
  for (int j = 0; j <= 20; ++j) flat.push_back({0.5 * j, j % 2 ? 0.01 : -0.01, 0.0});
  const std::span<const glm::dvec3> sf[1] = {flat};
  const auto f = fit_bezier(flat.front(), flat.back(), sf);
  expect_within_grown_box(f, flat, "collinear");
  EXPECT_NEAR(f[1].x, 10.0 / 3.0, 0.5);
  EXPECT_NEAR(f[2].x, 20.0 / 3.0, 0.5);
  EXPECT_LT(std::abs(f[1].y) + std::abs(f[2].y), 0.05);
}

TEST(PathlineClusters, BadInputGivesAStatusNotACrash) {
  Path ok;
  rest(ok, {0, 0, 0}, 5);
  Path nan = ok;
  nan[2].y = std::nanf("");
  const Path empty;
  auto code = [](const PathlineClusterResult& r) { return r.status.code; };
  EXPECT_EQ(code(cluster_pathlines(inputs({ok}), 0.0)), StatusCode::invalid_input);
  EXPECT_EQ(code(cluster_pathlines(inputs({ok}), -1.0)), StatusCode::invalid_input);
  EXPECT_EQ(code(cluster_pathlines(inputs({ok}), std::nan(""))), StatusCode::invalid_input);
  const auto rn = cluster_pathlines(inputs({ok, nan}), 1.0);
  EXPECT_EQ(code(rn), StatusCode::invalid_input);
  EXPECT_NE(rn.status.message.find("path 1 vertex 2"), std::string::npos) << rn.status.message;
  EXPECT_TRUE(rn.clusters.empty());
  const auto re = cluster_pathlines(inputs({ok, empty}), 1.0);
  EXPECT_EQ(code(re), StatusCode::invalid_input);
  EXPECT_NE(re.status.message.find("path 1 has no positions"), std::string::npos) << re.status.message;
  PathlineClusterParams p;
  p.coverage = 0.0;
  EXPECT_EQ(code(cluster_pathlines(inputs({ok}), 1.0, p)), StatusCode::invalid_input);
  // No paths at all is not an error: nothing to cluster.
  const auto none = cluster_pathlines({}, 1.0);
  EXPECT_TRUE(none.status.ok());
  EXPECT_TRUE(none.clusters.empty());
  // One-vertex paths: one helper each, no edges.
  const auto single = cluster_pathlines(inputs({Path{glm::vec3(1, 2, 3)}}), 1.0);
  ASSERT_TRUE(single.status.ok());
  EXPECT_EQ(single.clusters.size(), 1u);
  EXPECT_TRUE(single.edges.empty());

  Progress cancel;
  cancel.cancel();
  EXPECT_EQ(code(cluster_pathlines(inputs({ok}), 1.0, {}, cancel)), StatusCode::cancelled);
}

}  // namespace
}  // namespace tessera::mol
