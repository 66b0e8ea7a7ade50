#pragma once
// Smoothing of solvent pathlines (thesis §3.6.2): the chaotic small-scale motion of a molecule is
// filtered out with a kernel based on cos² over [0, π/2], chosen for its compact support. Point i
// becomes the weighted mean of points i-h .. i+h with weights cos²(π/2 · k/(h+1)), k the offset.
// The window is symmetric and shrinks at the ends (so the path keeps its first and last point and
// is not shifted in time); symmetric weights keep straight, evenly sampled segments as they are.
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace tessera::mol {

/// The normalised weights of offsets 0..h (offset -k weighs as +k); h = 0 gives {1}.
std::vector<double> cos2_kernel(int half_width);

/// One pathline smoothed with half-width `half_width` (points); 0 or fewer returns it unchanged.
std::vector<glm::dvec3> smooth_pathline(std::span<const glm::dvec3> points, int half_width);

}  // namespace tessera::mol
