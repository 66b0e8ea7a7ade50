#pragma once
// Element quality over a whole FeModel (thesis §2.1.2): one pass over the shells fills a typed
// array per metric and the hard/target failing flags of a profile. The viewer colours by any of
// the arrays (fe/quality_colors.hpp), the report (fe/quality_report.hpp) aggregates them.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/fe/model/model.hpp"
#include "tessera/fe/quality/quality_metrics.hpp"
#include "tessera/fe/quality/quality_profile.hpp"

namespace tessera::fe {

constexpr std::uint16_t metric_bit(Metric m) { return std::uint16_t(1u << int(m)); }

/// Per-shell metric values and flags, indexed by shell index (FeModel order).
struct QualityField {
  std::array<std::vector<double>, metric_count> values;  // values[int(m)][shell]; NaN = not applicable
  std::vector<std::uint16_t> hard_fail;    // metric_bit(m) set where m violates its hard limit
  std::vector<std::uint16_t> target_fail;  // metric_bit(m) set where m is outside its target (hard included)

  std::size_t size() const { return hard_fail.size(); }
  std::span<const double> operator[](Metric m) const { return values[int(m)]; }
  ElementQuality element(std::size_t shell) const;
};

struct QualityParams {
  QualityProfile profile = QualityProfile::thesis();  // limits for the failing flags
};

struct QualityResult {
  QualityField field;
  QualityProfile profile;                          // the profile the flags were computed with
  std::array<int, metric_count> hard_failing_counts{};    // elements violating each metric's hard limit
  std::array<int, metric_count> target_failing_counts{};  // elements outside each metric's target (hard included)
  int hard_failing_element_count = 0;              // elements violating at least one hard limit
  int quad_count = 0, tria_count = 0;
  Status status;  // ok or cancelled (field then incomplete)
};

/// Metrics of one shell of the model (its corner positions, global coordinates).
ElementQuality shell_quality(const FeModel& model, std::size_t shell);

/// All metrics of every shell in one pass; no allocation per element. Reports progress, honours cancel.
QualityResult compute_quality(const FeModel& model, const QualityParams& params = {},
                              Progress& progress = Progress::none());

/// Recomputes the flags and counts of `result` for another profile without recomputing metrics.
void apply_profile(QualityResult& result, const QualityProfile& profile);

}  // namespace tessera::fe
