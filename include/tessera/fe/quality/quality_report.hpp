#pragma once
// Quality report per criterion and per part: applicable elements, failing counts (hard limit and
// target), worst value and where, min/max/mean and a histogram with fixed, documented bins
// (docs/quality.md) so reports of different models compare bin by bin.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "tessera/fe/model/model.hpp"
#include "tessera/fe/quality/quality.hpp"

namespace tessera::fe {

/// Equal-width bins over [lo, hi]; a value equal to hi falls in the last bin.
struct Histogram {
  double lo = 0, hi = 1;    // metric units
  std::vector<int> counts;  // bin i covers [lo + i*w, lo + (i+1)*w)
  int below = 0, above = 0; // values outside [lo, hi]
  double bin_width() const { return counts.empty() ? 0.0 : (hi - lo) / double(counts.size()); }
};

/// The fixed bins used for `metric` (e.g. warping: 0..90 deg in 18 bins of 5 deg).
Histogram empty_histogram(Metric metric);
/// True where a larger value is worse (edge ratio, max angle, warping, skew, taper).
bool higher_is_worse(Metric metric);

struct CriterionStats {
  Metric metric = Metric::distortion;
  int element_count = 0;     // elements the metric applies to
  int hard_failing_count = 0;    // beyond the hard limit
  int target_failing_count = 0;  // outside the target range (hard failures included)
  double worst = 0;          // worst value (NaN when count == 0)
  std::int32_t worst_shell = -1;  // shell index of the worst value
  double min = 0, max = 0, mean = 0;
  Histogram histogram;
};

struct PartQuality {
  std::int32_t part = -1;     // part index
  std::int64_t part_id = 0;   // file id (PID)
  std::string name;
  int shell_count = 0, quad_count = 0, tria_count = 0;
  int hard_failing_element_count = 0;
  std::array<CriterionStats, metric_count> criteria;
};

struct QualityReport {
  QualityProfile profile;
  int shell_count = 0, quad_count = 0, tria_count = 0;
  int hard_failing_element_count = 0;    // elements violating at least one hard limit
  int target_failing_element_count = 0;  // elements outside at least one target
  std::array<CriterionStats, metric_count> criteria;
  std::vector<PartQuality> parts;  // one per model part, in part order (parts without shells too)
  bool hard_violation() const { return hard_failing_element_count > 0; }
};

/// Aggregates `quality` (computed for `model`) using its flags and profile.
QualityReport build_quality_report(const FeModel& model, const QualityResult& quality);

}  // namespace tessera::fe
