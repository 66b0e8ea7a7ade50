// cos² smoothing of pathlines (thesis §3.6.2): compact positive kernel, straight paths kept, the
// ends kept, small-scale jitter taken out.
#include <gtest/gtest.h>

#include <cmath>

#include "tessera/mol/solvent/pathline_smoothing.hpp"

namespace tessera::mol {
namespace {

TEST(PathlineSmoothing, KernelIsCos2WithCompactSupportAndSumsToOne) {
  const auto w = cos2_kernel(4);
  ASSERT_EQ(w.size(), 5u);
  double sum = w[0];
  for (std::size_t k = 1; k < w.size(); ++k) {
    sum += 2.0 * w[k];
    EXPECT_LT(w[k], w[k - 1]) << "decreasing with the offset";
    EXPECT_GT(w[k], 0.0);
    EXPECT_NEAR(w[k] / w[0], std::pow(std::cos(M_PI / 2 * double(k) / 5.0), 2), 1e-12);
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_EQ(cos2_kernel(0), std::vector<double>{1.0});
}

TEST(PathlineSmoothing, KeepsStraightPathsAndEndsAndDampsJitter) {
  std::vector<glm::dvec3> line, zigzag;
  for (int i = 0; i < 40; ++i) {
    line.push_back({0.3 * i, -0.1 * i, 2.0});
    zigzag.push_back({0.3 * i, (i % 2) ? 0.5 : -0.5, 0.0});
  }
  const auto l = smooth_pathline(line, 5);
  for (std::size_t i = 0; i < line.size(); ++i) EXPECT_NEAR(glm::length(l[i] - line[i]), 0.0, 1e-12);
  const auto z = smooth_pathline(zigzag, 5);
  EXPECT_EQ(z.front(), zigzag.front());
  EXPECT_EQ(z.back(), zigzag.back());
  for (std::size_t i = 6; i + 6 < z.size(); ++i) {
    EXPECT_LT(std::abs(z[i].y), 0.05) << i;  // ±0.5 jitter down by over 10x
    EXPECT_NEAR(z[i].x, zigzag[i].x, 1e-12);  // the drift along x is kept
  }
  EXPECT_EQ(smooth_pathline(zigzag, 0), zigzag);
}

}  // namespace
}  // namespace tessera::mol
