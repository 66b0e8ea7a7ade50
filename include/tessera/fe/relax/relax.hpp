#pragma once
// Spring-mass relaxation of FE shell meshes (thesis §2.3.2): springs along the element edges and
// the quad diagonals, the damped system of eq. 2.9 from the rest state of eq. 2.10, integrated with
// the embedded RKF4(5) of core/rkf45.hpp. After every accepted step the nodes are put back on
// their constraints (fe/relax/surface_constraint.hpp): the original surface, their feature or
// boundary line, or fixed. Topology never changes. docs/relax.md explains the choices.
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tessera/core/params.hpp"
#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/fe/features/features.hpp"
#include "tessera/fe/model/model.hpp"
#include "tessera/fe/quality/quality_report.hpp"

namespace tessera::fe {

struct RelaxParams {
  double spring_constant = 1.0;   // c1 of eq. 2.9, 1/s^2 (lengths are in mean edge lengths, mass 1)
  double damping = 2.0;           // gamma of eq. 2.9, 1/s
  double tolerance = 1e-3;        // eps of eq. 1.43: RKF4(5) local error bound, fraction of the mean edge length
  double max_time = 100.0;        // simulated time at which the integration stops if not converged, s
  double convergence = 1e-2;      // converged when no node covered more than this per s over the last second, mean edge lengths per s
  double crease_angle = FeatureParams{}.crease_angle;    // feature detection (FeatureParams::crease_angle), deg
  bool keep_quality = true;       // pull back nodes whose elements would newly fail a hard limit or pass the worst before
  std::optional<double> max_deviation = 0.01;  // element interiors stay this close to the original surface, mean edge lengths; none = off
  int threads = 0;                // worker threads for forces and projection, 0 = all cores (the result does not depend on it)
  std::span<const std::int32_t> only_nodes;   // node indices that may move (empty = all); not a table field
  std::span<const std::int32_t> only_shells;  // shells relaxed (empty = all), e.g. a part's; not a table field
  QualityProfile profile = QualityProfile::thesis();  // limits for "failing" and keep_quality; not a table field
};

inline const FieldTable<RelaxParams> relax_fields{"relax", "Spring-mass relaxation (thesis §2.3.2)", {
    field<&RelaxParams::spring_constant>("spring_constant", range(1e-3, 1e3), "1/s^2", "c1 of eq. 2.9 (mass 1, lengths in mean edge lengths)"),
    field<&RelaxParams::damping>("damping", range(0.0, 1e3), "1/s", "gamma of eq. 2.9"),
    field<&RelaxParams::tolerance>("tolerance", range(1e-9, 0.5), "mean edge", "RKF4(5) local error bound eps of eq. 1.43"),
    field<&RelaxParams::max_time>("max_time", range(0.0, 1e6), "s", "simulated time after which the integration stops"),
    field<&RelaxParams::convergence>("convergence", range(0.0, 1.0), "mean edge/s", "converged when no node covered more than this per second over the last second"),
    field<&RelaxParams::crease_angle>("crease_angle", range(0.0, 180.0), "deg", "feature detection: crease angle between element normals"),
    field<&RelaxParams::keep_quality>("keep_quality", "", "undo moves that make an element newly fail a hard limit or worse than the worst before"),
    field<&RelaxParams::max_deviation>("max_deviation", range(0.0, 1.0), "mean edge", "undo moves that take element interiors farther than this from the original surface (none: off)"),
    field<&RelaxParams::threads>("threads", range(0, 256), "", "worker threads, 0 = all cores; the result does not depend on it"),
}};

/// What the input held that relaxation had to work around (each is reported, none is fatal).
struct RelaxInputReport {
  int movable_node_count = 0;      // nodes integrated (free + line)
  int free_node_count = 0;         // on the original surface
  int line_node_count = 0;         // on a feature or boundary line
  int corner_node_count = 0;       // fixed corners among the selected nodes
  int unselected_node_count = 0;   // nodes of the relaxed shells outside only_nodes: fixed
  int skipped_shell_count = 0;     // zero-area, collapsed or non-finite shells: no springs, nodes fixed
  int duplicate_shell_count = 0;   // shells with the node set of an earlier shell: springs counted once
  int coincident_node_count = 0;   // unmerged nodes at the position of another: fixed
  int nonfinite_node_count = 0;    // NaN/inf coordinates: fixed, their shells skipped
  std::vector<std::string> warnings;  // one line per kind of problem found
};

struct RelaxResult {
  int steps_accepted_count = 0;
  int steps_rejected_count = 0;
  int rhs_evaluation_count = 0;
  double simulated_time = 0;        // s
  bool converged = false;           // stopped by `convergence`, not by max_time
  std::vector<std::int32_t> nodes;  // node indices that moved
  std::vector<glm::dvec3> positions;  // their new global positions (apply with FeModel::apply_node_moves)
  int nodes_moved_count = 0;
  int reverted_node_count = 0;      // nodes keep_quality / max_deviation pulled back (part of the way or all)
  double max_displacement = 0;      // model units
  double max_surface_distance = 0;  // of a moved node to the surface before relaxation, model units
  double max_line_distance = 0;     // of a moved line node to its original line, model units
  double max_element_deviation = 0; // of the sampled interior of a moved element to that surface, model units
  double mean_edge_length = 0;      // of the relaxed shells before relaxation, model units
  RelaxInputReport input;
  QualityReport quality_before, quality_after;  // whole model, per criterion and per part
  Status status;                    // ok, cancelled (no positions), or invalid_input with the reason
};

/// Relaxes `model` (or params.only_shells / only_nodes of it) with the feature lines of
/// detect_features(model, {crease_angle}). Returns new positions; the model is not changed.
RelaxResult relax(const FeModel& model, const RelaxParams& params = {}, Progress& progress = Progress::none());

/// The same with feature lines the caller computed on `model`.
RelaxResult relax(const FeModel& model, const FeatureResult& features, const RelaxParams& params = {},
                  Progress& progress = Progress::none());

}  // namespace tessera::fe
