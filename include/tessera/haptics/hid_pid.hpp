#pragma once
// USB HID PID 1.0 (force feedback, usage page 0x0F): the reports a constant-force effect needs,
// located in a parsed descriptor by their PID usages and packed byte-exact.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tessera/haptics/hid_descriptor.hpp"

namespace tessera::haptics::pid {

// PID usages (HID PID 1.0 table 2).
enum Usage : std::uint16_t {
  set_effect_report = 0x21, effect_block_index = 0x22, effect_type = 0x25, et_constant_force = 0x26,
  duration = 0x50, sample_period = 0x51, gain = 0x52, trigger_button = 0x53, trigger_repeat_interval = 0x54,
  axes_enable = 0x55, direction_enable = 0x56, direction = 0x57,
  byte_count = 0x3B,  // on the generic desktop page (0x01), as the PID sample descriptor has it
  magnitude = 0x70, set_constant_force_report = 0x73, effect_operation_report = 0x77,
  effect_operation = 0x78, op_effect_start = 0x79, op_effect_start_solo = 0x7A, op_effect_stop = 0x7B,
  loop_count = 0x7C, device_gain_report = 0x7D, device_gain = 0x7E, block_load_report = 0x89,
  block_load_status = 0x8B, block_load_success = 0x8C, block_load_full = 0x8D, block_load_error = 0x8E,
  device_control = 0x96, dc_enable_actuators = 0x97, dc_disable_actuators = 0x98,
  dc_stop_all_effects = 0x99, dc_device_reset = 0x9A, dc_device_pause = 0x9B, dc_device_continue = 0x9C,
  create_new_effect_report = 0xAB, ram_pool_available = 0xAC,
};

struct SetEffect {
  std::uint8_t block_index = 1;
  std::optional<std::uint32_t> duration_ms;  // empty: infinite (0xFFFF, or the field's maximum)
  std::uint32_t trigger_repeat_ms = 0;
  std::uint32_t sample_period_ms = 0;
  double gain = 1.0;                // 0..1 of the field's range
  int trigger_button = 0;           // 0: none
  bool enable_x = true, enable_y = true;
  bool direction_enable = true;     // one polar direction for all axes
  double direction_deg = 0.0;       // polar: 0 = north (-Y), clockwise, where the force comes from
};

struct BlockLoad {
  std::uint8_t block_index = 0;
  std::uint16_t status = 0;   // block_load_success / _full / _error
  std::int32_t ram_pool_available = -1;  // -1: not reported
};

/// The PID reports of one descriptor. locate() throws tessera::Error (unsupported) naming the
/// first report or field it misses; packers return a full buffer, report ID first.
class PidReports {
 public:
  static PidReports locate(const HidReportLayout& layout);

  std::vector<std::uint8_t> set_effect(const SetEffect& e) const;
  /// magnitude: -1..1 of the field's logical range (clamped).
  std::vector<std::uint8_t> set_constant_force(std::uint8_t block_index, double magnitude) const;
  std::vector<std::uint8_t> effect_operation(std::uint8_t block_index, Usage op, int loop_count = 1) const;
  std::vector<std::uint8_t> device_gain(double gain) const;  // 0..1
  std::vector<std::uint8_t> device_control(Usage command) const;
  std::vector<std::uint8_t> create_new_effect() const;        // feature: a constant-force block
  std::uint8_t block_load_report_id() const { return block_load_id_; }
  std::uint32_t block_load_bytes() const;
  /// Parses a Block Load feature report read back after create_new_effect.
  BlockLoad parse_block_load(std::span<const std::uint8_t> report) const;

 private:
  const HidReportLayout* layout_ = nullptr;  // not owned: the caller keeps the layout alive
  std::uint8_t set_effect_id_ = 0, constant_force_id_ = 0, operation_id_ = 0, gain_id_ = 0, control_id_ = 0,
               create_id_ = 0, block_load_id_ = 0;
};

}  // namespace tessera::haptics::pid
