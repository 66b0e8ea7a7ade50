#include "tessera/haptics/haptic_controller.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace tessera::haptics {

const char* to_string(HapticMode mode) { return mode == HapticMode::feel ? "feel" : "track"; }

WorkspaceMap fit_workspace(const Bounds& scene, const DeviceCaps& caps, double fill) {
  WorkspaceMap m;
  m.device_center_mm = 0.5 * (caps.workspace_min_mm + caps.workspace_max_mm);
  if (scene.empty()) return m;
  m.scene_center_a = scene.center();
  const glm::dvec3 ws = caps.workspace_max_mm - caps.workspace_min_mm;
  const glm::dvec3 sz = glm::max(scene.size(), glm::dvec3(1.0));
  const double s = std::min({ws.x / sz.x, ws.y / sz.y, ws.z / sz.z});
  m.mm_per_a = std::max(1e-3, fill * s);
  return m;
}

double PlayClock::frame_at(double now_s) const {
  const double f = frame + fps * (now_s - wall_s);
  return std::clamp(f, 0.0, std::max(0.0, last_frame));
}

HapticController::HapticController(std::unique_ptr<Device> device) : device_(std::move(device)) {}

void HapticController::fault(HapticOutput& out, const char* why) {
  // Copy without allocating: the servo thread never touches the heap.
  if (!latched_fault_ || std::strncmp(fault_text_, why, sizeof fault_text_ - 1) != 0) {
    std::strncpy(fault_text_, why, sizeof fault_text_ - 1);
    fault_text_[sizeof fault_text_ - 1] = 0;
    ++faults_;
  }
  latched_fault_ = true;
  out.force_n = glm::dvec3(0.0);
}

glm::dvec3 HapticController::coupling_force(const HapticInput& in, const glm::dvec3& target_mm,
                                            const glm::dvec3& target_v_mm_s, const glm::dvec3& target_a_mm_s2,
                                            const DeviceState& s, double dt_s) {
  const CouplingParams& c = in.coupling;
  const double k = c.stiffness_n_per_mm * 1e3, b = c.damping_n_s_per_mm * 1e3;  // SI
  const double fmax = std::min(c.max_force_n, device_->info().caps.max_force_n);
  const glm::dvec3 d = (target_mm - s.position_mm) * 1e-3;
  const glm::dvec3 dv = (target_v_mm_s - s.velocity_mm_s) * 1e-3;
  const glm::dvec3 ff = c.feedforward ? device_->info().caps.effective_mass_kg * target_a_mm_s2 * 1e-3 : glm::dvec3(0.0);
  glm::dvec3 f = k * d + b * dv + ff;
  if (c.passivity) {
    // Stored energy of the clamped spring (quadratic, then linear beyond the force limit).
    const double dl = glm::length(d), d0 = k > 0.0 ? fmax / k : 0.0;
    const double stored = dl <= d0 ? 0.5 * k * dl * dl : fmax * (dl - 0.5 * d0);
    // The feed-forward push is the trajectory's input, like the target's motion: not booked as
    // energy the rendering created.
    passivity_.observe(last_force_n_ - last_feedforward_n_, s.position_mm * 1e-3, target_mm * 1e-3, stored);
    f = passivity_.correct(f, s.velocity_mm_s * 1e-3, dt_s, c.max_passivity_damping_n_s_per_mm * 1e3);
  }
  const double m = glm::length(f);
  const double scale = (m > fmax && m > 0.0) ? fmax / m : 1.0;
  last_feedforward_n_ = ff * scale;
  return f * scale;
}

glm::dvec3 HapticController::contact_force(const HapticInput& in, const DeviceState& s, HapticOutput& out, double dt_s) {
  if (in.contact != contact_) {
    // A new surface (a new frame, other settings): the proxy carries over from where it was.
    const glm::dvec3 from = contact_ ? contact_->proxy() : out.cursor_a;
    contact_ = in.contact;
    if (contact_) contact_->reset(from);
  }
  if (!contact_) return glm::dvec3(0.0);
  if (!was_touching_) contact_->reset(out.cursor_a);  // back from a grab: start from the stylus
  const mol::haptics::ContactSample cs = contact_->step(out.cursor_a);
  out.proxy_a = cs.proxy;
  out.normal = cs.normal;
  out.in_contact = cs.in_contact;
  out.sticking = cs.sticking;
  out.contact_atom = contact_atom_ = cs.atom;
  // The contact spring as the hand feels it: N/Å of scene over mm per Å gives N/mm.
  const double k = contact_->params().stiffness / in.map.mm_per_a * 1e3;  // N/m
  const glm::dvec3 proxy_mm = in.map.to_device(cs.proxy);
  const glm::dvec3 d = (proxy_mm - s.position_mm) * 1e-3;
  if (!was_touching_) {
    passivity_.reset();
    last_force_n_ = glm::dvec3(0.0);
  }
  last_feedforward_n_ = glm::dvec3(0.0);
  glm::dvec3 f = cs.force;
  if (in.coupling.passivity) {
    passivity_.observe(last_force_n_, s.position_mm * 1e-3, proxy_mm * 1e-3, 0.5 * k * glm::dot(d, d));
    f = passivity_.correct(f, s.velocity_mm_s * 1e-3, dt_s, in.coupling.max_passivity_damping_n_s_per_mm * 1e3);
  }
  const double fmax = std::min(in.coupling.max_force_n, device_->info().caps.max_force_n);
  const double m = glm::length(f);
  if (m > fmax && m > 0.0) f *= fmax / m;
  if (!std::isfinite(f.x + f.y + f.z)) f = glm::dvec3(0.0);
  return f;
}

void HapticController::tick(double now_s, double dt_s) {
  input_.update();
  const HapticInput& in = input_.read();
  HapticOutput& out = output_.write_slot();
  const DeviceState s = device_->poll(dt_s);
  out.cursor_a = in.map.to_scene(s.position_mm);
  out.connected = s.connected;
  out.force_n = glm::dvec3(0.0);
  out.grabbed = false;
  out.tracking_error_a = 0.0;
  out.proxy_a = out.cursor_a;
  out.in_contact = out.sticking = false;
  out.contact_atom = mol::haptics::no_atom;
  bool touching = false;

  const bool pressed = s.connected && s.fault.empty() && (s.buttons & 1u);
  if (pressed && !was_pressed_) {
    ++press_;
    press_point_a_ = out.cursor_a;
    press_atom_ = contact_atom_;  // feel: the atom touched is the one grabbed
    latched_fault_ = false;  // a new press is a new attempt
  }
  if (!s.connected || !s.fault.empty()) {
    fault(out, s.fault.empty() ? "device disconnected" : s.fault.c_str());
  } else if (pressed && !latched_fault_) {
    // Grabbed: the atom's path when its target has arrived, else held at the press point.
    glm::dvec3 target_a = press_point_a_, target_v_a_s(0.0), target_acc_a_s2(0.0);
    const bool tracking = in.target && in.target_press == press_ && !in.target->empty();
    if (tracking) {
      out.frame = in.clock.frame_at(now_s);
      target_a = in.target->at(out.frame);
      const bool moving = in.clock.fps > 0.0 && out.frame > 0.0 && out.frame < in.clock.last_frame;
      if (moving) {
        target_v_a_s = in.target->derivative(out.frame) * in.clock.fps;
        target_acc_a_s2 = in.target->second_derivative(out.frame) * (in.clock.fps * in.clock.fps);
      }
    }
    const glm::dvec3 goal_mm = in.map.to_device(target_a);
    const DeviceCaps& caps = device_->info().caps;
    const glm::dvec3 slack = 0.25 * (caps.workspace_max_mm - caps.workspace_min_mm);
    const bool inside = glm::all(glm::greaterThanEqual(goal_mm, caps.workspace_min_mm - slack)) &&
                        glm::all(glm::lessThanEqual(goal_mm, caps.workspace_max_mm + slack)) &&
                        std::isfinite(goal_mm.x + goal_mm.y + goal_mm.z);
    if (!inside) {
      fault(out, "the grabbed atom's path leaves the device workspace: grab released (press again to re-grab)");
    } else {
      glm::dvec3 target_v_mm_s = in.map.mm_per_a * target_v_a_s, target_acc_mm_s2 = in.map.mm_per_a * target_acc_a_s2;
      if (!was_grabbing_) {
        passivity_.reset();  // a new grab: its spring's energy is booked from the next tick
        last_force_n_ = glm::dvec3(0.0);
        slewed_target_mm_ = goal_mm;
      } else {
        // A jump of the target (the player looping back) is caught up at a bounded speed.
        const glm::dvec3 gap = goal_mm - slewed_target_mm_;
        const double len = glm::length(gap), step = in.coupling.max_target_speed_mm_s * std::max(dt_s, 0.0);
        if (len > step && len > 0.0) {
          slewed_target_mm_ += gap * (step / len);
          target_v_mm_s = gap * (in.coupling.max_target_speed_mm_s / len);
          target_acc_mm_s2 = glm::dvec3(0.0);
        } else {
          slewed_target_mm_ = goal_mm;
        }
      }
      out.force_n = coupling_force(in, slewed_target_mm_, target_v_mm_s, target_acc_mm_s2, s, dt_s);
      out.target_a = target_a;
      out.grabbed = true;
      out.tracking_error_a = glm::length(out.cursor_a - target_a);
      if (tracking) max_error_a_ = std::max(max_error_a_, out.tracking_error_a);
    }
  } else if (!pressed && in.coupling.mode == HapticMode::feel) {
    out.force_n = contact_force(in, s, out, dt_s);
    touching = true;
  }
  if (!touching) contact_atom_ = mol::haptics::no_atom;
  was_touching_ = touching;
  was_grabbing_ = out.grabbed;
  was_pressed_ = pressed;
  device_->set_force(out.force_n);
  last_force_n_ = out.force_n;
  max_force_n_ = std::max(max_force_n_, glm::length(out.force_n));

  out.press = press_;
  out.pressed = pressed;
  out.press_point_a = press_point_a_;
  out.press_atom = press_atom_;
  out.passivity_energy_j = passivity_.energy_j();
  out.faults = faults_;
  std::memcpy(out.fault, fault_text_, sizeof out.fault);
  output_.publish();
  samples_.push({static_cast<float>(now_s), static_cast<float>(glm::length(out.force_n)), static_cast<float>(out.tracking_error_a)});
}

}  // namespace tessera::haptics
