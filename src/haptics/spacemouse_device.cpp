#include <algorithm>
#include <array>
#include <cmath>

#include "tessera/haptics/spacemouse.hpp"

namespace tessera::haptics {
namespace {

glm::dquat rotation_from_vector(const glm::dvec3& v) {
  const double angle = glm::length(v);
  if (angle < 1e-12) return {1, 0, 0, 0};
  return glm::angleAxis(angle, v / angle);
}

}  // namespace

SpaceMouseDevice::SpaceMouseDevice(std::unique_ptr<HidTransport> transport, DeviceInfo info, SpaceMouseLayout layout,
                                   SpaceMouseParams params)
    : transport_(std::move(transport)), info_(std::move(info)), layout_(layout), params_(params) {
  info_.family = DeviceFamily::spacemouse;
  info_.caps.has_force = false;
  info_.caps.has_orientation = true;
  info_.caps.has_led = true;
  info_.caps.max_force_n = 0.0;
  info_.caps.max_stiffness_n_per_mm = 0.0;
  if (info_.caps.button_count == 0) info_.caps.button_count = 2;
  state_.position_mm = 0.5 * (info_.caps.workspace_min_mm + info_.caps.workspace_max_mm);
}

glm::dvec3 SpaceMouseDevice::deflection(const glm::ivec3& counts) const {
  glm::dvec3 d;
  for (int i = 0; i < 3; ++i) d[i] = std::abs(counts[i]) <= params_.deadband_counts ? 0.0 : double(counts[i]);
  return d;
}

void SpaceMouseDevice::apply(const SpaceMouseReport& r) {
  if (r.has_translation) translation_ = r.translation;
  if (r.has_rotation) rotation_ = r.rotation;
  if (r.has_buttons) state_.buttons = r.buttons;
}

DeviceState SpaceMouseDevice::poll(double dt_s) {
  if (!state_.connected) return state_;
  if (!std::isfinite(dt_s) || dt_s < 0.0) dt_s = 0.0;  // a bad clock must not put NaN in the cursor
  state_.fault.clear();
  std::array<std::uint8_t, 64> buf{};
  for (int k = 0; k < params_.max_reports_per_poll; ++k) {
    const int n = transport_->read(buf, 0);
    if (n == 0) break;
    if (n < 0) {
      state_.connected = false;
      const std::string why = transport_->last_error();
      state_.fault = "device unplugged (read error" + (why.empty() ? std::string() : ": " + why) + ")";
      state_.velocity_mm_s = glm::dvec3(0.0);
      return state_;
    }
    const SpaceMouseReport r = decode_spacemouse_report(std::span(buf.data(), std::size_t(n)), layout_);
    if (!r.ok()) {
      state_.fault = r.fault;  // this poll's; the state keeps the last good report
      continue;
    }
    ++state_.reports;
    apply(r);
  }
  const glm::dvec3 lo = info_.caps.workspace_min_mm, hi = info_.caps.workspace_max_mm;
  const glm::dvec3 centre = 0.5 * (lo + hi);
  const glm::dvec3 t = deflection(translation_), w = deflection(rotation_);
  const glm::dvec3 before = state_.position_mm;
  if (params_.control == SpaceMouseControl::position) {
    state_.position_mm = glm::clamp(centre + t * params_.position_gain_mm, lo, hi);
    state_.orientation = rotation_from_vector(w * params_.rotation_gain_rad);
    state_.velocity_mm_s = dt_s > 0.0 ? (state_.position_mm - before) / dt_s : glm::dvec3(0.0);
  } else {
    const glm::dvec3 v = t * params_.rate_mm_s;
    state_.position_mm = glm::clamp(before + v * dt_s, lo, hi);
    // Against a wall the cursor does not move, so it reports no velocity into it.
    state_.velocity_mm_s = dt_s > 0.0 ? (state_.position_mm - before) / dt_s : glm::dvec3(0.0);
    state_.orientation = glm::normalize(rotation_from_vector(w * params_.rotation_rate_rad_s * dt_s) * state_.orientation);
  }
  return state_;
}

void SpaceMouseDevice::set_led(bool on) {
  if (!state_.connected) return;
  const std::array<std::uint8_t, 2> report{0x04, std::uint8_t(on ? 1 : 0)};
  if (transport_->write(report) < 0) state_.fault = "LED report failed: " + transport_->last_error();
}

}  // namespace tessera::haptics
