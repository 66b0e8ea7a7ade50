#pragma once
// What relax() and relax_local() share: which shells and nodes take part (input checks included),
// the spring/neighbour lists, the quality guard and the final report.
#include <cmath>
#include <cstdint>
#include <future>
#include <glm/glm.hpp>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "tessera/fe/quality/quality.hpp"
#include "tessera/fe/quality/quality_report.hpp"
#include "tessera/fe/relax/relax.hpp"
#include "tessera/fe/relax/surface_constraint.hpp"

namespace tessera::fe::relax_detail {

struct Scope {
  std::vector<std::int32_t> shells;    // usable shells in scope (finite, non-degenerate, not duplicates)
  std::vector<std::int32_t> movable;   // nodes that may move, sorted; SurfaceConstraint kind never fixed
  std::vector<std::int32_t> slot;      // per movable node: its index in the SurfaceConstraint
  std::vector<std::int32_t> index_of;  // per model node: index into movable, or -1
  double mean_edge_length = 0;         // over the unique edges of `shells`, model units
  RelaxInputReport input;
};

/// Fills `scope`; returns invalid_input with a message when nothing can move or input is unusable.
/// `constraint` is created for the movable nodes (surface = the usable shells of the scope).
Status build_scope(const FeModel& model, const FeatureResult& features, std::span<const std::int32_t> only_nodes,
                   std::span<const std::int32_t> only_shells, Scope& scope, std::unique_ptr<SurfaceConstraint>& constraint);

/// Neighbours of every movable node over the scope's shells, CSR; diagonal marks quad diagonals
/// (a pair that is an edge of some shell counts as an edge).
struct Neighbours {
  std::vector<std::int32_t> offsets;  // movable.size() + 1
  std::vector<std::int32_t> nodes;    // model node indices
  std::vector<std::uint8_t> diagonal;
};
Neighbours build_neighbours(const FeModel& model, const Scope& scope);

/// What the end of a relaxation protects (relax_guard.cpp).
struct Guard {
  bool keep_quality = true;             // no element newly fails a hard limit or gets worse than the worst before
  std::optional<double> max_deviation;  // element interiors within this of the original surface, model units; none = off
  QualityProfile profile;
  int threads = 0;
};

template <class P>
Guard guard_of(const P& params, const Scope& scope) {
  Guard g{params.keep_quality, std::nullopt, params.profile, 0};
  if (params.max_deviation) g.max_deviation = *params.max_deviation * scope.mean_edge_length;
  if constexpr (requires { params.threads; }) g.threads = params.threads;
  return g;
}

struct GuardResult {
  int pulled_back_count = 0;                  // nodes pulled back part of the way or all
  double max_element_deviation = std::nan("");  // of the scope's moved elements; NaN unless max_deviation was set
};

/// Pulls nodes back towards their original positions (re-projected onto their constraints) until
/// no element of the scope breaks the guard; `positions` are those of scope.movable.
/// `before_quality`: the model's metrics as they are (compute_quality with guard.profile), if at hand.
GuardResult pull_back(const FeModel& model, const Scope& scope, SurfaceConstraint& constraint, const Guard& guard,
                      std::vector<glm::dvec3>& positions, const QualityField* before_quality = nullptr);

/// The largest distance to the original surface of an element with these corners (3 or 4, split
/// 0-2) over the points deviation() samples at k = 2; model units. Infinity as soon as one point
/// is farther than `within`.
/// `hints`: surface triangles near the element (its corners' SurfaceConstraint::surface_hint, -1
/// for none); a point lying on one of them needs no search.
double element_deviation(std::span<const glm::dvec3> corners, const SurfaceConstraint& constraint,
                         double within = std::numeric_limits<double>::infinity(), std::span<const std::int32_t> hints = {});

/// The model's quality as it was, measured on another thread while the relaxation runs (it
/// does not depend on it): on two cores the report then costs the relaxation nothing.
struct QualityBefore {
  QualityResult result;
  QualityReport report;
};
std::future<QualityBefore> measure_quality_before(const FeModel& model, const QualityProfile& profile);

/// Sets result.nodes/positions/figures/quality from the new positions of scope.movable (in
/// order), after pull_back() with `guard`; `before` from measure_quality_before (same profile).
void finish(const FeModel& model, const Scope& scope, SurfaceConstraint& constraint, std::vector<glm::dvec3> positions,
            const Guard& guard, std::future<QualityBefore> before, RelaxResult& result);

/// A failed or cancelled run hands back no positions: nothing half done can be applied.
inline void drop_positions_unless_ok(RelaxResult& result) {
  if (result.status.ok()) return;
  result.nodes.clear();
  result.positions.clear();
  result.nodes_moved_count = 0;
}

}  // namespace tessera::fe::relax_detail
