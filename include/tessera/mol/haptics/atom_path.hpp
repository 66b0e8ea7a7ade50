#pragma once
// The path one grabbed atom takes through a trajectory (thesis §3.5.2 "Time-based Feedback"):
// read once when the atom is grabbed (3 doubles a frame, so even 10^6 frames is 24 MB), unwrapped
// across periodic boundaries so a jump through the cell wall never yanks the user's hand, and
// optionally smoothed (VMD's trajectory smoothing, which the thesis uses to feel slow correlated
// motion instead of fast uncorrelated jitter).
#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/mol/traj/trajectory.hpp"

namespace tessera::mol {

struct AtomPath {
  std::vector<glm::dvec3> positions;  // Å, one per frame, unwrapped (continuous across the cell)
  double frame_dt_ps = 0.0;           // simulation time between frames (0 when unknown)
  std::size_t atom = 0;               // atom index the path belongs to
  std::size_t unwrapped_jumps = 0;    // frame steps where a cell vector was removed
  Status status;                      // ok; parse_error stops the path at the last good frame
};

/// What the view does to every frame (the player's make-whole and alignment), so the felt path is
/// the drawn one. Must be callable from another thread (it is, captured by value).
using FrameTransform = std::function<void(Frame&)>;

/// Reads atom `atom` from every frame of `reader`. A frame that fails to decode ends the path there
/// (status says which); an atom index out of range is invalid_input. With a transform the path is
/// the atom as the view shows it, unwrapped there; under an alignment that is exact while the
/// atom does not cross the cell (a rotated cell jump is not a cell vector of the file's box).
AtomPath extract_atom_path(TrajectoryReader& reader, std::size_t atom, const FrameTransform& transform = {},
                           Progress& progress = Progress::none());

/// Centred moving average over 2 * half_width + 1 frames (shrinking at the ends, so the first and
/// last frames keep their place in time); half_width 0 returns the input.
std::vector<glm::dvec3> smooth_path(std::span<const glm::dvec3> positions, int half_width);

}  // namespace tessera::mol
