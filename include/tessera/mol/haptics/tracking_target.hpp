#pragma once
// Where the device is pulled while an atom is grabbed (thesis §3.5.2 "Time-based Feedback"):
// the atom's path, interpolated between frames at the servo rate rather than handed over at the
// redraw (the thesis found 100 Hz enough; the servo runs it at 1 kHz), and its motion magnified
// about the grab: target(f) = p_g + s (p(f) - p_j), p_j the atom where it was grabbed, p_g the grab
// point, s the motion scale (thesis: 4). The scale acts in the molecule's own frame, so zooming the
// view does not change what the hand feels.
#include <cstddef>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/core/params.hpp"

namespace tessera::mol {

enum class PathInterpolation : std::uint8_t {
  linear,  // the thesis' choice: exact at frames, velocity jumps at every frame
  cubic,   // Catmull-Rom: through every frame, continuous velocity (drastic turns felt softer)
};
inline constexpr int path_interpolation_count = 2;
const char* to_string(PathInterpolation i);

struct TrackingParams {
  double motion_scale = 4.0;                                  // s, about the grab point (thesis: 4.0)
  PathInterpolation interpolation = PathInterpolation::cubic;   // between frames (docs/haptics.md: why not linear)
  int smoothing_frames = 0;                                   // half-width of the moving average; 0 off
};

inline const FieldTable<TrackingParams> haptic_tracking_fields{"haptic_tracking", "Haptic atom tracking (thesis §3.5.2)", {
    field<&TrackingParams::motion_scale>("motion_scale", range(0.1, 50.0), "", "motion magnified about the grab point (thesis: 4)"),
    choice_field<&TrackingParams::interpolation>("interpolation", choices<PathInterpolation, path_interpolation_count, to_string>(),
                                                 "between frames: linear (thesis) or cubic (Catmull-Rom)"),
    field<&TrackingParams::smoothing_frames>("smoothing_frames", range(0, 500), "frames",
                                             "trajectory smoothing: half-width of a centred moving average, 0 = off"),
}};

/// The target of one grab. Holds its own (smoothed) copy of the path, so the servo thread reads
/// it without locks while the UI goes on.
class TrackingTarget {
 public:
  TrackingTarget() = default;
  /// path: the atom's positions per frame (Å, unwrapped); grab_frame: the (fractional) frame the
  /// atom was grabbed at; grab_point: p_g, Å.
  TrackingTarget(std::span<const glm::dvec3> path, double grab_frame, const glm::dvec3& grab_point, const TrackingParams& params);

  bool empty() const { return path_.empty(); }
  std::size_t frame_count() const { return path_.size(); }
  /// The atom itself at a fractional frame (clamped to the path), Å, unscaled.
  glm::dvec3 atom_at(double frame) const;
  /// The target at a fractional frame: p_g + s (p(frame) - p_j), Å.
  glm::dvec3 at(double frame) const { return grab_point_ + scale_ * (atom_at(frame) - grab_atom_); }
  /// d target / d frame (Å per frame); times frames per second gives the target's velocity.
  glm::dvec3 derivative(double frame) const;
  /// d² target / d frame² (Å per frame²): the cubic's acceleration; 0 for linear, whose velocity
  /// only jumps at frames.
  glm::dvec3 second_derivative(double frame) const;
  const glm::dvec3& grab_point() const { return grab_point_; }

 private:
  std::vector<glm::dvec3> path_;
  glm::dvec3 grab_atom_{0.0}, grab_point_{0.0};
  double scale_ = 1.0;
  PathInterpolation interpolation_ = PathInterpolation::linear;
};

}  // namespace tessera::mol
