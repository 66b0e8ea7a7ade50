#pragma once
// A device without hardware: the stylus as a mass held by a hand (a spring-damper to where the
// user holds it), driven by the mouse or by a script, and pushed by the forces the servo loop
// sends. It makes every haptic feature run and be tested with no device attached. Integrated
// finely under the held force, as physics would move a real stylus, so what a passivity test
// measures is the controller's doing, not the hand model's.
#include <atomic>
#include <string>

#include "tessera/core/params.hpp"
#include "tessera/haptics/device.hpp"
#include "tessera/haptics/triple_buffer.hpp"

namespace tessera::haptics {

struct VirtualHandParams {
  double mass_kg = 0.1;                     // stylus and the hand's effective mass
  double hand_stiffness_n_per_mm = 0.02;    // a light grip toward the hand position
  double hand_damping_n_s_per_mm = 0.0005;  // the arm's own damping (a light hold)
  double follow_time_s = 0.03;              // a relaxed hand drifts after the stylus with this lag; 0 = the hand stays put
  double max_force_n = 3.3;                 // like a 3D Systems Touch
  double max_stiffness_n_per_mm = 1.0;
};

inline const FieldTable<VirtualHandParams> virtual_hand_fields{"virtual_hand", "Virtual haptic device (hand model)", {
    field<&VirtualHandParams::mass_kg>("hand_mass", range(0.001, 10.0), "kg", "stylus plus hand effective mass"),
    field<&VirtualHandParams::hand_stiffness_n_per_mm>("hand_stiffness", range(0.0, 10.0), "N/mm", "grip toward the hand position"),
    field<&VirtualHandParams::hand_damping_n_s_per_mm>("hand_damping", range(0.0, 1.0), "N·s/mm", "the arm's own damping"),
    field<&VirtualHandParams::follow_time_s>("follow_time", range(0.0, 10.0), "s", "a relaxed hand follows the stylus with this lag; 0 = it stays put"),
    field<&VirtualHandParams::max_force_n>("device_max_force", range(0.1, 100.0), "N", "device force limit"),
    field<&VirtualHandParams::max_stiffness_n_per_mm>("device_max_stiffness", range(0.01, 100.0), "N/mm", "stiffest coupling offered"),
}};

class VirtualDevice final : public Device {
 public:
  explicit VirtualDevice(const VirtualHandParams& params = {}, const glm::dvec3& start_mm = glm::dvec3(0.0));

  const DeviceInfo& info() const override { return info_; }
  DeviceState poll(double dt_s) override;
  void set_force(const glm::dvec3& force_n) override;

  /// Any thread (mouse, script): where the hand holds the stylus, and the buttons held.
  void set_hand(const glm::dvec3& hand_mm);
  void set_buttons(std::uint32_t buttons) { buttons_.store(buttons, std::memory_order_relaxed); }
  /// Any thread: the next poll reports the device gone (tests of the unplug path).
  void unplug(std::string why = "virtual device unplugged");

  /// Servo thread: kinetic energy plus the hand spring's, J.
  double energy_j() const;
  const glm::dvec3& hand_mm() const { return hand_mm_; }
  const glm::dvec3& applied_force_n() const { return force_n_; }

 private:
  DeviceInfo info_;
  VirtualHandParams params_;
  glm::dvec3 x_mm_{0.0}, v_mm_s_{0.0}, hand_mm_{0.0}, force_n_{0.0};
  TripleBuffer<glm::dvec3> hand_in_;
  std::atomic<std::uint32_t> buttons_{0};
  std::atomic<bool> unplugged_{false};
  std::string unplug_reason_;  // written before unplugged_ is set
  std::uint64_t polls_ = 0;
};

}  // namespace tessera::haptics
