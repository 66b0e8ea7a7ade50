#pragma once
// Minimal-surface filling of a hole (thesis §2.4.4, for small, near-planar holes): the
// triangulation of the loop's own nodes with the least cost by dynamic programming over the
// polygon (Liepa 2003, without refinement): cost = area + `edge_weight` x the squared lengths of
// the triangle's edges, so among the equal-area triangulations of a flat hole the one without
// long slivers wins. O(n^3) in the loop's node count. The patch adds no node; its triangles run
// against the edges of most elements around the hole (BoundaryLoop::runs_with_shells).
#include <array>
#include <cstdint>
#include <vector>

#include "tessera/core/params.hpp"
#include "tessera/core/status.hpp"
#include "tessera/fe/holes/holes.hpp"
#include "tessera/fe/model/model.hpp"

namespace tessera::fe {

struct MinimalFillParams {
  double edge_weight = 0.1;  // weight of the squared edge lengths beside the area (0: area alone)
  int max_nodes = 400;       // longer loops are refused (the table grows as n^2, the work as n^3)
};

inline const FieldTable<MinimalFillParams> minimal_fill_fields{"minimal_fill", "Minimal-surface hole filling (thesis §2.4.4)", {
    field<&MinimalFillParams::edge_weight>("edge_weight", range(0.0, 10.0), "", "weight of squared edge lengths beside the area: against slivers"),
    field<&MinimalFillParams::max_nodes>("max_nodes", range(3, 5000), "", "loops with more nodes are refused"),
}};

struct FillPatch {
  std::vector<std::array<std::int32_t, 3>> triangles;  // model node indices, oriented with the elements around
  double area = 0;           // model units^2
  double min_angle_deg = 0;  // smallest triangle angle of the patch
  double max_edge_ratio = 0; // largest longest/shortest edge of a patch triangle
  Status status;             // invalid_input: an open chain, too few or too many nodes, a node repeated
};

/// Fills one closed loop of detect_holes() (any class; the caller chooses which). The model is
/// only read for the loop's node positions.
FillPatch fill_minimal(const FeModel& model, const BoundaryLoop& loop, const MinimalFillParams& params = {});

}  // namespace tessera::fe
