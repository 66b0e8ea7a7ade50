#pragma once
// Warping removal (thesis §2.3.1, eqs. 2.4-2.5, Fig. 2.12): every quad warped beyond the limit has
// its four nodes projected onto its smoothing plane (through the centroid, normal (N1+N2)/|N1+N2|
// of the split with the larger angle); a node claimed by several quads goes to the average of
// their targets, and the sweep repeats until no quad exceeds the limit or nothing improves.
// Corners of the feature graph (fe/features) never move; where a quad has fixed nodes its plane is
// turned to pass through them (docs/unwarp.md), so a quad at a corner is still flattened. No
// element gains a hard-limit failure it did not have: where one would, its nodes go back.
#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "tessera/core/params.hpp"
#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/fe/features/features.hpp"
#include "tessera/fe/model/model.hpp"
#include "tessera/fe/quality/quality_profile.hpp"
#include "tessera/fe/quality/quality_report.hpp"

namespace tessera::fe {

struct UnwarpParams {
  double warping_limit = *QualityProfile::thesis()[Metric::warping].hard_max;  // deg: quads above this are unwarped
  int max_iterations = 200;          // sweeps over the warped quads at most
  double crease_angle = FeatureParams{}.crease_angle;  // deg, feature detection for the corners that stay fixed
  double corner_angle = FeatureParams{}.corner_angle;  // deg, feature detection: sharp turns are corners
  std::span<const std::int32_t> only_shells;  // unwarp only these quads (empty = all); not a table field
  std::span<const std::int32_t> only_nodes;   // only these nodes may move (empty = all); not a table field
};

inline const FieldTable<UnwarpParams> unwarp_fields{"unwarp", "Warping removal (thesis §2.3.1)", {
    field<&UnwarpParams::warping_limit>("warping_limit", range(0.0, 90.0), "deg",
                                        "quads warped more than this are flattened (default: the profile's hard limit)"),
    field<&UnwarpParams::max_iterations>("max_iterations", range(1, 100000), "", "sweeps over the warped quads at most"),
    field<&UnwarpParams::crease_angle>("crease_angle", range(0.0, 180.0), "deg",
                                       "feature detection: dihedral angle above which an edge is a crease"),
    field<&UnwarpParams::corner_angle>("corner_angle", range(0.0, 180.0), "deg",
                                       "feature detection: a line turning more than this makes a corner (fixed)"),
}};

/// Why a quad is still warped beyond the limit after unwarping.
enum class UnwarpRemain : std::uint8_t {
  pinned,           // its fixed nodes (corners, or outside only_nodes) leave no plane through them
  no_progress,      // sweeps stopped improving (neighbouring quads pull against each other)
  iteration_limit,  // still improving when max_iterations ran out
  degenerate,       // zero area, collapsed, folded flat or non-finite: skipped
  other_criterion,  // flattening it made an element fail another hard limit, so its nodes went back
  duplicate,        // an earlier quad has the same corners (skipped; that one is reported too)
};
const char* to_string(UnwarpRemain reason);

struct RemainingWarp {
  std::int32_t shell = -1;  // shell index
  double warping_deg = 0;   // after unwarping (NaN for non-finite input)
  UnwarpRemain reason = UnwarpRemain::no_progress;
};

struct UnwarpResult {
  std::vector<std::int32_t> nodes;     // moved nodes, ascending
  std::vector<glm::dvec3> positions;   // their new positions (global), apply with apply_node_moves / app::move_nodes
  int iteration_count = 0;             // sweeps run
  int nodes_moved_count = 0;           // = nodes.size()
  double max_displacement = 0;         // model units
  double max_surface_distance = 0;     // model units: moved nodes to the shells around them before unwarping
  int warped_before_count = 0;         // considered quads above the limit before
  int warped_after_count = 0;          // ... and after (= remaining.size())
  std::vector<RemainingWarp> remaining;  // in shell order
  int pinned_count = 0, no_progress_count = 0, iteration_limit_count = 0, other_criterion_count = 0;
  int degenerate_count = 0;            // warped quads skipped as zero-area / collapsed / non-finite
  int duplicate_count = 0;             // quads skipped because an earlier quad has the same corners
  int corner_count = 0;                // corner nodes held fixed
  QualityReport quality_before, quality_after;  // whole model, the default profile
  Status status;                       // ok, cancelled (nothing to apply) or invalid_input
};

/// Warping removal. Does not modify `model`: the caller applies `nodes`/`positions`. Never
/// produces a non-finite position. A bad index in only_shells/only_nodes gives invalid_input.
UnwarpResult unwarp(const FeModel& model, const UnwarpParams& params = {}, Progress& progress = Progress::none());

}  // namespace tessera::fe
