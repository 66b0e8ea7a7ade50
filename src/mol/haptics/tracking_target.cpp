#include "tessera/mol/haptics/tracking_target.hpp"

#include <algorithm>
#include <cmath>

#include "tessera/mol/haptics/atom_path.hpp"

namespace tessera::mol {

const char* to_string(PathInterpolation i) { return i == PathInterpolation::cubic ? "cubic" : "linear"; }

TrackingTarget::TrackingTarget(std::span<const glm::dvec3> path, double grab_frame, const glm::dvec3& grab_point,
                               const TrackingParams& params)
    : path_(smooth_path(path, params.smoothing_frames)),
      grab_point_(grab_point),
      scale_(params.motion_scale),
      interpolation_(params.interpolation) {
  if (!path_.empty()) grab_atom_ = atom_at(grab_frame);
}

namespace {

struct Span {
  std::size_t i = 0;  // segment start frame
  double t = 0.0;     // in [0, 1]
};

Span locate(double frame, std::size_t n) {
  if (n < 2 || !(frame > 0.0)) return {0, 0.0};  // also catches NaN
  const double last = double(n - 1);
  if (frame >= last) return {n - 2, 1.0};
  const auto i = static_cast<std::size_t>(frame);
  return {i, frame - double(i)};
}

}  // namespace

glm::dvec3 TrackingTarget::atom_at(double frame) const {
  const std::size_t n = path_.size();
  if (n == 0) return glm::dvec3(0.0);
  if (n == 1) return path_[0];
  const Span s = locate(frame, n);
  const glm::dvec3& p1 = path_[s.i];
  const glm::dvec3& p2 = path_[s.i + 1];
  if (interpolation_ == PathInterpolation::linear) return p1 + s.t * (p2 - p1);
  // Catmull-Rom with end tangents from reflected neighbours (p0 = 2 p1 - p2), which keeps the
  // curve inside the path's hull at the ends.
  const glm::dvec3 p0 = s.i > 0 ? path_[s.i - 1] : 2.0 * p1 - p2;
  const glm::dvec3 p3 = s.i + 2 < n ? path_[s.i + 2] : 2.0 * p2 - p1;
  const double t = s.t, t2 = t * t, t3 = t2 * t;
  return 0.5 * ((2.0 * p1) + (-p0 + p2) * t + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * t2 + (-p0 + 3.0 * p1 - 3.0 * p2 + p3) * t3);
}

glm::dvec3 TrackingTarget::derivative(double frame) const {
  const std::size_t n = path_.size();
  if (n < 2 || frame < 0.0 || frame > double(n - 1) || std::isnan(frame)) return glm::dvec3(0.0);
  const Span s = locate(frame, n);
  const glm::dvec3& p1 = path_[s.i];
  const glm::dvec3& p2 = path_[s.i + 1];
  if (interpolation_ == PathInterpolation::linear) return scale_ * (p2 - p1);
  const glm::dvec3 p0 = s.i > 0 ? path_[s.i - 1] : 2.0 * p1 - p2;
  const glm::dvec3 p3 = s.i + 2 < n ? path_[s.i + 2] : 2.0 * p2 - p1;
  const double t = s.t, t2 = t * t;
  return scale_ * 0.5 * ((-p0 + p2) + 2.0 * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * t + 3.0 * (-p0 + 3.0 * p1 - 3.0 * p2 + p3) * t2);
}

}  // namespace tessera::mol

namespace tessera::mol {

glm::dvec3 TrackingTarget::second_derivative(double frame) const {
  const std::size_t n = path_.size();
  if (interpolation_ != PathInterpolation::cubic || n < 2 || !(frame >= 0.0) || frame > double(n - 1)) return glm::dvec3(0.0);
  const Span s = locate(frame, n);
  const glm::dvec3& p1 = path_[s.i];
  const glm::dvec3& p2 = path_[s.i + 1];
  const glm::dvec3 p0 = s.i > 0 ? path_[s.i - 1] : 2.0 * p1 - p2;
  const glm::dvec3 p3 = s.i + 2 < n ? path_[s.i + 2] : 2.0 * p2 - p1;
  return scale_ * ((2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) + 3.0 * (-p0 + 3.0 * p1 - 3.0 * p2 + p3) * s.t);
}

}  // namespace tessera::mol
