#pragma once
// The pathlines layer's own settings (thesis §3.6.2, Figs. 3.28–3.32): the region of interest,
// direct or clustered drawing, tube sizes and which dynamic property each colour channel shows.
// The extraction keys are mol::PathlineParams' (table pathlines) and the clustering keys
// mol::PathlineClusterParams' (table pathline_clusters, its smooth_half_width smooths both modes);
// all three tables write their keys flat into the layer's `representations[]` entry.
#include <cstdint>
#include <string>

#include "tessera/core/color.hpp"
#include "tessera/core/params.hpp"

namespace tessera::app {

/// Every kept pathline as a tube (Fig. 3.28), or the principal paths: clusters and weighted
/// Bézier edges (Figs. 3.30–3.32).
enum class PathlineMode : std::uint8_t { direct, clustered };
inline constexpr int pathline_mode_count = 2;
const char* to_string(PathlineMode m);

struct PathlinesRepresentation {
  std::string roi;                          // region spec (mol::parse_roi); empty: nothing is extracted
  PathlineMode mode = PathlineMode::direct;
  double tube_radius = 0.12;                // Å, direct-mode tubes (the thin paths under clusters: 0.4 of it)
  bool color_time = true;                   // hue = time along the trajectory: red, yellow, cyan, blue
  bool color_speed = true;                  // saturation = speed: slow saturated, fast grey
  bool color_direction = true;              // a luminance ramp repeating along the path, dark to bright
  Rgba path_color = pack_rgba(70, 130, 220);  // hue when color_time is off
  double fast_speed = 10.0;                 // Å/ps: from this speed on a path is grey
  double ramp_frames = 10.0;                // frames per repeat of the direction ramp (its length ∝ local speed)
  double ramp_fps = 10.0;                   // frames per second the ramp moves on (0: still)
  double edge_radius = 0.2;                 // Å, an edge of weight 1; radius grows as sqrt(weight)
  int edge_samples = 16;                    // cylinders per Bézier edge
  double helper_scale = 0.25;               // helper spheres at this fraction of their computed radius
  bool show_paths = true;                   // clustered: the smoothed pathlines thin underneath
  Rgba slow_cluster_color = pack_rgba(40, 170, 70);   // slow regions (conserved water), green as Fig. 3.30
  Rgba helper_cluster_color = pack_rgba(150, 150, 160);  // path ends (the ROI's border)
  bool visible = true;
};

inline const FieldTable<PathlinesRepresentation> pathlines_representation_fields{
    "pathlines_representation", "The solvent pathlines layer of a molecule document with a trajectory (session `representations[]` with type \"pathlines\"; extraction: table pathlines, clustering: table pathline_clusters)", {
    field<&PathlinesRepresentation::roi>("roi", "", "region of interest: \"sphere x y z r\", \"box ...\", \"cylinder ...\", \"points FILE r\" or a selection (docs/pathlines.md)"),
    choice_field<&PathlinesRepresentation::mode>("mode", choices<PathlineMode, pathline_mode_count, to_string>(),
                                                 "every pathline as a tube, or clusters and principal paths"),
    field<&PathlinesRepresentation::tube_radius>("tube_radius", range(0.01, 2.0), "Å", "radius of the pathline tubes"),
    field<&PathlinesRepresentation::color_time>("color_time", "", "hue: time along the trajectory (red, yellow, cyan, blue)"),
    field<&PathlinesRepresentation::color_speed>("color_speed", "", "saturation: speed (slow saturated, fast grey)"),
    field<&PathlinesRepresentation::color_direction>("color_direction", "", "luminance ramp along the path: direction of motion, dark to bright"),
    color_field<&PathlinesRepresentation::path_color>("path_color", "hue of the paths when color_time is off"),
    field<&PathlinesRepresentation::fast_speed>("fast_speed", range(0.1, 1000.0), "Å/ps", "speed drawn grey"),
    field<&PathlinesRepresentation::ramp_frames>("ramp_frames", range(1.0, 1000.0), "frames", "length of one repeat of the direction ramp"),
    field<&PathlinesRepresentation::ramp_fps>("ramp_fps", range(0.0, 100.0), "frames/s", "speed the direction ramp moves at in the window"),
    field<&PathlinesRepresentation::edge_radius>("edge_radius", range(0.01, 5.0), "Å", "radius of an edge of weight 1 (grows as sqrt(weight))"),
    field<&PathlinesRepresentation::edge_samples>("edge_samples", range(2, 256), "", "cylinders per Bézier edge"),
    field<&PathlinesRepresentation::helper_scale>("helper_scale", range(0.0, 1.0), "", "helper clusters drawn at this fraction of their radius (merged path ends span the ROI's border)"),
    field<&PathlinesRepresentation::show_paths>("show_paths", "", "clustered: draw the smoothed pathlines thin underneath"),
    color_field<&PathlinesRepresentation::slow_cluster_color>("slow_cluster_color", "clusters of slow motion"),
    color_field<&PathlinesRepresentation::helper_cluster_color>("helper_cluster_color", "helper clusters at the path ends"),
    field<&PathlinesRepresentation::visible>("visible", "", "drawn"),
}};

}  // namespace tessera::app
