#pragma once
// The colour maps of the pathlines layer (thesis §3.6.2, Fig. 3.28): time along the trajectory as
// hue from red over yellow and cyan to blue, speed as saturation (slow saturated, fast grey), and
// the direction of motion as a luminance ramp that repeats along the path; edges of the principal
// paths from yellow at their start to blue at their end (Fig. 3.32). Colours are linear RGB in
// [0, 1]; the layer packs them.
#include <glm/vec3.hpp>

namespace tessera::app {

/// t in [0, 1] (clamped): red (0), yellow (1/3), cyan (2/3), blue (1), linear between.
glm::vec3 pathline_time_color(double t);

/// Saturation in [0, 1] for a speed in Å/ps: 1 when still, falling linearly to 0 at `fast`.
double speed_saturation(double speed, double fast);

/// `c` moved towards the grey of its own luminance: saturation 1 keeps it, 0 is that grey.
glm::vec3 desaturate(const glm::vec3& c, double saturation);

/// The direction ramp's brightness factor at `phase` (any real; its fraction counts): 0.45 at the
/// start of each repeat rising to 1 at its end, so along the motion a tube goes dark to bright
/// and then drops back.
double direction_luminance(double phase);

/// Along an edge, t in [0, 1]: yellow at the cluster it leaves, blue at the one it reaches.
glm::vec3 edge_direction_color(double t);

}  // namespace tessera::app
