#pragma once
// What relax() and relax_local() share: which shells and nodes take part (input checks included),
// the spring/neighbour lists, the quality guard and the final report.
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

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

/// Sets result.nodes/positions/figures/quality from the new positions of scope.movable (in
/// order); with keep_quality first reverts nodes whose elements would newly fail a hard limit.
void finish(const FeModel& model, const Scope& scope, SurfaceConstraint& constraint,
            std::vector<glm::dvec3> positions, bool keep_quality, const QualityProfile& profile, RelaxResult& result);

/// A failed or cancelled run hands back no positions: nothing half done can be applied.
inline void drop_positions_unless_ok(RelaxResult& result) {
  if (result.status.ok()) return;
  result.nodes.clear();
  result.positions.clear();
  result.nodes_moved_count = 0;
}

}  // namespace tessera::fe::relax_detail
