#pragma once
// Semantic holes from picked nodes (thesis §2.4.3): the user picks a few nodes, the tool closes a
// loop through them in pick order. Between two picks on one mesh the path runs along element
// edges, as short and straight as possible, feature and boundary edges favoured (A* over the
// edge graph). Between picks on independently meshed parts (no shared node) it jumps once,
// through the connecting node pair the thesis ranks by the angle ρ, the path length |d_j| and the
// pair distance Δ_j (surface distance from a BVH, pair within max_gap). docs/holes_semantic.md
// has the choices, the tolerances and the limits.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "tessera/core/params.hpp"
#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/fe/holes/holes.hpp"
#include "tessera/fe/model/model.hpp"

namespace tessera::fe {

struct SemanticHoleParams {
  double feature_angle = 30.0;    // deg: an interior edge whose element normals differ by more is a feature edge
  double preferred_cost = 0.5;    // cost factor of feature and boundary edges (<1: favoured)
  double straightness = 1.0;      // weight of the distance from the straight segment between two picks, per edge length
  std::optional<double> max_gap;  // farthest jump between independently meshed parts, model units (none: 3 x the mean edge length)
};

inline const FieldTable<SemanticHoleParams> semantic_hole_fields{"semantic_hole", "Semantic holes from picked nodes (thesis §2.4.3)", {
    field<&SemanticHoleParams::feature_angle>("feature_angle", range(0.0, 180.0), "deg",
                                              "an interior edge whose element normals differ by more is a feature edge (favoured)"),
    field<&SemanticHoleParams::preferred_cost>("preferred_cost", range(0.0, 10.0), "",
                                               "cost factor of feature and boundary edges against 1 for the others (<1: favoured)"),
    field<&SemanticHoleParams::straightness>("straightness", range(0.0, 100.0), "",
                                             "cost of an edge's distance from the straight line between its two picks, per edge length"),
    field<&SemanticHoleParams::max_gap>("max_gap", at_least(0.0), "model units",
                                        "farthest jump between independently meshed parts (none: 3 x the mean edge length)"),
}};

struct SemanticHoleResult {
  BoundaryLoop loop;                                   // closed; kind hole; nodes in path order; measured with measure_loop; parts filled; reason "semantic: N picks"
  std::vector<std::array<std::int32_t, 2>> gap_edges;  // loop edges that jump between parts (not element edges), in loop order
  double length = 0;                                   // loop perimeter, model units
  Status status;                                       // ok, cancelled, or invalid_input with a message naming the picks
};

/// The closed loop through `picked_nodes` (node indices, in order; the last joins the first).
/// Picks are named in messages by their position in `picked_nodes` (0-based) and node id.
/// \pre none: bad input is refused, never thrown. Fewer than 3 picks, a pick out of range, on no
///      element edge or repeated, two consecutive picks on meshes farther apart than max_gap, or
///      no path that avoids the loop built so far give invalid_input (the loop then empty);
///      Progress::cancel gives cancelled.
/// The loop never passes a node twice; every edge is an element edge except those in gap_edges.
SemanticHoleResult semantic_hole(const FeModel& model, std::span<const std::int32_t> picked_nodes,
                                 const SemanticHoleParams& params = {}, Progress& progress = Progress::none());

/// Picks that come without an order (a selection set) put in order round their centroid, by
/// angle in their least-squares plane: right for the few nodes a user picks round an opening
/// that is star-shaped about its centre. Duplicates removed.
std::vector<std::int32_t> order_picks_round(const FeModel& model, std::vector<std::int32_t> picks);

}  // namespace tessera::fe
