#include "tessera/fe/quality/quality_warp.hpp"

#include "tessera/fe/quality/quality_metrics.hpp"

namespace tessera::fe {

WarpHighlightParams WarpHighlightParams::from_profile(const QualityProfile& profile) {
  WarpHighlightParams p;
  const MetricLimits& l = profile[Metric::warping];
  if (l.target_max) p.warped_above_deg = *l.target_max;
  if (l.hard_max) p.hard_limit_deg = *l.hard_max;
  if (!l.target_max && l.hard_max) p.warped_above_deg = *l.hard_max;
  return p;
}

WarpSeverity warp_severity(double w, const WarpHighlightParams& p) {
  if (w > p.hard_limit_deg) return WarpSeverity::beyond_limit;
  if (w > p.warped_above_deg) return WarpSeverity::within_limit;
  return WarpSeverity::ok;
}

namespace {

std::vector<WarpHighlight> highlights(const FeModel& model, const WarpHighlightParams& params, Progress& progress) {
  std::vector<WarpHighlight> out;
  const auto pos = model.node_positions();
  for (std::size_t s = 0; s < model.shell_count(); ++s) {
    if ((s & 0xffff) == 0) {
      progress.report((long long)s, (long long)model.shell_count());
      progress.check();
    }
    const std::array<std::int32_t, 4> c = model.shell_corners(s);
    if (c[3] < 0) continue;
    const QuadWarpSplits w = quad_warp_splits({pos[c[0]], pos[c[1]], pos[c[2]], pos[c[3]]});
    WarpDiagonal d02{{c[0], c[2]}, w.split02_deg, warp_severity(w.split02_deg, params)};
    WarpDiagonal d13{{c[1], c[3]}, w.split13_deg, warp_severity(w.split13_deg, params)};
    WarpHighlight h;
    h.shell = std::int32_t(s);
    h.thick = w.split02_deg >= w.split13_deg ? d02 : d13;
    h.thin = w.split02_deg >= w.split13_deg ? d13 : d02;
    if (h.thick.warping_deg > params.warped_above_deg) out.push_back(h);
  }
  return out;
}

}  // namespace

WarpHighlightResult warp_highlights(const FeModel& model, const WarpHighlightParams& params, Progress& progress) {
  WarpHighlightResult result;
  result.status = capture_status([&] { result.highlights = highlights(model, params, progress); });
  return result;
}

}  // namespace tessera::fe
