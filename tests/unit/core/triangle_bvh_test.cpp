#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "tessera/core/triangle_bvh.hpp"

using namespace tessera;

// Two unit squares far from the origin (as car bodies in mm are): z = 0 and z = 1.
static const std::vector<glm::dvec3> kPos = {{1000, 2000, 0}, {1001, 2000, 0}, {1001, 2001, 0}, {1000, 2001, 0},
                                             {1000, 2000, 1}, {1001, 2000, 1}, {1001, 2001, 1}, {1000, 2001, 1}};
static const std::vector<std::uint32_t> kTri = {0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7};

TEST(TriangleBvh, RayHitsNearestTriangle) {
  TriangleBvh bvh(kPos, kTri);
  auto hit = bvh.intersect({1000.25, 2000.75, 5}, {0, 0, -1});
  ASSERT_TRUE(hit);
  EXPECT_GE(hit->triangle, 2u);  // the upper square
  EXPECT_NEAR(hit->t, 4.0, 1e-4);
  EXPECT_NEAR(hit->point.z, 1.0, 1e-4);
  EXPECT_FALSE(bvh.intersect({1003, 2000.5, 5}, {0, 0, -1}));
}

TEST(TriangleBvh, ClosestPointMatchesBruteForce) {
  TriangleBvh bvh(kPos, kTri);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 2.0);
  for (int i = 0; i < 200; ++i) {
    glm::dvec3 p(1000 + u(rng), 2000 + u(rng), u(rng));
    auto c = bvh.closest_point(p);
    ASSERT_TRUE(c);
    // Brute force: clamp to each square.
    double best = 1e9;
    for (double z : {0.0, 1.0}) {
      glm::dvec3 q(std::clamp(p.x, 1000.0, 1001.0), std::clamp(p.y, 2000.0, 2001.0), z);
      best = std::min(best, glm::length(q - p));
    }
    EXPECT_NEAR(c->distance, best, 1e-4);
  }
}
