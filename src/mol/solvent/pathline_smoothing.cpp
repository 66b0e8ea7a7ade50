#include "tessera/mol/solvent/pathline_smoothing.hpp"

#include <algorithm>
#include <cmath>

namespace tessera::mol {

namespace {

double raw_weight(int k, int h) {
  const double c = std::cos(0.5 * M_PI * double(k) / double(h + 1));
  return c * c;
}

}  // namespace

std::vector<double> cos2_kernel(int half_width) {
  const int h = std::max(0, half_width);
  std::vector<double> w(std::size_t(h) + 1);
  double sum = 0.0;
  for (int k = 0; k <= h; ++k) sum += (k == 0 ? 1.0 : 2.0) * (w[std::size_t(k)] = raw_weight(k, h));
  for (double& x : w) x /= sum;
  return w;
}

std::vector<glm::dvec3> smooth_pathline(std::span<const glm::dvec3> points, int half_width) {
  const int n = int(points.size());
  std::vector<glm::dvec3> out(points.begin(), points.end());
  if (half_width <= 0 || n < 3) return out;
  std::vector<double> raw(std::size_t(half_width) + 1);
  for (int k = 0; k <= half_width; ++k) raw[std::size_t(k)] = raw_weight(k, half_width);
  for (int i = 1; i + 1 < n; ++i) {
    // Near the ends the window shrinks to what fits on both sides, weights of the full kernel.
    const int h = std::min({half_width, i, n - 1 - i});
    glm::dvec3 sum = raw[0] * points[std::size_t(i)];
    double total = raw[0];
    for (int k = 1; k <= h; ++k) {
      sum += raw[std::size_t(k)] * (points[std::size_t(i - k)] + points[std::size_t(i + k)]);
      total += 2.0 * raw[std::size_t(k)];
    }
    out[std::size_t(i)] = sum / total;
  }
  return out;
}

}  // namespace tessera::mol
