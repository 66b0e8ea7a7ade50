#pragma once
// Colour maps shared by the workspaces: categorical colours for parts and chains, and continuous
// ramps for scalar fields (metrics, B-factor, RMSF, charge).
#include <cstddef>

#include "tessera/core/color.hpp"

namespace tessera {

/// Well separated categorical colours (index wraps after 20).
Rgba categorical_color(std::size_t index);

enum class Ramp { viridis, blue_white_red, rainbow };

/// t in [0,1] (clamped) to a colour on the ramp.
Rgba ramp_color(Ramp ramp, double t);

}  // namespace tessera
