#pragma once
// TrackingParams declared once as a field table (core/params.hpp): the CLI flags of
// `tessera dti track`, the DTI panel's widgets, session keys and docs/parameters.md.
#include "tessera/core/params.hpp"
#include "tessera/dti/tracking.hpp"

namespace tessera::dti {

const char* to_string(Integrator integrator);            // "euler", "rk4", "rkf45"
const char* to_string(TensorInterpolation interpolation);  // "nearest", "trilinear", "log_euclidean"
const char* to_string(DirectionMode mode);               // "tensor_e1", "eudx_vector"
const char* to_string(FaStopMode mode);                  // "interpolated_tensor", "trilinear_fa_map"

inline const FieldTable<TrackingParams> tracking_fields{
    "dti_tracking", "Deterministic fibre tracking along the principal eigenvector (thesis §3.7.2)", {
        field<&TrackingParams::step_mm>("step", range(1e-3, 100.0), "mm", "integration step (rkf45: the largest step)"),
        choice_field<&TrackingParams::integrator>("integrator", choices<Integrator, 3, to_string>(), "Euler, RK4 or adaptive RKF4(5)"),
        field<&TrackingParams::rkf45_tolerance_mm>("rkf45_tolerance", range(1e-9, 10.0), "mm", "rkf45: local error bound per step"),
        choice_field<&TrackingParams::interpolation>("interpolation", choices<TensorInterpolation, 3, to_string>(), "tensor sampling between voxel centres"),
        choice_field<&TrackingParams::direction>("direction", choices<DirectionMode, 2, to_string>(), "e1 of the sampled tensor, or dipy's EuDX neighbour vote"),
        choice_field<&TrackingParams::fa_stop>("fa_stop", choices<FaStopMode, 2, to_string>(), "where FA for the stopping test comes from"),
        field<&TrackingParams::fa_threshold>("fa_threshold", range(0.0, 1.0), "", "stop where FA falls to this or below").alias("--fa"),
        field<&TrackingParams::max_angle_deg>("max_angle", range(0.0, 180.0), "deg", "stop when one step turns more than this").alias("--angle"),
        field<&TrackingParams::min_length_mm>("min_length", range(0.0, 1e6), "mm", "shorter tracks are dropped (counted)"),
        field<&TrackingParams::max_length_mm>("max_length", range(0.0, 1e6), "mm", "each track stops at this length"),
        field<&TrackingParams::max_tracks>("max_tracks", range(0, 1e12), "tracks", "keep at most this many tracks in seed order (0: all)"),
        field<&TrackingParams::max_seeds>("max_seeds", range(0, 1e12), "seeds", "track at most this many seeds in order (0: all)"),
        field<&TrackingParams::seeds_per_voxel>("seeds_per_voxel", range(1, 1000), "seeds", "region seeds per voxel (a fixed pattern beyond one)"),
        field<&TrackingParams::both_directions>("both_directions", "", "track along -e1 too and join the halves at the seed"),
        field<&TrackingParams::keep_stopping_point>("keep_stopping_point", "", "keep the point where FA or the mask stopped the track (dipy does)"),
        field<&TrackingParams::threads>("threads", range(0, 256), "threads", "worker threads (0: all cores)"),
    }};

}  // namespace tessera::dti
