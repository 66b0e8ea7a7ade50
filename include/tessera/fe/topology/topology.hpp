#pragma once
// Whole-model shell topology (thesis §2.4.2): edge use counts over all parts, so an edge shared by
// two parts is interior, a T-joint (3+ elements) is non-manifold and never a boundary, and a
// boundary edge is an edge of exactly one element.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "tessera/core/params.hpp"
#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/fe/model/model.hpp"

namespace tessera::fe {

struct TopologyParams {
  double coincident_tolerance = 1e-4;  // distance under which two distinct nodes count as coincident (model units; 0 = skip)
  bool collect_loops = true;           // fill TopologyResult::boundary_loop_nodes
  std::span<const std::int32_t> only_shells;  // restrict to these shells (empty = all)
};

inline const FieldTable<TopologyParams> topology_fields{"topology", "Whole-model shell topology (`tessera fe check`)", {
    field<&TopologyParams::coincident_tolerance>("coincident_tolerance", at_least(0.0), "model units",
                                                 "distinct nodes closer than this count as coincident; 0 skips the test"),
    field<&TopologyParams::collect_loops>("collect_loops", "", "walk the boundary loops node by node"),
}};

struct TopologyResult {
  int component_count = 0;     // edge-connected shell sets (shells sharing a node only are separate)
  int boundary_loop_count = 0; // connected sets of boundary edges (node-connected; a pinch node or a T-joint end joins chains; docs/fe_model.md)
  int nonmanifold_edge_count = 0;  // edges used by 3+ shells (T-joints)
  int boundary_edge_count = 0; // edges used by exactly one shell
  int edge_count = 0;          // distinct edges
  int coincident_node_count = 0;   // nodes within coincident_tolerance of an earlier distinct node (= nodes a merge would remove)
  int duplicate_shell_count = 0;   // shells with the same corner set as an earlier shell
  int unused_node_count = 0;       // nodes referenced by no shell
  std::vector<std::array<std::int32_t, 2>> boundary_edges;         // node index pairs, as oriented in their shell
  std::vector<std::int32_t> boundary_edge_shells;                  // the one shell of each boundary edge
  std::vector<std::array<std::int32_t, 2>> nonmanifold_edges;      // node index pairs, lower index first
  std::vector<std::int32_t> boundary_edge_loops;                   // loop (0..boundary_loop_count-1) of each boundary edge
  std::vector<std::vector<std::int32_t>> boundary_loop_nodes;      // ordered walks (closed unless through a T-joint end), nodes not repeated; several per loop at pinch nodes
  std::vector<std::int32_t> shell_components;                      // component of each shell (-1 if not analysed)
  Status status;                                                   // ok or cancelled
};

/// One use of an element edge by a shell; sorting groups the uses of each edge (then by shell).
/// The whole-model edge use behind the topology counts, shared with feature detection.
struct EdgeUse {
  std::uint64_t key;    // (lower node index << 32) | higher node index
  std::int32_t shell;
  std::int32_t lo() const { return std::int32_t(key >> 32); }
  std::int32_t hi() const { return std::int32_t(key & 0xffffffffu); }
  bool operator<(const EdgeUse& o) const { return key < o.key || (key == o.key && shell < o.shell); }
};
std::uint64_t edge_key(std::int32_t a, std::int32_t b);
/// Corners of shell `s` with consecutive repeats removed (a CQUAD4 with n3 == n4 is a triangle);
/// returns how many remain.
int distinct_corners(const FeModel& model, std::int32_t s, std::array<std::int32_t, 4>& corners);
/// Every edge use of `shells` (all shells when empty), sorted.
std::vector<EdgeUse> sorted_edge_uses(const FeModel& model, std::span<const std::int32_t> shells = {});

/// `shells` (all shells when empty) less those with the corner set of an earlier one (a duplicate
/// element: the same nodes, in any order), in their order.
std::vector<std::int32_t> without_duplicate_shells(const FeModel& model, std::span<const std::int32_t> shells = {});

TopologyResult analyze_topology(const FeModel& model, const TopologyParams& params = {}, Progress& progress = Progress::none());

}  // namespace tessera::fe
