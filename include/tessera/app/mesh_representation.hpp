#pragma once
// How the surface layer of a mesh document draws its model (shading, edges, colours) and the
// field table its session keys, panel widgets and docs/parameters.md rows come from. Quality
// colours (layers/quality_layer.hpp), the part filter (mesh_document.hpp) and the quality profile
// (io/fe/quality_json.hpp) have tables or objects of their own.
#include "tessera/core/color.hpp"
#include "tessera/core/params.hpp"

namespace tessera::app {

enum class MeshColorBy { uniform, part };
inline constexpr int mesh_color_by_count = 2;

const char* to_string(MeshColorBy c);
inline const char* shading_name(bool smooth) { return smooth ? "smooth" : "flat"; }

struct MeshRepresentation {
  bool smooth = false;                         // false: flat shading per element
  bool show_edges = true;                      // element-edge overlay (quad edges, not diagonals)
  MeshColorBy color_by = MeshColorBy::part;    // when the quality layer is not shown
  Rgba color = pack_rgba(190, 195, 205);       // uniform colour
  Rgba edge_color = pack_rgba(20, 20, 25);
  float edge_width_px = 1.0f;
};

inline const FieldTable<MeshRepresentation> mesh_representation_fields{
    "mesh_representation", "The surface layer of a mesh document (session document entry of kind `mesh`)", {
    choice_field<&MeshRepresentation::smooth>("shading", choices<bool, 2, shading_name>(), "flat: one normal per element"),
    field<&MeshRepresentation::show_edges>("edges", "", "element-edge overlay (quad edges, not diagonals)"),
    choice_field<&MeshRepresentation::color_by>("color_by", choices<MeshColorBy, mesh_color_by_count, to_string>(),
                                                "element colour when the quality layer is hidden (\"metric\" shows it)"),
    color_field<&MeshRepresentation::color>("color", "element colour when color_by is uniform"),
    color_field<&MeshRepresentation::edge_color>("edge_color", "element-edge colour"),
    field<&MeshRepresentation::edge_width_px>("edge_width_px", range(0.1, 32.0), "px", "element-edge line width"),
}};

}  // namespace tessera::app
