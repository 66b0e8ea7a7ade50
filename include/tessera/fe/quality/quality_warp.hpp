#pragma once
// Data for the warped-quad highlight of thesis §2.3.1 / Fig. 2.11: for every warped quad both
// diagonals, the one whose split has the higher warping drawn thick and the other thin, each
// yellow while within the hard limit and red beyond it. Plain data (node index pairs + flags);
// the renderer draws it.
#include <array>
#include <cstdint>
#include <vector>

#include "tessera/core/params.hpp"
#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/fe/model/model.hpp"
#include "tessera/fe/quality/quality_profile.hpp"

namespace tessera::fe {

enum class WarpSeverity : std::uint8_t {
  ok,            // at or below the warped threshold
  within_limit,  // warped but within the hard limit: yellow
  beyond_limit,  // beyond the hard limit, must be fixed before simulation: red
};

struct WarpDiagonal {
  std::array<std::int32_t, 2> nodes{-1, -1};  // node indices: corners 0-2 or 1-3 of the quad
  double warping_deg = 0;                     // warping of the split along this diagonal
  WarpSeverity severity = WarpSeverity::ok;
};

struct WarpHighlight {
  std::int32_t shell = -1;  // shell index
  WarpDiagonal thick;       // split with the higher warping (the quad's warping)
  WarpDiagonal thin;        // split with the lower warping
  WarpSeverity severity() const { return thick.severity; }  // the quad's colour
};

struct WarpHighlightParams {
  double warped_above_deg = 15.0;  // a quad is highlighted when its warping exceeds this (thesis target, §2.1.2)
  double hard_limit_deg = 45.0;    // beyond this a diagonal is red (thesis hard limit, §2.1.2)
  static WarpHighlightParams from_profile(const QualityProfile& profile);  // warping target / hard max
};

inline const FieldTable<WarpHighlightParams> warp_highlight_fields{"warp_highlights", "Warped-quad diagonals (Fig. 2.11)", {
    field<&WarpHighlightParams::warped_above_deg>("warped_above_deg", range(0.0, 180.0), "deg", "a quad is highlighted above this warping"),
    field<&WarpHighlightParams::hard_limit_deg>("hard_limit_deg", range(0.0, 180.0), "deg", "beyond this a diagonal is red"),
}};

WarpSeverity warp_severity(double warping_deg, const WarpHighlightParams& params);

struct WarpHighlightResult {
  std::vector<WarpHighlight> highlights;  // one per quad whose warping exceeds params.warped_above_deg, in shell order
  Status status;                          // ok or cancelled (highlights then empty)
};

WarpHighlightResult warp_highlights(const FeModel& model, const WarpHighlightParams& params = {},
                                    Progress& progress = Progress::none());

}  // namespace tessera::fe
