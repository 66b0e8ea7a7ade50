#pragma once
// The uniform cubic B-spline of the cartoon (thesis §1.2.1, §3.3.2): one section per pair of
// successive nodes (Cα or P), each section a cubic over four successive control points, the
// sections joined C2-smoothly. Exposed for tests and for layers that want the backbone curve alone.
//
// Control points: the thesis takes the Cα themselves (the curve approximates the backbone; a
// straight, evenly spaced backbone is still reproduced exactly). With `interpolate` they are solved
// from the tridiagonal system (c[i-1] + 4 c[i] + c[i+1]) / 6 = node[i] of §1.2.1 (B α = y), so
// the curve passes through every node. Either way one phantom point is added at each end by
// reflection (c[-1] = 2 c[0] - c[1]), which makes the curve start and end on the first and last
// node and gives every node pair its own section.
#include <array>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace tessera::mol {

/// Basis weights of c[i-1], c[i], c[i+1], c[i+2] at local parameter s in [0, 1] of section i.
std::array<float, 4> bspline_weights(float s);
/// Their derivatives d/ds (the section's tangent, Å per section).
std::array<float, 4> bspline_derivative_weights(float s);

/// n + 2 control points for n >= 2 nodes (phantoms first and last); fewer nodes give them back as
/// they are. `out` is overwritten (kept as an argument so per-frame callers reuse its storage).
void bspline_control_points(std::span<const glm::vec3> nodes, bool interpolate, std::vector<glm::vec3>& out);
std::vector<glm::vec3> bspline_control_points(std::span<const glm::vec3> nodes, bool interpolate);

/// Samples of the curve over n + 2 control points: (n - 1) * segments + 1 points (the joint of two
/// sections evaluated once), and the derivative at each when `derivatives` is given.
void sample_bspline(std::span<const glm::vec3> controls, int segments, std::vector<glm::vec3>& points,
                    std::vector<glm::vec3>* derivatives = nullptr);

}  // namespace tessera::mol
