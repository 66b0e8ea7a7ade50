#pragma once
// Hierarchical relaxation (thesis §2.3.2, the interactive variant): from a picked node, ring by
// ring, each node goes to the middle of its edge neighbours under the constraints of relax()
// (original surface, feature lines, fixed corners) until no node of the current or the previous
// ring moves more than the threshold. Later iterations revisit only nodes that moved and whose
// neighbours moved. Not a full relaxation: calling it again still moves nodes, a little.
#include <cstdint>

#include "tessera/fe/relax/relax.hpp"

namespace tessera::fe {

struct RelaxLocalParams {
  std::int32_t start_node = -1;  // node index to start from (the pick); not a table field
  double threshold = 0.01;       // a node moving less than this settles, fraction of the mean edge length
  int max_iterations = 20;       // iterations over the moved nodes after the first sweep
  int max_rings = 0;             // rings around the start node, 0 = until the threshold stops it
  double crease_angle = FeatureParams{}.crease_angle;   // feature detection (FeatureParams::crease_angle), deg
  bool keep_quality = true;      // undo the moves of nodes whose elements would newly fail a hard limit or pass the worst before
  std::optional<double> max_deviation = RelaxParams{}.max_deviation;  // as RelaxParams::max_deviation, mean edge lengths
  std::span<const std::int32_t> only_nodes;   // node indices that may move (empty = all); not a table field
  std::span<const std::int32_t> only_shells;  // shells relaxed (empty = all); not a table field
  QualityProfile profile = QualityProfile::thesis();  // not a table field
};

inline const FieldTable<RelaxLocalParams> relax_local_fields{"relax_local", "Hierarchical relaxation from a picked node (thesis §2.3.2)", {
    field<&RelaxLocalParams::threshold>("threshold", range(1e-9, 1.0), "mean edge", "a node moving less than this has settled"),
    field<&RelaxLocalParams::max_iterations>("max_iterations", range(0, 10000), "", "iterations over the moved nodes after the first sweep"),
    field<&RelaxLocalParams::max_rings>("max_rings", range(0, 1000000), "", "rings around the start node, 0 = until nothing moves"),
    field<&RelaxLocalParams::crease_angle>("crease_angle", range(0.0, 180.0), "deg", "feature detection: crease angle between element normals"),
    field<&RelaxLocalParams::keep_quality>("keep_quality", "", "undo moves that make an element newly fail a hard limit or worse than the worst before"),
    field<&RelaxLocalParams::max_deviation>("max_deviation", range(0.0, 1.0), "mean edge", "undo moves that take element interiors farther than this from the original surface (none: off)"),
}};

/// RelaxResult's figures (steps_* stay 0) and the sweep counts.
struct RelaxLocalResult : RelaxResult {
  int iteration_count = 0;    // sweeps, the ring sweep included
  int ring_count = 0;         // rings of the first sweep
  int node_update_count = 0;  // node placements over all sweeps
};

RelaxLocalResult relax_local(const FeModel& model, const RelaxLocalParams& params, Progress& progress = Progress::none());
RelaxLocalResult relax_local(const FeModel& model, const FeatureResult& features, const RelaxLocalParams& params,
                             Progress& progress = Progress::none());

}  // namespace tessera::fe
