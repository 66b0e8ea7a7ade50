#pragma once
// Everything the viewer shows for element quality, from one call (runs on the job runner):
// per-element metric arrays and failing flags, the report, and the Fig. 2.11 warp highlight data.
#include <vector>

#include "tessera/core/progress.hpp"
#include "tessera/fe/quality/quality.hpp"
#include "tessera/fe/quality/quality_report.hpp"
#include "tessera/fe/quality/quality_warp.hpp"

namespace tessera::fe {

struct QualityAnalysis {
  QualityResult quality;              // metric arrays, flags, counts, status
  QualityReport report;               // per criterion and per part
  std::vector<WarpHighlight> warped;  // quads warped beyond the profile's warping target
  Status status;                      // ok or cancelled
};

QualityAnalysis analyze_quality(const FeModel& model, const QualityParams& params = {},
                                Progress& progress = Progress::none());

}  // namespace tessera::fe
