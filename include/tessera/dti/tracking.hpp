#pragma once
// Deterministic streamline tracking along the principal eigenvector (thesis §3.7.2): the tensor
// field is reduced to e1, integrated with Euler, RK4 or RKF4(5) (§1.2.2), and stopped where FA
// falls below a threshold, the path turns too sharply, the mask or the volume ends, or the track
// grows too long. e1 has no sign: every evaluation is flipped to agree with the previous step.
// Seeds are tracked independently on worker threads and assembled in seed order, so the output
// does not depend on the thread count. docs/dti_tracking.md.
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/dti/tensor_field.hpp"
#include "tessera/dti/tensor_volume.hpp"

namespace tessera::dti {

enum class Integrator { euler, rk4, rkf45 };

/// How the propagation direction is taken from the field.
enum class DirectionMode {
  tensor_e1,    // e1 of the tensor interpolated with TrackingParams::interpolation
  eudx_vector,  // dipy's EuDX / PeaksAndMetrics getter: trilinear mean of the 8 neighbours' e1,
                // each flipped toward the previous direction, neighbours beyond max_angle or
                // masked out dropped, no direction when the kept weight is below 0.5
};

/// Where FA for the stopping test comes from.
enum class FaStopMode {
  interpolated_tensor,  // FA of the tensor sampled for the direction (tensor_e1), else of the nearest voxel
  trilinear_fa_map,     // trilinear interpolation of the per-voxel FA map (dipy's ThresholdStoppingCriterion)
};

enum class StopReason : std::uint8_t { none, fa, angle, mask, outside, length, no_direction };
const char* to_string(StopReason reason);

struct SeedSpec {
  enum class Kind { fa_threshold, sphere, box, mask, points };
  Kind kind = Kind::fa_threshold;         // which region seeds; default every voxel above fa_threshold
  double fa_threshold = 0.2;              // fa_threshold: seed voxels with FA above it, ratio; default 0.2
  Eigen::Vector3d centre{0, 0, 0};        // sphere: centre, world mm
  double radius_mm = 0;                   // sphere: radius, mm
  Eigen::Vector3d corner_a{0, 0, 0};      // box: one corner, world mm
  Eigen::Vector3d corner_b{0, 0, 0};      // box: the opposite corner, world mm
  std::vector<std::uint8_t> mask;         // mask: 1 = seed voxel, tensor grid voxel_count(); or set mask_volume
  const ScalarVolume* mask_volume = nullptr;  // mask: a scalar volume (> 0.5 is in) of the tensor grid size
  std::vector<Eigen::Vector3d> points;    // points: explicit seeds, world mm
};

struct TrackingParams {
  double step_mm = 0.5;                       // integration step (rkf45: largest step), mm; default 0.5
  Integrator integrator = Integrator::rk4;    // Euler, RK4 or adaptive RKF4(5); default rk4
  double rkf45_tolerance_mm = 1e-4;           // rkf45: local error bound per step, mm; default 1e-4
  TensorInterpolation interpolation = TensorInterpolation::trilinear;  // tensor sampling; default trilinear
  DirectionMode direction = DirectionMode::tensor_e1;      // how e1 is taken; default tensor_e1
  FaStopMode fa_stop = FaStopMode::interpolated_tensor;    // where FA comes from; default interpolated_tensor
  double fa_threshold = 0.2;                  // stop where FA <= this, ratio; default 0.2
  double max_angle_deg = 45.0;                // stop when one step turns more than this, degrees; default 45
  double min_length_mm = 0.0;                 // shorter tracks are rejected (counted), mm; default 0
  double max_length_mm = 500.0;               // each half stops when the track reaches it, mm; default 500
  std::size_t max_tracks = 0;                 // keep at most this many accepted tracks (in seed order), 0 = all; default 0
  std::size_t max_seeds = 0;                  // track at most this many seeds (in seed order), 0 = all; default 0
  int seeds_per_voxel = 1;                    // region seeds per voxel (1: the centre, more: a fixed jittered pattern); default 1
  bool both_directions = true;                // track along -e1 too and join the halves at the seed; default true
  bool keep_stopping_point = false;           // keep the point where FA/mask stopped the track; default false (dipy keeps it)
  std::size_t threads = 0;                    // worker threads, 0 = all cores; default 0
};

/// dipy 1.6 LocalTracking with a PeaksAndMetrics (EuDX) getter on e1 and
/// ThresholdStoppingCriterion(FA, fa_threshold): Euler steps of step_mm, the eudx_vector
/// direction, FA trilinear on the FA map, stopping point kept, no length limits.
TrackingParams dipy_compatible_params(double step_mm = 0.5, double fa_threshold = 0.2, double max_angle_deg = 45.0);

struct TrackStops {
  StopReason backward = StopReason::none;  // end at offsets[t] (the -e1 half; none when one-directional)
  StopReason forward = StopReason::none;   // end at offsets[t+1] - 1
};

struct TrackingStats {
  std::size_t seeds_tried = 0;      // seeds generated (after max_seeds)
  std::size_t seeds_outside = 0;    // of those, outside the volume: not tracked
  std::size_t accepted = 0;         // tracks in the result
  std::size_t rejected_short = 0;   // tracks shorter than min_length_mm
  std::size_t dropped_max_tracks = 0;  // accepted tracks beyond max_tracks
  // Track ends (two per bidirectional track) by reason, over all tracked seeds:
  std::size_t stopped_by_fa = 0, stopped_by_angle = 0, stopped_by_mask = 0, stopped_by_outside = 0,
              stopped_by_length = 0, stopped_by_no_direction = 0;
};

struct TrackingResult {
  Tracks tracks;                      // world mm, backward end first
  std::vector<TrackStops> stops;      // per track
  std::vector<std::size_t> seed_of;   // per track: index into seeds
  std::vector<Eigen::Vector3d> seeds; // all seeds tried, world mm, in order
  TrackingStats stats;
  double seconds = 0;                 // wall time of the tracking
  Status status;
};

/// The seed points a SeedSpec stands for on the volume's grid, in order (voxel order i fastest,
/// seeds_per_voxel per voxel), without max_seeds. Mask of the wrong size: invalid_input.
Status make_seeds(const TensorVolume& volume, const SeedSpec& seeds, int seeds_per_voxel,
                  std::vector<Eigen::Vector3d>& out);

TrackingResult track_streamlines(const TensorVolume& volume, const SeedSpec& seeds, const TrackingParams& params = {},
                                 Progress& progress = Progress::none());

}  // namespace tessera::dti
