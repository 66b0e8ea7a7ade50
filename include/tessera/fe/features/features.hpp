#pragma once
// Feature lines of an FE shell model (thesis §2.3, §2.4.3): the edges and nodes a repair tool must
// keep. Unwarping pins corners, relaxation slides feature nodes along their lines and keeps
// corners fixed, remeshing and hole filling follow the same lines. One detection serves them all.
//
// A feature edge is a crease (dihedral angle between the adjacent element normals above the
// crease angle, kept only where an edge continuing it in line is a crease too, so features are
// lines and not isolated kinks), a boundary edge (one element), a part border (elements of two
// parts) or a T-joint (3+ elements). A corner is a node where two or more feature lines meet, or
// where a line turns sharply; corners never move.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "tessera/core/params.hpp"
#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/fe/model/model.hpp"

namespace tessera::fe {

struct FeatureParams {
  double crease_angle = 15.0;   // degrees between adjacent element normals above which an edge is a crease
  double in_line_angle = 30.0;  // degrees: an edge continues a crease when it turns by at most this much
  double corner_angle = 60.0;   // degrees: a feature line turning by more than this at a node makes it a corner
  bool part_borders = true;     // edges between two parts are feature edges
  double sliver_width = 0.0;    // model units: a triangle narrower than this with an angle under 10 deg makes no crease (0: off)
  std::span<const std::int32_t> only_shells;  // restrict to these shells (empty = all); not a table field
};

inline const FieldTable<FeatureParams> feature_fields{"features", "Feature lines and corners (repair tools keep them)", {
    field<&FeatureParams::crease_angle>("crease_angle", range(0.0, 180.0), "deg",
                                        "dihedral angle between element normals above which an edge is a crease"),
    field<&FeatureParams::in_line_angle>("in_line_angle", range(0.0, 90.0), "deg",
                                         "a crease is kept only where a neighbouring edge within this turn is a crease too"),
    field<&FeatureParams::corner_angle>("corner_angle", range(0.0, 180.0), "deg",
                                        "a feature line turning more than this at a node makes the node a corner"),
    field<&FeatureParams::part_borders>("part_borders", "", "edges between two parts are feature edges"),
    field<&FeatureParams::sliver_width>("sliver_width", at_least(0.0), "model units",
                                        "a triangle narrower than this with an angle under 10 deg makes no crease (0: off)"),
}};

/// Why an edge is a feature (bits; an edge may be several at once).
enum FeatureEdgeKind : std::uint8_t {
  feature_crease = 1,
  feature_boundary = 2,
  feature_part_border = 4,
  feature_t_joint = 8,
};

/// What a node may do during repair.
enum class NodeRole : std::uint8_t {
  free,     // on a smooth region: moves on the original surface
  feature,  // on one feature line (crease, part border, T-joint): moves along it
  boundary, // on a boundary line: moves along it
  corner,   // where lines meet or turn sharply: fixed
  unused,   // referenced by no (considered) shell
};
const char* to_string(NodeRole role);

/// Degrees a path a -> v -> b turns at v (0 = straight on); NaN when a segment has no length.
double turn_angle_deg(const glm::dvec3& a, const glm::dvec3& v, const glm::dvec3& b);

struct FeatureResult {
  std::vector<std::array<std::int32_t, 2>> feature_edges;  // node index pairs, lower index first, sorted
  std::vector<std::uint8_t> feature_edge_kinds;            // FeatureEdgeKind bits of each feature edge
  std::vector<NodeRole> node_roles;                        // one per model node
  std::vector<std::int32_t> corner_nodes;                  // sorted node indices
  /// Feature lines as node walks from corner to corner (a closed line without corner starts and
  /// ends at the same node). Every feature edge lies on exactly one line.
  std::vector<std::vector<std::int32_t>> feature_lines;
  std::vector<std::int32_t> feature_edge_lines;  // line of each feature edge
  int crease_edge_count = 0;
  int boundary_edge_count = 0;
  int part_border_edge_count = 0;
  int t_joint_edge_count = 0;
  int isolated_crease_count = 0;  // creases dropped because no edge continues them in line
  int sliver_crease_count = 0;    // edges at a sliver (FeatureParams::sliver_width) left out though their normals differ more
  int corner_count = 0;
  int line_count = 0;
  Status status;
};

/// Detects the feature edges, corners and lines of the shells of `model` (params.only_shells, or
/// all). Edges are classified over the whole-model edge use of fe/topology, so a part border or a
/// T-joint is seen however the parts are ordered. Degenerate or non-finite shells make no crease.
/// Never throws; a bad shell index in only_shells gives invalid_input in the Status.
FeatureResult detect_features(const FeModel& model, const FeatureParams& params = {}, Progress& progress = Progress::none());

}  // namespace tessera::fe
