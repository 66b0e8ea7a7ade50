#include "tessera/fe/quality/quality_profile.hpp"

#include <cmath>

namespace tessera::fe {

LimitCheck check_limits(const MetricLimits& l, double v) {
  if (std::isnan(v)) return LimitCheck::ok;
  if ((l.hard_min && v < *l.hard_min) || (l.hard_max && v > *l.hard_max)) return LimitCheck::beyond_hard;
  if ((l.target_min && v < *l.target_min) || (l.target_max && v > *l.target_max)) return LimitCheck::outside_target;
  return LimitCheck::ok;
}

namespace {
constexpr std::optional<double> none = std::nullopt;
MetricLimits make_limits(std::optional<double> hard_min, std::optional<double> hard_max, std::optional<double> target_min,
                    std::optional<double> target_max) {
  MetricLimits l;
  l.hard_min = hard_min;
  l.hard_max = hard_max;
  l.target_min = target_min;
  l.target_max = target_max;
  return l;
}
}  // namespace

QualityProfile QualityProfile::thesis() {
  QualityProfile p;
  p.name = "thesis";
  //                               hard_min hard_max target_min target_max
  p[Metric::distortion] = make_limits(0.4, none, none, none);
  p[Metric::aspect] = make_limits(0.5, none, none, none);
  p[Metric::edge_ratio] = make_limits(none, 2.0, none, none);
  p[Metric::min_angle] = make_limits(10.0, none, 40.0, none);
  p[Metric::max_angle] = make_limits(none, 170.0, none, 140.0);
  p[Metric::warping] = make_limits(none, 45.0, none, 15.0);
  p[Metric::skew] = make_limits(none, none, none, 0.5);
  p[Metric::taper] = make_limits(none, none, none, 0.7);
  p[Metric::scaled_jacobian] = make_limits(0.0, none, 0.3, none);
  return p;
}

}  // namespace tessera::fe
