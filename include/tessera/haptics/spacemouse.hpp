#pragma once
// 3Dconnexion 6-DOF input (SpaceNavigator, SpaceMouse): a pure report decoder and the Device
// that turns deflection into a 3D cursor by position or rate control. Input only: no force.
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include <glm/glm.hpp>

#include "tessera/haptics/device.hpp"
#include "tessera/haptics/hid_enumerate.hpp"
#include "tessera/haptics/hid_transport.hpp"

namespace tessera::haptics {

inline constexpr int spacemouse_full_scale = 350;  // logical range of every axis is ±350

/// One decoded report: what it carried, or why it was refused (fault non-empty).
struct SpaceMouseReport {
  bool has_translation = false, has_rotation = false, has_buttons = false;
  glm::ivec3 translation{0}, rotation{0};  // counts, ±350 nominal (devices overshoot a little)
  std::uint32_t buttons = 0;
  std::string fault;
  bool ok() const { return fault.empty(); }
};

/// bytes -> report. Wrong length or unknown report ID give a fault naming both, never UB.
SpaceMouseReport decode_spacemouse_report(std::span<const std::uint8_t> bytes, SpaceMouseLayout layout);

enum class SpaceMouseControl : std::uint8_t {
  position,  // cursor = deflection x gain: lets go and it springs back
  rate,      // cursor velocity = deflection x rate: lets go and it stays (navigation)
};

struct SpaceMouseParams {
  SpaceMouseControl control = SpaceMouseControl::rate;
  double position_gain_mm = 80.0 / spacemouse_full_scale;   // mm per count (full scale reaches x = 80 mm)
  double rate_mm_s = 200.0 / spacemouse_full_scale;         // mm/s per count
  double rotation_gain_rad = 1.0 / spacemouse_full_scale;   // rad per count, position control
  double rotation_rate_rad_s = 3.0 / spacemouse_full_scale; // rad/s per count, rate control
  int deadband_counts = 0;         // |deflection| at or below this reads as 0
  int max_reports_per_poll = 64;   // bounds a poll's work if the device floods
};

class SpaceMouseDevice : public Device {
 public:
  /// info.caps is filled here (input only, orientation, LED); the workspace stays the caller's.
  SpaceMouseDevice(std::unique_ptr<HidTransport> transport, DeviceInfo info, SpaceMouseLayout layout,
                   SpaceMouseParams params = {});
  const DeviceInfo& info() const override { return info_; }
  DeviceState poll(double dt_s) override;
  void set_force(const glm::dvec3&) override {}  // input only
  void set_led(bool on) override;                // output report 4

 private:
  void apply(const SpaceMouseReport& r);
  glm::dvec3 deflection(const glm::ivec3& counts) const;

  std::unique_ptr<HidTransport> transport_;
  DeviceInfo info_;
  SpaceMouseLayout layout_;
  SpaceMouseParams params_;
  DeviceState state_;
  glm::ivec3 translation_{0}, rotation_{0};  // last good deflection
};

}  // namespace tessera::haptics
