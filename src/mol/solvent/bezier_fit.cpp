// Cubic Bézier fit of an edge's path segments (thesis §3.6.2, Fig. 3.31): linear least squares
// with chord-length parameters, refined by Levenberg–Marquardt on the distances to the curve with
// the parameters re-projected onto the curve after every step.
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Dense>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "tessera/mol/solvent/pathline_clusters.hpp"

namespace tessera::mol {

namespace {

using Bezier = std::array<glm::dvec3, 4>;
using Segments = std::span<const std::span<const glm::dvec3>>;

glm::dvec3 bezier_tangent(const Bezier& b, double t) {
  const double u = 1.0 - t;
  return 3.0 * (u * u * (b[1] - b[0]) + 2.0 * u * t * (b[2] - b[1]) + t * t * (b[3] - b[2]));
}

/// A few Newton steps of t towards the curve point nearest to x.
double foot_point(const Bezier& b, const glm::dvec3& x, double t) {
  for (int k = 0; k < 3; ++k) {
    const double u = 1.0 - t;
    const glm::dvec3 d = bezier_point(b, t) - x;
    const glm::dvec3 d1 = bezier_tangent(b, t);
    const glm::dvec3 d2 = 6.0 * (u * (b[2] - 2.0 * b[1] + b[0]) + t * (b[3] - 2.0 * b[2] + b[1]));
    const double den = glm::dot(d1, d1) + glm::dot(d, d2);
    if (!(den > 1e-12)) break;
    t = std::clamp(t - glm::dot(d, d1) / den, 0.0, 1.0);
  }
  return t;
}

/// Weight of the residual along the tangent in the refinement's metric. 0 would be tangent-
/// distance minimisation (fast near the optimum, but moving a control point along the tangent
/// then changes nothing it sees: that null space let TEM-1 fits run off to 1e8 Å); with a
/// little weight every direction is seen, and re-projecting t takes up the tangential slack.
constexpr double kTangentWeight = 0.05;

class BezierFitter {
 public:
  BezierFitter(const glm::dvec3& p0, const glm::dvec3& p3, Segments segments) : seg_(segments) {
    b_ = {p0, p0 + (p3 - p0) / 3.0, p0 + 2.0 * (p3 - p0) / 3.0, p3};
    // The bound of the contract (header): the box of the data and the ends, grown by the chord.
    lo_ = glm::min(p0, p3);
    hi_ = glm::max(p0, p3);
    for (const auto& q : seg_)
      for (const auto& x : q) {
        lo_ = glm::min(lo_, x);
        hi_ = glm::max(hi_, x);
      }
    const double chord = glm::distance(p0, p3);
    lo_ -= glm::dvec3(chord);
    hi_ += glm::dvec3(chord);
  }

  Bezier run() {
    if (!linear_fit()) return b_;  // nothing to fit, or only the straight thirds stay in bounds
    refine();
    return b_;
  }

 private:
  bool inside(const Bezier& c) const {
    for (int k = 1; k < 3; ++k)
      for (int a = 0; a < 3; ++a)
        if (!(c[std::size_t(k)][a] >= lo_[a] && c[std::size_t(k)][a] <= hi_[a])) return false;  // NaN fails too
    return true;
  }

  // Chord-length parameters, then the inner points by linear least squares. Few or bunched
  // parameters make the 2×2 normal equations nearly singular; then they are pulled towards the
  // straight thirds (Tikhonov, weight relative to the equations' own trace) until the points lie
  // in bounds. False when only the thirds are left.
  bool linear_fit() {
    ts_.resize(seg_.size());
    double a11 = 0, a12 = 0, a22 = 0;
    glm::dvec3 r1(0.0), r2(0.0);
    for (std::size_t s = 0; s < seg_.size(); ++s) {
      const auto& q = seg_[s];
      auto& t = ts_[s];
      t.assign(q.size(), 0.0);
      for (std::size_t j = 1; j < q.size(); ++j) t[j] = t[j - 1] + glm::length(q[j] - q[j - 1]);
      const double total = q.size() > 1 ? t.back() : 0.0;
      for (std::size_t j = 0; j < q.size(); ++j) {
        t[j] = total > 0.0 ? t[j] / total : (q.size() > 1 ? double(j) / double(q.size() - 1) : 0.5);
        const double u = 1.0 - t[j];
        const double b0 = u * u * u, b1 = 3 * t[j] * u * u, b2 = 3 * t[j] * t[j] * u, b3 = t[j] * t[j] * t[j];
        const glm::dvec3 rhs = q[j] - b0 * b_[0] - b3 * b_[3];
        a11 += b1 * b1;
        a12 += b1 * b2;
        a22 += b2 * b2;
        r1 += b1 * rhs;
        r2 += b2 * rhs;
      }
    }
    const double trace = a11 + a22;
    if (!(trace > 1e-12)) return false;  // every point at an end: nothing to fit
    const Bezier line = b_;
    for (double mu : {0.0, 1e-4, 1e-3, 1e-2, 1e-1, 1.0, 10.0}) {
      const double l = mu * trace;
      const double m11 = a11 + l, m22 = a22 + l, det = m11 * m22 - a12 * a12;
      if (!(det > 1e-12 * m11 * m22)) continue;  // singular without damping
      const glm::dvec3 s1 = r1 + l * line[1], s2 = r2 + l * line[2];
      Bezier c = line;
      c[1] = (m22 * s1 - a12 * s2) / det;
      c[2] = (m11 * s2 - a12 * s1) / det;
      if (!inside(c)) continue;
      b_ = c;
      return true;
    }
    return false;
  }

  /// Sum of squared distances to the curve, t re-projected onto `c` first (warm-started from `t`).
  double cost(const Bezier& c, std::vector<std::vector<double>>& t) const {
    double e = 0.0;
    for (std::size_t s = 0; s < seg_.size(); ++s)
      for (std::size_t j = 0; j < seg_[s].size(); ++j) {
        t[s][j] = foot_point(c, seg_[s][j], t[s][j]);
        const glm::dvec3 r = bezier_point(c, t[s][j]) - seg_[s][j];
        e += glm::dot(r, r);
      }
    return e;
  }

  // Levenberg–Marquardt on the six inner coordinates: damping λ·I with λ relative to the normal
  // matrix's trace, a step taken only when it stays in bounds and lowers the squared distances
  // (else λ grows), so the result is never worse than the linear fit.
  void refine() {
    double best = cost(b_, ts_);
    double lambda = -1.0;
    for (int iter = 0; iter < 50 && best > 0.0; ++iter) {
      Eigen::Matrix<double, 6, 6> h = Eigen::Matrix<double, 6, 6>::Zero();
      Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
      normal_equations(h, g);
      const double scale = h.trace() / 6.0;
      if (!(scale > 0.0)) return;
      if (lambda < 0.0) lambda = 1e-3 * scale;
      bool taken = false;
      while (!taken && lambda < 1e6 * scale) {
        Eigen::Matrix<double, 6, 6> damped = h;
        damped.diagonal().array() += lambda;
        const Eigen::Matrix<double, 6, 1> step = damped.ldlt().solve(-g);
        Bezier next = b_;
        next[1] += glm::dvec3(step[0], step[1], step[2]);
        next[2] += glm::dvec3(step[3], step[4], step[5]);
        std::vector<std::vector<double>> next_ts = ts_;
        const double e = step.allFinite() && inside(next) ? cost(next, next_ts) : best;
        if (e < best) {
          const double gain = best - e;
          b_ = next;
          ts_ = std::move(next_ts);
          best = e;
          lambda = std::max(lambda / 3.0, 1e-12 * scale);
          taken = true;
          if (gain <= 1e-15 * (best + gain)) return;  // converged to rounding
        } else {
          lambda *= 4.0;
        }
      }
      if (!taken) return;  // no step lowers the distances: the last accepted fit stays
    }
  }

  // Residuals r = B(t) − q at the projected t, measured across the tangent in full and along it
  // with kTangentWeight: JᵀMJ and JᵀMr for the inner points (∂B/∂P1 = 3tu², ∂B/∂P2 = 3t²u).
  void normal_equations(Eigen::Matrix<double, 6, 6>& h, Eigen::Matrix<double, 6, 1>& g) const {
    for (std::size_t s = 0; s < seg_.size(); ++s)
      for (std::size_t j = 0; j < seg_[s].size(); ++j) {
        const double t = ts_[s][j];
        const double u = 1.0 - t;
        const double c1 = 3 * t * u * u, c2 = 3 * t * t * u;
        const glm::dvec3 r = bezier_point(b_, t) - seg_[s][j];
        const glm::dvec3 d = bezier_tangent(b_, t);
        const double dd = glm::dot(d, d);
        Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
        if (dd > 1e-12) m -= (1.0 - kTangentWeight) * Eigen::Vector3d(d.x, d.y, d.z) * Eigen::RowVector3d(d.x, d.y, d.z) / dd;
        const Eigen::Vector3d mr = m * Eigen::Vector3d(r.x, r.y, r.z);
        h.block<3, 3>(0, 0) += c1 * c1 * m;
        h.block<3, 3>(0, 3) += c1 * c2 * m;
        h.block<3, 3>(3, 3) += c2 * c2 * m;
        g.segment<3>(0) += c1 * mr;
        g.segment<3>(3) += c2 * mr;
      }
    h.block<3, 3>(3, 0) = h.block<3, 3>(0, 3).transpose();
  }

  Segments seg_;
  Bezier b_;
  glm::dvec3 lo_, hi_;
  std::vector<std::vector<double>> ts_;
};

}  // namespace

std::array<glm::dvec3, 4> fit_bezier(const glm::dvec3& p0, const glm::dvec3& p3, Segments segments) {
  return BezierFitter(p0, p3, segments).run();
}

}  // namespace tessera::mol
