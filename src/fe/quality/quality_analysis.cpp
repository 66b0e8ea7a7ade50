#include "tessera/fe/quality/quality_analysis.hpp"

namespace tessera::fe {

QualityAnalysis analyze_quality(const FeModel& model, const QualityParams& params, Progress& progress) {
  QualityAnalysis a;
  a.quality = compute_quality(model, params, progress);
  a.status = a.quality.status;
  if (!a.status.ok()) return a;
  a.report = build_quality_report(model, a.quality);
  a.warped = warp_highlights(model, WarpHighlightParams::from_profile(params.profile)).highlights;
  return a;
}

}  // namespace tessera::fe
