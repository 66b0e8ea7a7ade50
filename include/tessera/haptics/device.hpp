#pragma once
// The one interface every haptic or 3D input device is driven through (docs/haptics.md).
// Device space is the device's own: millimetres, newtons, seconds; the servo loop maps it to the
// scene. A Device is owned and polled by exactly one thread, the servo thread; nothing here locks.
// Backends: virtual (virtual_device.hpp), 3Dconnexion over hidapi (spacemouse.hpp), HID PID
// force feedback over hidapi (hid_pid_device.hpp). A native force-arm backend (OpenHaptics,
// Force Dimension SDK, libnifalcon) is one more subclass; docs/haptics.md says how.
#include <cstdint>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace tessera::haptics {

enum class DeviceFamily : std::uint8_t {
  virtual_device,  // mass-spring-damper hand model driven by the mouse or a script
  spacemouse,      // 3Dconnexion 6-DOF, input only (7-byte or 13-byte reports)
  hid_pid,         // HID force feedback (usage page 0x0F), constant-force effect from the servo loop
  native,          // force arms through a vendor SDK (not built here)
};
const char* to_string(DeviceFamily family);

/// What a device can do; fixed for the life of a Device.
struct DeviceCaps {
  bool has_force = false;        // force output (else set_force is accepted and ignored)
  bool has_orientation = false;  // orientation is measured (else identity)
  bool has_led = false;
  int button_count = 0;
  glm::dvec3 workspace_min_mm{-80.0, -60.0, -60.0};  // reachable box, device axes
  glm::dvec3 workspace_max_mm{80.0, 60.0, 60.0};
  double max_force_n = 0.0;           // continuous force the device may be asked for
  double max_stiffness_n_per_mm = 0.0;  // stiffest coupling it renders without buzzing
  double effective_mass_kg = 0.0;       // moving mass the servo may feed forward (0 = unknown)
};

struct DeviceInfo {
  std::string name;     // "SpaceNavigator", "virtual"
  std::string path;     // hidapi path, "virtual:0"
  std::string serial;
  std::uint16_t vendor_id = 0, product_id = 0;
  DeviceFamily family = DeviceFamily::virtual_device;
  DeviceCaps caps;
};

/// One sample of the device, taken by poll().
struct DeviceState {
  glm::dvec3 position_mm{0.0};       // end effector / 3D cursor, device axes
  glm::dquat orientation{1, 0, 0, 0};
  glm::dvec3 velocity_mm_s{0.0};     // estimated where the device does not measure it
  std::uint32_t buttons = 0;         // bit i = button i held
  bool connected = true;             // false once the device is gone (unplugged, read error)
  std::string fault;                 // non-empty: why the last poll failed (bad report, unplug)
  std::uint64_t reports = 0;         // input reports consumed so far
};

class Device {
 public:
  virtual ~Device() = default;
  virtual const DeviceInfo& info() const = 0;
  /// Servo thread, once per tick: consume pending input without blocking and advance the
  /// device's own model by dt_s (rate control, the virtual hand). Never throws: failures come back
  /// as connected = false or a fault, and the caller zeroes the force.
  virtual DeviceState poll(double dt_s) = 0;
  /// Force on the user's hand, device axes, N. The device clamps it to caps.max_force_n itself,
  /// so no caller can exceed the maximum. Input-only devices ignore it.
  virtual void set_force(const glm::dvec3& force_n) = 0;
  virtual void set_led(bool on) {}
};

}  // namespace tessera::haptics
