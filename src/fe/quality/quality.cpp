#include "tessera/fe/quality/quality.hpp"

#include <cmath>
#include <limits>

namespace tessera::fe {

ElementQuality QualityField::element(std::size_t shell) const {
  ElementQuality q;
  q.distortion = values[int(Metric::distortion)][shell];
  q.aspect = values[int(Metric::aspect)][shell];
  q.edge_ratio = values[int(Metric::edge_ratio)][shell];
  q.min_angle_deg = values[int(Metric::min_angle)][shell];
  q.max_angle_deg = values[int(Metric::max_angle)][shell];
  q.warping_deg = values[int(Metric::warping)][shell];
  q.skew = values[int(Metric::skew)][shell];
  q.taper = values[int(Metric::taper)][shell];
  q.scaled_jacobian = values[int(Metric::scaled_jacobian)][shell];
  return q;
}

ElementQuality shell_quality(const FeModel& model, std::size_t s) {
  const std::array<std::int32_t, 4> c = model.shell_corners(s);
  const std::span<const glm::dvec3> pos = model.node_positions();
  if (c[3] < 0) return tria_quality({pos[c[0]], pos[c[1]], pos[c[2]]});
  return quad_quality({pos[c[0]], pos[c[1]], pos[c[2]], pos[c[3]]});
}

namespace {

/// The profile as four plain bounds per metric (absent = infinite), so flagging an element is
/// branch-free comparisons; NaN (not applicable) fails none of them, as check_limits says.
struct FlatLimits {
  double hard_min[metric_count], hard_max[metric_count], target_min[metric_count], target_max[metric_count];
  explicit FlatLimits(const QualityProfile& p) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    for (Metric m : all_metrics) {
      const auto& l = p[m];
      hard_min[int(m)] = l.hard_min.value_or(-inf);
      hard_max[int(m)] = l.hard_max.value_or(inf);
      target_min[int(m)] = l.target_min.value_or(-inf);
      target_max[int(m)] = l.target_max.value_or(inf);
    }
  }
};

void flag_element(QualityResult& r, std::size_t s, const ElementQuality& q, const FlatLimits& lim) {
  std::uint16_t hard = 0, target = 0;
  // Non-finite corners make every metric NaN, which would otherwise read as "not applicable".
  if (std::isnan(q.min_angle_deg)) {
    hard = target = std::uint16_t((1u << metric_count) - 1);
  } else {
    const double v[metric_count] = {q.distortion, q.aspect,  q.edge_ratio, q.min_angle_deg, q.max_angle_deg,
                                    q.warping_deg, q.skew,   q.taper,      q.scaled_jacobian};  // Metric order
    for (int m = 0; m < metric_count; ++m) {
      const bool h = v[m] < lim.hard_min[m] || v[m] > lim.hard_max[m];
      const bool t = h || v[m] < lim.target_min[m] || v[m] > lim.target_max[m];
      hard |= std::uint16_t(h) << m;
      target |= std::uint16_t(t) << m;
    }
  }
  r.field.hard_fail[s] = hard;
  r.field.target_fail[s] = target;
  if (hard) ++r.hard_failing_element_count;
  if (hard | target)
    for (Metric m : all_metrics) {
      r.hard_failing_counts[int(m)] += (hard & metric_bit(m)) != 0;
      r.target_failing_counts[int(m)] += (target & metric_bit(m)) != 0;
    }
}

}  // namespace

QualityResult compute_quality(const FeModel& model, const QualityParams& params, Progress& progress) {
  QualityResult r;
  r.profile = params.profile;
  const std::size_t n = model.shell_count();
  for (auto& v : r.field.values) v.resize(n);
  r.field.hard_fail.assign(n, 0);
  r.field.target_fail.assign(n, 0);
  double* out[metric_count];
  for (int m = 0; m < metric_count; ++m) out[m] = r.field.values[m].data();
  const FlatLimits limits(params.profile);
  r.status = capture_status([&] {
    for (std::size_t s = 0; s < n; ++s) {
      if ((s & 0xffff) == 0) {
        progress.report((long long)s, (long long)n);
        progress.check();
      }
      const ElementQuality q = shell_quality(model, s);
      (model.shell_corner_count(s) == 4 ? r.quad_count : r.tria_count)++;
      out[int(Metric::distortion)][s] = q.distortion;
      out[int(Metric::aspect)][s] = q.aspect;
      out[int(Metric::edge_ratio)][s] = q.edge_ratio;
      out[int(Metric::min_angle)][s] = q.min_angle_deg;
      out[int(Metric::max_angle)][s] = q.max_angle_deg;
      out[int(Metric::warping)][s] = q.warping_deg;
      out[int(Metric::skew)][s] = q.skew;
      out[int(Metric::taper)][s] = q.taper;
      out[int(Metric::scaled_jacobian)][s] = q.scaled_jacobian;
      flag_element(r, s, q, limits);
    }
  });
  if (!r.status.ok()) return r;
  progress.report(1.0);
  return r;
}

void apply_profile(QualityResult& r, const QualityProfile& profile) {
  r.profile = profile;
  r.hard_failing_counts.fill(0);
  r.target_failing_counts.fill(0);
  r.hard_failing_element_count = 0;
  const FlatLimits limits(profile);
  for (std::size_t s = 0; s < r.field.size(); ++s) flag_element(r, s, r.field.element(s), limits);
}

}  // namespace tessera::fe
