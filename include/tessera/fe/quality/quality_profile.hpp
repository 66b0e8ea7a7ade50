#pragma once
// Threshold profiles for the element metrics: a hard limit (the solver's theoretical limit; a
// violation fails `tessera fe check` with exit 3) and a target (the productive range the thesis
// strives for) per metric, each side optional. Defaults are the thesis values of §2.1.2 [Kle07].
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "tessera/core/params.hpp"
#include "tessera/fe/quality/quality_metrics.hpp"

namespace tessera::fe {

struct MetricLimits {
  std::optional<double> hard_min;    // value < hard_min violates the hard limit
  std::optional<double> hard_max;    // value > hard_max violates the hard limit
  std::optional<double> target_min;  // value < target_min is outside the productive range
  std::optional<double> target_max;  // value > target_max is outside the productive range
  bool operator==(const MetricLimits&) const = default;
};

/// The four bounds of one metric in a profile (`limits.<metric>` of docs/quality.md).
inline const FieldTable<MetricLimits> metric_limits_fields{"metric_limits", "Bounds of one metric in a quality profile", {
    field<&MetricLimits::hard_min>("hard_min", "metric unit", "a value below this violates the hard limit"),
    field<&MetricLimits::hard_max>("hard_max", "metric unit", "a value above this violates the hard limit"),
    field<&MetricLimits::target_min>("target_min", "metric unit", "a value below this is outside the productive range"),
    field<&MetricLimits::target_max>("target_max", "metric unit", "a value above this is outside the productive range"),
}};

enum class LimitCheck : std::uint8_t { ok, outside_target, beyond_hard };

/// NaN (metric not applicable) is ok; a hard violation wins over a target miss.
LimitCheck check_limits(const MetricLimits& limits, double value);

struct QualityProfile {
  std::string name = "thesis";
  std::array<MetricLimits, metric_count> limits{};  // indexed by int(Metric)

  MetricLimits& operator[](Metric m) { return limits[int(m)]; }
  const MetricLimits& operator[](Metric m) const { return limits[int(m)]; }
  bool operator==(const QualityProfile&) const = default;

  /// Thesis §2.1.2: distortion >= 0.4, aspect >= 0.5 (edge ratio <= 2), angles >= 10 deg hard and
  /// 40..140 deg target, warping <= 45 deg hard and <= 15 deg target. Not in the thesis (see
  /// docs/quality.md): max angle <= 170 deg hard (mirror of 10 deg), scaled Jacobian >= 0 hard
  /// (not inverted) and Verdict's acceptable ranges as targets: skew <= 0.5, taper <= 0.7,
  /// scaled Jacobian >= 0.3.
  static QualityProfile thesis();
};

}  // namespace tessera::fe
