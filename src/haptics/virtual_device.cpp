#include "tessera/haptics/virtual_device.hpp"

#include <algorithm>
#include <cmath>

namespace tessera::haptics {

VirtualDevice::VirtualDevice(const VirtualHandParams& params, const glm::dvec3& start_mm)
    : params_(params), x_mm_(start_mm), hand_mm_(start_mm), hand_in_(start_mm) {
  info_.name = "virtual";
  info_.path = "virtual:0";
  info_.family = DeviceFamily::virtual_device;
  info_.caps.has_force = true;
  info_.caps.button_count = 2;
  info_.caps.max_force_n = params.max_force_n;
  info_.caps.max_stiffness_n_per_mm = params.max_stiffness_n_per_mm;
  info_.caps.effective_mass_kg = params.mass_kg;
}

void VirtualDevice::set_hand(const glm::dvec3& hand_mm) { hand_in_.publish(hand_mm); }

void VirtualDevice::unplug(std::string why) {
  unplug_reason_ = std::move(why);
  unplugged_.store(true, std::memory_order_release);
}

void VirtualDevice::set_force(const glm::dvec3& force_n) {
  const double m = glm::length(force_n);
  const double cap = info_.caps.max_force_n;
  force_n_ = (m > cap && m > 0.0) ? force_n * (cap / m) : force_n;
  if (!(m == m)) force_n_ = glm::dvec3(0.0);  // NaN never reaches the hand
}

DeviceState VirtualDevice::poll(double dt_s) {
  DeviceState s;
  if (unplugged_.load(std::memory_order_acquire)) {
    s.connected = false;
    s.fault = unplug_reason_;
    s.position_mm = x_mm_;
    force_n_ = glm::dvec3(0.0);
    return s;
  }
  if (hand_in_.update()) hand_mm_ = hand_in_.read();
  // A stalled servo thread (a descheduled VM, a debugger) does not stop a real stylus: the held
  // force acts for the whole gap. Beyond 0.1 s it is a pause, not a period.
  const double dt = std::clamp(dt_s, 0.0, 0.1);
  if (dt > 0.0) {
    // The hand is a physical system under a zero-order-held force, as a real device is: integrated
    // finely (RK4, 8 substeps) so that the model itself neither adds nor removes energy and a
    // passivity test sees exactly what the sampled controller does.
    const double m = params_.mass_kg;
    const double k = params_.hand_stiffness_n_per_mm * 1e3;  // N/m
    const double b = params_.hand_damping_n_s_per_mm * 1e3;  // N s/m
    const glm::dvec3 h = hand_mm_ * 1e-3, f = force_n_;
    glm::dvec3 x = x_mm_ * 1e-3, v = v_mm_s_ * 1e-3;
    auto accel = [&](const glm::dvec3& xx, const glm::dvec3& vv) { return (f + k * (h - xx) - b * vv) / m; };
    const int kSub = std::max(8, static_cast<int>(std::ceil(dt / 1.25e-4)));  // RK4 steps of at most 125 µs
    const double hs = dt / kSub;
    for (int i = 0; i < kSub; ++i) {
      const glm::dvec3 a1 = accel(x, v), v1 = v;
      const glm::dvec3 a2 = accel(x + 0.5 * hs * v1, v + 0.5 * hs * a1), v2 = v + 0.5 * hs * a1;
      const glm::dvec3 a3 = accel(x + 0.5 * hs * v2, v + 0.5 * hs * a2), v3 = v + 0.5 * hs * a2;
      const glm::dvec3 a4 = accel(x + hs * v3, v + hs * a3), v4 = v + hs * a3;
      x += hs / 6.0 * (v1 + 2.0 * v2 + 2.0 * v3 + v4);
      v += hs / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    }
    x_mm_ = x * 1e3;
    v_mm_s_ = v * 1e3;
    if (params_.follow_time_s > 0.0) {
      // The relaxed hand drifts toward the stylus: it only ever shortens the hand spring.
      const double a = std::min(1.0, dt / params_.follow_time_s);
      hand_mm_ += a * (x_mm_ - hand_mm_);
    }
  }
  s.position_mm = x_mm_;
  s.velocity_mm_s = v_mm_s_;
  s.buttons = buttons_.load(std::memory_order_relaxed);
  s.reports = ++polls_;
  return s;
}

double VirtualDevice::energy_j() const {
  const double m = params_.mass_kg, k = params_.hand_stiffness_n_per_mm * 1e3;
  const glm::dvec3 v = v_mm_s_ * 1e-3, d = (x_mm_ - hand_mm_) * 1e-3;
  return 0.5 * m * glm::dot(v, v) + 0.5 * k * glm::dot(d, d);
}

}  // namespace tessera::haptics
