#include "tessera/haptics/hid_pid_device.hpp"

#include <algorithm>
#include <cmath>

#include "tessera/core/status.hpp"
#include "tessera/haptics/hid_enumerate.hpp"

namespace tessera::haptics {
namespace {

double angle_between_deg(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 360.0);
  return std::min(d, 360.0 - d);
}

}  // namespace

HidPidDevice::HidPidDevice(std::unique_ptr<HidTransport> transport, DeviceInfo info, HidPidParams params)
    : transport_(std::move(transport)), info_(std::move(info)), params_(params) {
  const auto descriptor = transport_->report_descriptor();
  if (descriptor.empty()) throw Error(StatusCode::unsupported, "HID PID: no report descriptor for \"" + info_.path + "\"");
  layout_ = parse_hid_descriptor(descriptor);
  reports_ = pid::PidReports::locate(layout_);
  info_.family = DeviceFamily::hid_pid;
  info_.caps.has_force = true;
  info_.caps.max_force_n = params_.max_force_n;
  if (info_.caps.max_stiffness_n_per_mm == 0.0) info_.caps.max_stiffness_n_per_mm = default_caps(DeviceFamily::hid_pid).max_stiffness_n_per_mm;
  x_ = layout_.find_variable(HidReportKind::input, hid_usage(usage_page_generic_desktop, 0x30), 0, &xe_);
  y_ = layout_.find_variable(HidReportKind::input, hid_usage(usage_page_generic_desktop, 0x31), 0, &ye_);
  z_ = layout_.find_variable(HidReportKind::input, hid_usage(usage_page_generic_desktop, 0x32), 0, &ze_);
  int buttons = 0;
  for (const auto& f : layout_.fields)
    if (f.kind == HidReportKind::input && !f.is_array && !f.is_constant && f.usage_page == usage_page_button) buttons += int(f.count);
  info_.caps.button_count = std::min(buttons, 32);
  state_.position_mm = 0.5 * (info_.caps.workspace_min_mm + info_.caps.workspace_max_mm);
  std::uint32_t input_bytes = 64;  // sized once: the servo thread does not allocate to read
  for (const auto& r : layout_.reports)
    if (r.kind == HidReportKind::input) input_bytes = std::max(input_bytes, r.bytes);
  input_buffer_.assign(input_bytes, 0);

  auto must = [&](bool ok, const char* what) {
    if (!ok) throw Error(StatusCode::io_error, std::string("HID PID: ") + what + " failed: " + transport_->last_error());
  };
  must(send(reports_.device_control(pid::dc_device_reset)), "Device Reset");
  must(send(reports_.device_control(pid::dc_enable_actuators)), "Enable Actuators");
  must(send(reports_.device_gain(params_.device_gain)), "Device Gain");
  must(transport_->send_feature_report(reports_.create_new_effect()) >= 0, "Create New Effect");
  std::vector<std::uint8_t> load(std::max<std::uint32_t>(reports_.block_load_bytes(), 1), 0);
  load[0] = reports_.block_load_report_id();
  const int n = transport_->get_feature_report(load);
  must(n >= 0, "reading PID Block Load");
  const pid::BlockLoad b = reports_.parse_block_load(std::span(load.data(), std::size_t(n)));
  if (b.status != pid::block_load_success)
    throw Error(StatusCode::unsupported, std::string("HID PID: the device refused the constant-force effect (") +
                                             (b.status == pid::block_load_full ? "effect memory full" : "block load error") + ")");
  block_ = b.block_index;
  must(send(reports_.set_effect({.block_index = block_, .direction_deg = 0.0})), "Set Effect");
  last_constant_force_ = reports_.set_constant_force(block_, 0.0);
  must(send(last_constant_force_), "Set Constant Force");
  must(send(reports_.effect_operation(block_, pid::op_effect_start, 1)), "Effect Start");
}

HidPidDevice::~HidPidDevice() { release(); }

bool HidPidDevice::send(const std::vector<std::uint8_t>& report) { return transport_->write(report) >= 0; }

void HidPidDevice::release() {
  if (released_) return;
  released_ = true;
  last_force_ = glm::dvec2(0.0);
  // Best effort: if the device is gone these fail, and it has stopped anyway.
  try {
    send(reports_.set_constant_force(block_, 0.0));
    send(reports_.device_control(pid::dc_stop_all_effects));
  } catch (...) {
  }
}

void HidPidDevice::fail(const std::string& why) {
  state_.fault = why;
  release();
}

void HidPidDevice::set_force(const glm::dvec3& force_n) {
  if (released_ || !state_.connected) return;
  // A 2-axis stick renders the device x, y components; z has no actuator.
  glm::dvec2 f = glm::dvec2(force_n) * params_.gain;
  if (!std::isfinite(f.x) || !std::isfinite(f.y)) f = glm::dvec2(0.0);
  const double limit = std::max(0.0, std::min(info_.caps.max_force_n, params_.safety_limit_n));
  const double len = glm::length(f);
  if (len > limit) f *= limit / len;
  const double fraction = info_.caps.max_force_n > 0.0 ? glm::length(f) / info_.caps.max_force_n : 0.0;
  try {
    if (fraction > 0.0) {
      // Polar direction, DirectInput style: where the force comes from, 0 = north (-Y), clockwise.
      double deg = std::atan2(-f.x, f.y) * 180.0 / M_PI;
      if (deg < 0.0) deg += 360.0;
      if (angle_between_deg(deg, last_direction_deg_) > params_.direction_resend_deg) {
        if (!send(reports_.set_effect({.block_index = block_, .direction_deg = deg}))) return fail("Set Effect failed: " + transport_->last_error());
        last_direction_deg_ = deg;
      }
    }
    auto report = reports_.set_constant_force(block_, fraction);
    if (report != last_constant_force_) {
      if (!send(report)) return fail("Set Constant Force failed: " + transport_->last_error());
      last_constant_force_ = std::move(report);
    }
    last_force_ = f;
  } catch (const std::exception& e) {
    fail(e.what());
  }
}

void HidPidDevice::decode_input(std::span<const std::uint8_t> report) {
  const std::uint8_t id = layout_.uses_report_ids ? report[0] : 0;
  const std::uint32_t need = layout_.report_bytes(HidReportKind::input, id);
  if (need == 0) {
    state_.fault = "unknown input report ID " + std::to_string(id);
    return;
  }
  if (report.size() < need) {
    state_.fault = "input report " + std::to_string(id) + ": " + std::to_string(report.size()) + " bytes, expected " + std::to_string(need);
    return;
  }
  const glm::dvec3 lo = info_.caps.workspace_min_mm, hi = info_.caps.workspace_max_mm;
  auto axis = [&](const HidField* f, std::uint32_t e, int i) {
    if (!f || f->report_id != id || f->logical_max <= f->logical_min) return;
    const double t = (double(read_field(report, *f, e)) - f->logical_min) / (double(f->logical_max) - f->logical_min);
    state_.position_mm[i] = lo[i] + std::clamp(t, 0.0, 1.0) * (hi[i] - lo[i]);
  };
  axis(x_, xe_, 0);
  axis(y_, ye_, 1);
  axis(z_, ze_, 2);
  for (const auto& f : layout_.fields) {
    if (f.kind != HidReportKind::input || f.report_id != id || f.is_array || f.is_constant || f.usage_page != usage_page_button) continue;
    for (std::uint32_t i = 0; i < f.count; ++i) {
      const std::uint32_t button = (f.element_usage(i) & 0xFFFF);  // Button 1 is usage 1
      if (button < 1 || button > 32) continue;
      const std::uint32_t bit = 1u << (button - 1);
      state_.buttons = read_field(report, f, i) ? (state_.buttons | bit) : (state_.buttons & ~bit);
    }
  }
  ++state_.reports;
}

DeviceState HidPidDevice::poll(double dt_s) {
  if (!state_.connected) return state_;
  if (!std::isfinite(dt_s) || dt_s < 0.0) dt_s = 0.0;
  if (!released_) state_.fault.clear();
  auto& buf = input_buffer_;
  const glm::dvec3 before = state_.position_mm;
  for (int k = 0; k < params_.max_reports_per_poll; ++k) {
    const int n = transport_->read(buf, 0);
    if (n == 0) break;
    if (n < 0) {
      state_.connected = false;
      fail("device unplugged (read error: " + transport_->last_error() + ")");
      state_.velocity_mm_s = glm::dvec3(0.0);
      return state_;
    }
    try {
      decode_input(std::span(buf.data(), std::size_t(n)));
    } catch (const std::exception& e) {
      state_.fault = e.what();
    }
  }
  state_.velocity_mm_s = dt_s > 0.0 ? (state_.position_mm - before) / dt_s : glm::dvec3(0.0);
  return state_;
}

}  // namespace tessera::haptics
