#pragma once
// A HID PID force-feedback stick as a haptic Device: one constant-force effect created at start,
// updated from the servo loop; the stick's X/Y/Z are the position input.
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/haptics/device.hpp"
#include "tessera/haptics/hid_descriptor.hpp"
#include "tessera/haptics/hid_pid.hpp"
#include "tessera/haptics/hid_transport.hpp"

namespace tessera::haptics {

struct HidPidParams {
  double max_force_n = 4.0;     // N at full magnitude (HID does not say; a typical FFB stick)
  double safety_limit_n = 4.0;  // never asked for more than this, whatever the servo loop wants
  double gain = 1.0;            // force scale applied before the limits
  double direction_resend_deg = 2.0;  // Set Effect (direction) only when it turned this much
  double device_gain = 1.0;     // Device Gain report at start, 0..1
  int max_reports_per_poll = 64;
};

class HidPidDevice : public Device {
 public:
  /// Parses the transport's descriptor, resets the device, creates the effect and starts it.
  /// info.caps gets has_force, max_force_n and the button count; the workspace stays the caller's.
  /// Throws tessera::Error when the descriptor lacks PID reports or the device refuses the block.
  HidPidDevice(std::unique_ptr<HidTransport> transport, DeviceInfo info, HidPidParams params = {});
  ~HidPidDevice() override;  // zero force, Stop All Effects
  HidPidDevice(const HidPidDevice&) = delete;
  HidPidDevice& operator=(const HidPidDevice&) = delete;

  const DeviceInfo& info() const override { return info_; }
  DeviceState poll(double dt_s) override;
  void set_force(const glm::dvec3& force_n) override;
  /// Zero force and Stop All Effects (also on unplug, write failure and destruction).
  void release();

  std::uint8_t effect_block() const { return block_; }
  glm::dvec2 last_force_n() const { return last_force_; }  // what was last sent, after the clamps

 private:
  bool send(const std::vector<std::uint8_t>& report);
  void fail(const std::string& why);
  void decode_input(std::span<const std::uint8_t> report);

  std::unique_ptr<HidTransport> transport_;
  DeviceInfo info_;
  HidPidParams params_;
  HidReportLayout layout_;
  pid::PidReports reports_;
  std::uint8_t block_ = 0;
  DeviceState state_;
  glm::dvec2 last_force_{0.0};
  std::vector<std::uint8_t> input_buffer_;
  std::vector<std::uint8_t> last_constant_force_;  // last report sent, to skip repeats
  double last_direction_deg_ = 0.0;
  bool released_ = false;
  const HidField *x_ = nullptr, *y_ = nullptr, *z_ = nullptr;
  std::uint32_t xe_ = 0, ye_ = 0, ze_ = 0;
};

}  // namespace tessera::haptics
