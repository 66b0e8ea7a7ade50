#pragma once
// The tracker's per-probe tensor measures (docs/dti_tracking.md), inline and on the six
// components as doubles: principal eigenvector in closed form and FA from the invariants. They
// agree with eigensystem() / fractional_anisotropy() (tests/unit/dti/tensor_math_test.cpp:
// angle < 1e-6 rad, FA within 1e-9 on random SPD tensors); no allocation, no Matrix3d.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>

#include "tessera/dti/tensor_math.hpp"

namespace tessera::dti {

/// A symmetric tensor as doubles, xx xy xz yy yz zz (the hot path never builds a Matrix3d).
using Sym6 = std::array<double, 6>;

inline Sym6 to_sym6(const Eigen::Matrix3d& t) { return {t(0, 0), t(0, 1), t(0, 2), t(1, 1), t(1, 2), t(2, 2)}; }

/// FA from the invariants, sqrt(3/2) |D - MD I| / |D| (Frobenius): the same value as from the
/// eigenvalues without solving for them.
inline double fa_fast(const Sym6& t) {
  const double off = t[1] * t[1] + t[2] * t[2] + t[4] * t[4];
  const double den = t[0] * t[0] + t[3] * t[3] + t[5] * t[5] + 2 * off;
  if (!(den > 0)) return 0.0;
  const double m = (t[0] + t[3] + t[5]) * (1.0 / 3.0);
  const double a = t[0] - m, d = t[3] - m, f = t[5] - m;
  return std::sqrt(1.5 * (a * a + d * d + f * f + 2 * off) / den);
}

/// e1 in closed form, the tracker's hot path: l1 as the largest root of the
/// characteristic cubic (Newton), e1 the longest cross product of two rows of T - l1 I (Eigen's
/// computeDirect finds its vectors the same way). Nearly isotropic tensors, where that
/// product vanishes, fall back to the full eigensystem. Scalar code on the six components:
/// no Matrix3d temporaries, no allocation.
///
/// `warm` (may be null) carries the largest eigenvalue of the deviator K = T - tr(T)/3 I from
/// the previous call on the same track (0: none) and receives this one's. Consecutive tensors
/// along a track are close, so Newton on the deviator's cubic l^3 - 3 p^2 l - det K = 0 from
/// there needs no sqrt, no acos and one or two steps. It is used only where it cannot reach
/// another root: above the cubic's inflection p (Newton on the convex branch l > p converges to
/// the largest root from either side). Otherwise the cold path below.
inline Eigen::Vector3d principal_direction_fast(const Sym6& t, double* warm = nullptr) {
  const double m = (t[0] + t[3] + t[5]) * (1.0 / 3.0);
  const double a = t[0] - m, d = t[3] - m, f = t[5] - m, b = t[1], c = t[2], e = t[4];
  const double off = b * b + c * c + e * e;
  const double p2 = (a * a + d * d + f * f + 2 * off) * (1.0 / 6.0);
  // det K.
  const double det = a * (d * f - e * e) - b * (b * f - e * c) + c * (b * e - d * c);
  double lam = warm ? *warm : 0.0;
  bool have = false;
  if (lam > 0 && lam * lam > 1.44 * p2 && p2 > 1e-24 * m * m) {
    // g(l) = l^3 - 3 p^2 l - det, g' = 3 (l^2 - p^2) >= 1.3 p^2 here. After a step s the error
    // is about s^2 l / (l^2 - p^2) <= 1.5 s^2 / l... so |s| < 1e-8 l leaves rounding.
    for (int it = 0; it < 8; ++it) {
      const double l2 = lam * lam;
      const double step = ((l2 - 3.0 * p2) * lam - det) / (3.0 * (l2 - p2));
      lam -= step;
      if (std::abs(step) < 1e-8 * lam) {
        have = lam * lam > 1.44 * p2;  // still on the safe branch
        break;
      }
    }
  }
  if (!have) lam = 0;
  const double p = have ? 0.0 : std::sqrt(p2);
  if (have || p > 1e-12 * std::abs(m)) {
    if (!have) {
    const double r = std::clamp(det / (2.0 * p2 * p), -1.0, 1.0);
    // Largest root of y^3 - 3y - 2r = 0 (y = 2 cos(acos(r) / 3), in [1, 2]): Newton from the
    // upper bound 2 descends monotonically; acos/cos only near the double root at r = -1.
    // Convergence is quadratic with error <= 2.3 step^2 for r > -0.9 (y >= 1.24), so a step
    // below 1e-8 leaves y within rounding of the root.
    double y = 2.0;
    if (r > -0.9) {
      for (int it = 0; it < 12; ++it) {
        const double step = (y * y * y - 3.0 * y - 2.0 * r) / (3.0 * y * y - 3.0);
        y -= step;
        if (std::abs(step) < 1e-8) break;
      }
    } else {
      y = 2.0 * std::cos(std::acos(r) / 3.0);
    }
    lam = p * y;
    }
    if (warm) *warm = lam;
    const double l1 = m + lam;
    const double x0 = t[0] - l1, x1 = t[3] - l1, x2 = t[5] - l1;
    // Rows (x0 b c), (b x1 e), (c e x2); their pairwise cross products.
    const double c0x = b * e - c * x1, c0y = c * b - x0 * e, c0z = x0 * x1 - b * b;
    const double c1x = b * x2 - c * e, c1y = c * c - x0 * x2, c1z = x0 * e - b * c;
    const double c2x = x1 * x2 - e * e, c2y = e * c - b * x2, c2z = b * e - x1 * c;
    const double n0 = c0x * c0x + c0y * c0y + c0z * c0z, n1 = c1x * c1x + c1y * c1y + c1z * c1z,
                 n2 = c2x * c2x + c2y * c2y + c2z * c2z;
    const double an = x0 * x0 + x1 * x1 + x2 * x2 + 2 * off;
    if (n0 >= n1 && n0 >= n2) {
      if (n0 > 1e-20 * an * an) return Eigen::Vector3d(c0x, c0y, c0z) * (1.0 / std::sqrt(n0));
    } else if (n1 >= n2) {
      if (n1 > 1e-20 * an * an) return Eigen::Vector3d(c1x, c1y, c1z) * (1.0 / std::sqrt(n1));
    } else if (n2 > 1e-20 * an * an) {
      return Eigen::Vector3d(c2x, c2y, c2z) * (1.0 / std::sqrt(n2));
    }
  }
  if (warm) *warm = 0;
  Eigen::Matrix3d full;
  full << t[0], t[1], t[2], t[1], t[3], t[4], t[2], t[4], t[5];
  return eigensystem(full).vectors.col(0);
}

}  // namespace tessera::dti
