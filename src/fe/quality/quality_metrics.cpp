#include "tessera/fe/quality/quality_metrics.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>

namespace tessera::fe {
namespace {

constexpr double rad_to_deg = 180.0 / M_PI;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr const char* names[metric_count] = {"distortion", "aspect",  "edge_ratio", "min_angle",      "max_angle",
                                             "warping",    "skew",    "taper",      "scaled_jacobian"};

template <std::size_t N>
bool all_finite(const std::array<glm::dvec3, N>& p) {
  double sum = 0;  // inf - inf and NaN both end up NaN; one test instead of 3N
  for (const glm::dvec3& x : p) sum += 0.0 * (x.x + x.y + x.z);
  return sum == 0.0;
}

ElementQuality all_nan() {
  return {nan, nan, nan, nan, nan, nan, nan, nan, nan};
}

double angle_deg_from_cos(double c) { return std::acos(std::clamp(c, -1.0, 1.0)) * rad_to_deg; }

// Angle between two normals, accurate near 0 (acos of a dot product loses half the digits there).
// A zero normal means a degenerate triangle: Verdict's warpage then returns DBL_MIN, i.e. 90 deg.
double normal_angle_deg(const glm::dvec3& a, const glm::dvec3& b) {
  if (glm::dot(a, a) <= DBL_MIN || glm::dot(b, b) <= DBL_MIN) return 90.0;
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * rad_to_deg;
}

struct TriangleAngles {
  double min_deg, max_deg, scaled_jacobian;
};

TriangleAngles triangle_angles(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2) {
  const glm::dvec3 e0 = p1 - p0, e1 = p2 - p1, e2 = p0 - p2;
  const double l0 = glm::length(e0), l1 = glm::length(e1), l2 = glm::length(e2);
  if (l0 <= DBL_MIN || l1 <= DBL_MIN || l2 <= DBL_MIN) return {0.0, 180.0, 0.0};
  const double c0 = -glm::dot(e2, e0) / (l2 * l0);
  const double c1 = -glm::dot(e0, e1) / (l0 * l1);
  const double c2 = -glm::dot(e1, e2) / (l1 * l2);
  const double max_product = std::max({l0 * l1, l1 * l2, l2 * l0});
  const double sj = (2.0 / std::sqrt(3.0)) * glm::length(glm::cross(e0, e1)) / max_product;
  return {angle_deg_from_cos(std::max({c0, c1, c2})), angle_deg_from_cos(std::min({c0, c1, c2})), sj};
}

}  // namespace

const char* metric_name(Metric metric) { return names[int(metric)]; }

std::optional<Metric> metric_from_name(std::string_view name) {
  for (Metric m : all_metrics)
    if (name == names[int(m)]) return m;
  return std::nullopt;
}

const char* metric_unit(Metric metric) {
  return metric == Metric::min_angle || metric == Metric::max_angle || metric == Metric::warping ? "deg" : "";
}

double ElementQuality::value(Metric metric) const {
  switch (metric) {
    case Metric::distortion: return distortion;
    case Metric::aspect: return aspect;
    case Metric::edge_ratio: return edge_ratio;
    case Metric::min_angle: return min_angle_deg;
    case Metric::max_angle: return max_angle_deg;
    case Metric::warping: return warping_deg;
    case Metric::skew: return skew;
    case Metric::taper: return taper;
    case Metric::scaled_jacobian: return scaled_jacobian;
  }
  return nan;
}

QuadWarpSplits quad_warp_splits(const std::array<glm::dvec3, 4>& p) {
  const glm::dvec3 e0 = p[1] - p[0], e1 = p[2] - p[1], e2 = p[3] - p[2], e3 = p[0] - p[3];
  const glm::dvec3 c0 = glm::cross(e3, e0), c1 = glm::cross(e0, e1), c2 = glm::cross(e1, e2),
                   c3 = glm::cross(e2, e3);
  return {normal_angle_deg(c1, c3), normal_angle_deg(c0, c2)};
}

ElementQuality quad_quality(const std::array<glm::dvec3, 4>& p) {
  if (!all_finite(p)) return all_nan();
  ElementQuality q;
  const glm::dvec3 e[4] = {p[1] - p[0], p[2] - p[1], p[3] - p[2], p[0] - p[3]};
  const double l[4] = {glm::length(e[0]), glm::length(e[1]), glm::length(e[2]), glm::length(e[3])};
  const double lmin = std::min({l[0], l[1], l[2], l[3]}), lmax = std::max({l[0], l[1], l[2], l[3]});
  q.aspect = lmax > DBL_MIN ? lmin / lmax : 0.0;
  q.edge_ratio = lmin > DBL_MIN ? lmax / lmin : DBL_MAX;

  const double d0 = glm::length(p[2] - p[0]), d1 = glm::length(p[3] - p[1]);
  q.distortion = std::max(d0, d1) > DBL_MIN ? std::min(d0, d1) / std::max(d0, d1) : 0.0;

  // Corner normals c_i = e_{i-1} x e_i; split 0-2 uses triangles at corners 1 and 3, split 1-3 at 0 and 2.
  const glm::dvec3 c[4] = {glm::cross(e[3], e[0]), glm::cross(e[0], e[1]), glm::cross(e[1], e[2]),
                           glm::cross(e[2], e[3])};
  q.warping_deg = std::max(normal_angle_deg(c[1], c[3]), normal_angle_deg(c[0], c[2]));

  // Principal axes and cross derivative of the bilinear map (Verdict skew, taper).
  const glm::dvec3 x1 = e[0] - e[2], x2 = e[1] - e[3], xc = -(e[0] + e[2]);
  const double lx1 = glm::length(x1), lx2 = glm::length(x2);
  q.skew = lx1 > DBL_MIN && lx2 > DBL_MIN ? std::abs(glm::dot(x1, x2)) / (lx1 * lx2) : 0.0;
  q.taper = std::min(lx1, lx2) > DBL_MIN ? std::min(glm::length(xc) / std::min(lx1, lx2), DBL_MAX) : DBL_MAX;

  // Verdict treats a quad whose last two corners coincide as the triangle p0 p1 p2.
  if (p[3] == p[2]) {
    const TriangleAngles t = triangle_angles(p[0], p[1], p[2]);
    q.min_angle_deg = t.min_deg;
    q.max_angle_deg = t.max_deg;
    q.scaled_jacobian = t.scaled_jacobian;
    return q;
  }
  if (lmin <= DBL_MIN) {
    q.min_angle_deg = 0.0;
    q.max_angle_deg = 180.0;
    q.scaled_jacobian = 0.0;
    return q;
  }
  double cmin = 1.0, cmax = -1.0, sj = DBL_MAX;
  glm::dvec3 n = glm::cross(x1, x2);
  const double ln = glm::length(n);
  if (ln > 0) n /= ln;
  bool reflex = false;
  for (int i = 0; i < 4; ++i) {
    const int prev = (i + 3) & 3;
    const double lp = l[prev] * l[i];
    const double cs = -glm::dot(e[prev], e[i]) / lp;
    cmin = std::min(cmin, cs);
    cmax = std::max(cmax, cs);
    const double area = glm::dot(n, c[i]);
    reflex |= area < 0;
    sj = std::min(sj, area / lp);
  }
  q.min_angle_deg = angle_deg_from_cos(cmax);
  q.max_angle_deg = angle_deg_from_cos(cmin);
  if (reflex) q.max_angle_deg = 360.0 - q.max_angle_deg;
  q.scaled_jacobian = sj;
  return q;
}

ElementQuality tria_quality(const std::array<glm::dvec3, 3>& p) {
  if (!all_finite(p)) return all_nan();
  ElementQuality q;
  const double a2 = glm::dot(p[2] - p[1], p[2] - p[1]);  // side opposite corner 0
  const double b2 = glm::dot(p[0] - p[2], p[0] - p[2]);
  const double c2 = glm::dot(p[1] - p[0], p[1] - p[0]);
  const double lmin = std::sqrt(std::min({a2, b2, c2})), lmax = std::sqrt(std::max({a2, b2, c2}));
  q.aspect = lmax > DBL_MIN ? lmin / lmax : 0.0;
  q.edge_ratio = lmin > DBL_MIN ? lmax / lmin : DBL_MAX;
  // Medians play the diagonals' part: all equal only for the equilateral triangle (docs/quality.md).
  const double ma = 2 * b2 + 2 * c2 - a2, mb = 2 * c2 + 2 * a2 - b2, mc = 2 * a2 + 2 * b2 - c2;
  const double mmax = std::max({ma, mb, mc}), mmin = std::max(0.0, std::min({ma, mb, mc}));
  q.distortion = mmax > DBL_MIN ? std::sqrt(mmin / mmax) : 0.0;
  const TriangleAngles t = triangle_angles(p[0], p[1], p[2]);
  q.min_angle_deg = t.min_deg;
  q.max_angle_deg = t.max_deg;
  q.scaled_jacobian = t.scaled_jacobian;
  q.warping_deg = 0.0;
  q.skew = nan;
  q.taper = nan;
  return q;
}

}  // namespace tessera::fe
