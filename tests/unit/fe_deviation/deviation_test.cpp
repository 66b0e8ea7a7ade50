// The deviation map against values known without the code under test: planes a known distance
// apart, a sphere mesh against the analytic sphere, a mesh against itself, the two one-sided
// Hausdorff distances of a small patch and a big one.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "tessera/fe/deviation/deviation.hpp"

using namespace tessera;
using namespace tessera::fe;

namespace {

// n x n quads over [0, size]^2 at height z (as a model: quads, node indices row by row).
FeModel grid(int n, double size, double z, glm::dvec2 offset = {0, 0}) {
  FeModel m;
  m.push_part({.id = 1});
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      m.push_node(j * (n + 1) + i + 1, {offset.x + size * i / n, offset.y + size * j / n, z});
  auto at = [&](int i, int j) { return std::int32_t(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) m.push_shell(j * n + i + 1, 0, {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)}, "CQUAD4");
  m.finish_read(nullptr);
  return m;
}

// Icosphere of radius r, `level` subdivisions, every vertex on the sphere.
TriangleSurface icosphere(double r, int level) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<glm::dvec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                               {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::uint32_t> f = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8,
                                  3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1};
  for (int l = 0; l < level; ++l) {
    std::vector<std::uint32_t> g;
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
    auto m = [&](std::uint32_t a, std::uint32_t b) {
      auto key = std::minmax(a, b);
      auto [it, fresh] = mid.try_emplace(key, std::uint32_t(v.size()));
      if (fresh) v.push_back(0.5 * (v[a] + v[b]));
      return it->second;
    };
    for (std::size_t i = 0; i < f.size(); i += 3) {
      auto a = f[i], b = f[i + 1], c = f[i + 2], ab = m(a, b), bc = m(b, c), ca = m(c, a);
      g.insert(g.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    f = std::move(g);
  }
  TriangleSurface s;
  for (auto& p : v) s.positions.push_back(r * glm::normalize(p));
  s.triangles = f;
  s.used.assign(s.positions.size(), 1);
  return s;
}

double max_edge(const TriangleSurface& s) {
  double h = 0;
  for (std::size_t i = 0; i < s.triangles.size(); i += 3)
    for (int k = 0; k < 3; ++k)
      h = std::max(h, glm::length(s.positions[s.triangles[i + k]] - s.positions[s.triangles[i + (k + 1) % 3]]));
  return h;
}

}  // namespace

TEST(Deviation, PlaneOffsetByDGivesDEverywhere) {
  const double d = 0.37;
  DeviationParams p;
  p.samples = 3;
  auto r = deviation(grid(8, 10, d), grid(5, 10, 0), p);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_EQ(r.node_distances.size(), 81u);
  EXPECT_EQ(r.node_count, 81u);
  for (double x : r.node_distances) EXPECT_NEAR(x, d, 1e-12);
  EXPECT_NEAR(r.max, d, 1e-12);
  EXPECT_NEAR(r.mean, d, 1e-12);
  EXPECT_NEAR(r.rms, d, 1e-12);
  EXPECT_NEAR(r.hausdorff_forward, d, 1e-12);
  EXPECT_NEAR(r.hausdorff_backward, d, 1e-12);
  EXPECT_NEAR(r.hausdorff, d, 1e-12);
  EXPECT_EQ(r.forward.point_count, 81u + 64u * 2 * 9);   // nodes + 2k^2 per quad
  EXPECT_EQ(r.backward.point_count, 36u + 25u * 2 * 9);
  EXPECT_NEAR(r.upper, d, 1e-12);  // automatic: the largest node distance
  EXPECT_EQ(r.lower, 0.0);
}

TEST(Deviation, MeshAgainstItselfIsExactlyZero) {
  auto s = icosphere(123.0, 3);
  auto r = deviation(s, s);
  ASSERT_TRUE(r.status.ok());
  EXPECT_EQ(r.max, 0.0);  // every node is a vertex of the reference: measured in double, exactly 0
  EXPECT_EQ(r.backward.point_count, r.forward.point_count);
  // Samples lie on their own triangle: zero up to rounding of the sample point.
  EXPECT_LT(r.hausdorff, 1e-12 * 123.0);
  EXPECT_GT(r.forward.point_count, r.node_count);
}

TEST(Deviation, SphereMeshAgainstAnalyticRadiusError) {
  // Current: a coarse icosphere of radius R + e; reference: a fine one of radius R whose facets
  // lie within its sagitta s of the analytic sphere. Every node is then e .. e + s away.
  const double R = 50, e = 0.8;
  auto fine = icosphere(R, 5), coarse = icosphere(R + e, 2);
  const double h = max_edge(fine), sag = R - std::sqrt(R * R - h * h / 3);  // circumradius <= h / sqrt(3)
  ASSERT_LT(sag, 0.1 * e);
  DeviationParams p;
  p.sample_elements = false;
  auto r = deviation(coarse, fine, p);
  ASSERT_TRUE(r.status.ok());
  for (double x : r.node_distances) {
    EXPECT_GE(x, e - 1e-9);
    EXPECT_LE(x, e + sag + 1e-9);
  }
  // Backward, from the fine nodes (on radius R) to the coarse facets: the facet midpoints of the
  // coarse mesh are its sagitta inside R + e, so the largest distance is e (under a coarse node).
  const double hc = max_edge(coarse);
  EXPECT_LE(r.hausdorff_backward, e + 1e-9);
  EXPECT_GE(r.hausdorff_backward, e - sag);
  EXPECT_LT(r.backward.mean, e);  // most fine nodes lie under the coarse facets' interiors
  (void)hc;
}

TEST(Deviation, HausdorffOfSmallPatchAndBigOneIsAsymmetric) {
  // A 2 x 2 patch at z = 0 inside a 10 x 10 plate at z = 0.5 (offset so it sits over the
  // middle). Forward (patch -> plate): 0.5. Backward (plate -> patch): the plate corner (0,0,0.5)
  // to the patch corner (4,4,0), sqrt(16 + 16 + 0.25).
  auto patch = grid(4, 2, 0, {4, 4});
  auto plate = grid(10, 10, 0.5);
  auto r = deviation(patch, plate);
  ASSERT_TRUE(r.status.ok());
  EXPECT_NEAR(r.hausdorff_forward, 0.5, 1e-12);
  EXPECT_NEAR(r.hausdorff_backward, std::sqrt(32.25), 1e-12);
  EXPECT_NEAR(r.hausdorff, std::sqrt(32.25), 1e-12);
  // And the other way round the two swap.
  auto s = deviation(plate, patch);
  EXPECT_NEAR(s.hausdorff_forward, std::sqrt(32.25), 1e-12);
  EXPECT_NEAR(s.hausdorff_backward, 0.5, 1e-12);
}

TEST(Deviation, SamplesAreAreaUniformCentroids) {
  std::vector<glm::dvec3> pts;
  const glm::dvec3 a(0, 0, 0), b(3, 0, 0), c(0, 3, 0);
  sample_triangle(a, b, c, 3, pts);
  ASSERT_EQ(pts.size(), 9u);
  glm::dvec3 mean(0);
  for (auto& p : pts) {
    mean += p / 9.0;
    EXPECT_GT(p.x, 0);
    EXPECT_GT(p.y, 0);
    EXPECT_LT(p.x + p.y, 3);
  }
  // The centroids of a uniform subdivision average to the triangle's centroid.
  EXPECT_NEAR(mean.x, 1.0, 1e-12);
  EXPECT_NEAR(mean.y, 1.0, 1e-12);
}

TEST(Deviation, UnusedNodesAreNaNAndNotCounted) {
  FeModel m = grid(2, 1, 0);
  FeModel cur = grid(2, 1, 0.1);
  cur.push_node(1000, {5, 5, 5});  // used by no shell
  auto r = deviation(cur, m);
  ASSERT_TRUE(r.status.ok());
  EXPECT_EQ(r.node_count, 9u);
  EXPECT_TRUE(std::isnan(r.node_distances.back()));
  EXPECT_NEAR(r.max, 0.1, 1e-12);
}

TEST(Deviation, BadInputIsRefusedWithAReason) {
  FeModel empty;
  empty.finish_read(nullptr);
  auto r = deviation(grid(2, 1, 0), empty);
  EXPECT_EQ(r.status.code, StatusCode::invalid_input);
  EXPECT_NE(r.status.message.find("reference has no shells"), std::string::npos);
  DeviationParams p;
  p.lower = 2;
  p.upper = 1;
  EXPECT_EQ(deviation(grid(2, 1, 0), grid(2, 1, 0), p).status.code, StatusCode::invalid_input);
  auto nan = icosphere(1, 1);
  nan.positions[3].x = std::nan("");
  auto q = deviation(nan, icosphere(1, 1));
  EXPECT_EQ(q.status.code, StatusCode::invalid_input);
  EXPECT_NE(q.status.message.find("non-finite"), std::string::npos);
}

TEST(Deviation, RepeatedRunsAreBitIdentical) {
  // The sums are reduced in index order after the parallel loop, so the figures are bit-identical.
  auto a = icosphere(10, 4), b = icosphere(10.3, 3);
  auto r1 = deviation(a, b), r2 = deviation(a, b);
  EXPECT_EQ(r1.mean, r2.mean);
  EXPECT_EQ(r1.rms, r2.rms);
  EXPECT_EQ(r1.forward.mean, r2.forward.mean);
  EXPECT_EQ(r1.node_distances, r2.node_distances);
}
