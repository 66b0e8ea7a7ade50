#pragma once
// How a mesh document draws its model (shading, edges, colours, parts, quality inspection) and
// the field table its session keys, panel widgets and docs/parameters.md rows come from. The
// quality profile is an object of its own (io/fe/quality_json.hpp), outside the table.
#include <cstdint>
#include <optional>
#include <vector>

#include "tessera/core/color.hpp"
#include "tessera/core/params.hpp"
#include "tessera/fe/quality/quality_metrics.hpp"
#include "tessera/fe/quality/quality_profile.hpp"

namespace tessera::app {

enum class MeshColorBy { uniform, part, metric };
inline constexpr int mesh_color_by_count = 3;

const char* to_string(MeshColorBy c);
inline const char* shading_name(bool smooth) { return smooth ? "smooth" : "flat"; }

struct MeshRepresentation {
  bool smooth = false;                         // false: flat shading per element
  bool show_edges = true;                      // element-edge overlay (quad edges, not diagonals)
  MeshColorBy color_by = MeshColorBy::part;
  Rgba color = pack_rgba(190, 195, 205);       // uniform colour
  Rgba edge_color = pack_rgba(20, 20, 25);
  float edge_width_px = 1.0f;
  std::vector<std::int64_t> hidden_parts;      // part ids (PIDs) not drawn
  std::vector<std::int64_t> isolated_parts;    // when non-empty, only these part ids are drawn
  // Quality inspection (thesis §2.1.2, §2.3.1)
  fe::Metric metric = fe::Metric::warping;     // for color_by == metric
  std::optional<double> range_lo, range_hi;    // colour range; default per metric (good end bright)
  bool highlight_failing = true;               // elements beyond a hard limit of `metric` in red
  bool warp_diagonals = false;                 // Fig. 2.11: thick/thin diagonals, yellow/red
  bool boundary_edges = false;                 // edges of exactly one element (orange)
  bool nonmanifold_edges = false;              // T-joints, edges of 3+ elements (magenta)
  fe::QualityProfile profile = fe::QualityProfile::thesis();
};

inline const FieldTable<MeshRepresentation> mesh_representation_fields{
    "mesh_representation", "How a mesh document is drawn (session document entry of kind `mesh`)", {
    choice_field<&MeshRepresentation::smooth>("shading", choices<bool, 2, shading_name>(), "flat: one normal per element"),
    field<&MeshRepresentation::show_edges>("edges", "", "element-edge overlay (quad edges, not diagonals)"),
    choice_field<&MeshRepresentation::color_by>("color_by", choices<MeshColorBy, mesh_color_by_count, to_string>(),
                                                "what the element colour shows"),
    color_field<&MeshRepresentation::color>("color", "element colour when color_by is uniform"),
    color_field<&MeshRepresentation::edge_color>("edge_color", "element-edge colour"),
    field<&MeshRepresentation::edge_width_px>("edge_width_px", range(0.1, 32.0), "px", "element-edge line width"),
    field<&MeshRepresentation::hidden_parts>("hidden_parts", "", "part ids (PIDs) not drawn"),
    field<&MeshRepresentation::isolated_parts>("isolated_parts", "", "when not empty, only these part ids are drawn"),
    choice_field<&MeshRepresentation::metric>("metric", choices<fe::Metric, fe::metric_count, fe::metric_name>(),
                                              "quality metric shown when color_by is metric"),
    field<&MeshRepresentation::range_lo>("range_lo", "", "metric colour ramp start (none: the metric's default)"),
    field<&MeshRepresentation::range_hi>("range_hi", "", "metric colour ramp end (none: the metric's default)"),
    field<&MeshRepresentation::highlight_failing>("highlight_failing", "", "elements beyond a hard limit of the metric in red"),
    field<&MeshRepresentation::warp_diagonals>("warp_diagonals", "", "Fig. 2.11: thick/thin diagonals of warped quads"),
    field<&MeshRepresentation::boundary_edges>("boundary_edges", "", "edges of exactly one element, orange"),
    field<&MeshRepresentation::nonmanifold_edges>("nonmanifold_edges", "", "T-joints (edges of 3+ elements), magenta"),
}};

}  // namespace tessera::app
