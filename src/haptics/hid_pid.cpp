// PID reports are found by usage, not by report ID: every force-feedback device numbers its
// reports differently, but the PID usages (HID PID 1.0) name the same fields on all of them.
#include "tessera/haptics/hid_pid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tessera/core/status.hpp"
#include "tessera/haptics/hid_enumerate.hpp"

namespace tessera::haptics::pid {
namespace {

constexpr std::uint32_t P(std::uint16_t id) { return hid_usage(usage_page_pid, id); }

std::string hex(unsigned v) {
  char b[8];
  std::snprintf(b, sizeof b, "0x%02X", v);
  return b;
}

const HidField& need_var(const HidReportLayout& l, HidReportKind k, std::uint32_t usage, std::uint32_t coll,
                         std::uint32_t* element, const char* what) {
  const HidField* f = l.find_variable(k, usage, coll, element);
  if (!f)
    throw Error(StatusCode::unsupported, std::string("HID PID: the descriptor has no ") + what + " (usage " +
                                             hex(usage & 0xFFFF) + " in collection " + hex(coll & 0xFFFF) + ")");
  return *f;
}

const HidField& need_array(const HidReportLayout& l, HidReportKind k, std::uint32_t usage, std::uint32_t coll,
                           const char* what) {
  const HidField* f = l.find_array(k, usage, coll);
  if (!f)
    throw Error(StatusCode::unsupported, std::string("HID PID: the descriptor has no ") + what + " (usage " +
                                             hex(usage & 0xFFFF) + " in collection " + hex(coll & 0xFFFF) + ")");
  return *f;
}

/// Writes element `usage` of a variable field in report `id`, when the descriptor has it.
bool put_var(std::vector<std::uint8_t>& buf, const HidReportLayout& l, HidReportKind k, std::uint8_t id,
             std::uint32_t usage, std::uint32_t coll, std::int64_t value) {
  for (const auto& f : l.fields) {
    if (f.kind != k || f.report_id != id || f.is_array || f.is_constant || (coll && !f.in_collection(coll))) continue;
    for (std::uint32_t i = 0; i < f.count; ++i)
      if (f.element_usage(i) == usage) {
        write_field(buf, f, value, i);
        return true;
      }
  }
  return false;
}

/// Selects `usage` in the array field of report `id` that lists it (value = logical min + index).
void put_selector(std::vector<std::uint8_t>& buf, const HidReportLayout& l, HidReportKind k, std::uint8_t id,
                  std::uint32_t usage, std::uint32_t coll, const char* what) {
  for (const auto& f : l.fields) {
    if (f.kind != k || f.report_id != id || !f.is_array || f.is_constant || (coll && !f.in_collection(coll))) continue;
    auto it = std::find(f.usages.begin(), f.usages.end(), usage);
    if (it != f.usages.end()) {
      write_field(buf, f, std::int64_t(f.logical_min) + (it - f.usages.begin()));
      return;
    }
  }
  throw Error(StatusCode::unsupported, std::string("HID PID: the descriptor cannot select ") + what + " (usage " + hex(usage & 0xFFFF) + ")");
}

/// fraction 0..1 of a field's logical range.
std::int64_t scaled(const HidField* f, double fraction) {
  if (!f) return 0;
  fraction = std::clamp(std::isfinite(fraction) ? fraction : 0.0, 0.0, 1.0);
  return f->logical_min + std::llround(fraction * (double(f->logical_max) - f->logical_min));
}

}  // namespace

PidReports PidReports::locate(const HidReportLayout& l) {
  using K = HidReportKind;
  PidReports r;
  r.layout_ = &l;
  r.set_effect_id_ = need_var(l, K::output, P(effect_block_index), P(set_effect_report), nullptr, "Set Effect Report").report_id;
  need_array(l, K::output, P(et_constant_force), P(set_effect_report), "constant-force Effect Type in Set Effect");
  r.constant_force_id_ = need_var(l, K::output, P(magnitude), P(set_constant_force_report), nullptr, "Set Constant Force Report").report_id;
  r.operation_id_ = need_array(l, K::output, P(op_effect_start), P(effect_operation_report), "Effect Operation Report").report_id;
  r.gain_id_ = need_var(l, K::output, P(pid::device_gain), P(device_gain_report), nullptr, "Device Gain Report").report_id;
  r.control_id_ = need_array(l, K::output, P(dc_stop_all_effects), P(pid::device_control), "PID Device Control").report_id;
  r.create_id_ = need_array(l, K::feature, P(et_constant_force), P(create_new_effect_report), "Create New Effect Report").report_id;
  r.block_load_id_ = need_var(l, K::feature, P(effect_block_index), P(block_load_report), nullptr, "PID Block Load Report").report_id;
  return r;
}

std::vector<std::uint8_t> PidReports::set_effect(const SetEffect& e) const {
  using K = HidReportKind;
  const auto& l = *layout_;
  auto buf = make_report(l, K::output, set_effect_id_);
  const std::uint8_t id = set_effect_id_;
  const std::uint32_t c = P(set_effect_report);
  put_var(buf, l, K::output, id, P(effect_block_index), c, e.block_index);
  put_selector(buf, l, K::output, id, P(et_constant_force), c, "Constant Force");
  if (const HidField* d = l.find_variable(K::output, P(duration), c)) {
    const std::int64_t infinite = std::min<std::int64_t>(0xFFFF, d->logical_max);
    write_field(buf, *d, e.duration_ms ? std::min<std::int64_t>(*e.duration_ms, infinite - 1) : infinite);
  }
  put_var(buf, l, K::output, id, P(trigger_repeat_interval), c, e.trigger_repeat_ms);
  put_var(buf, l, K::output, id, P(sample_period), c, e.sample_period_ms);
  put_var(buf, l, K::output, id, P(gain), c, scaled(l.find_variable(K::output, P(gain), c), e.gain));
  put_var(buf, l, K::output, id, P(trigger_button), c, e.trigger_button);
  put_var(buf, l, K::output, id, hid_usage(usage_page_generic_desktop, 0x30), P(axes_enable), e.enable_x ? 1 : 0);
  put_var(buf, l, K::output, id, hid_usage(usage_page_generic_desktop, 0x31), P(axes_enable), e.enable_y ? 1 : 0);
  put_var(buf, l, K::output, id, P(direction_enable), c, e.direction_enable ? 1 : 0);
  if (const HidField* d = l.find_variable(K::output, hid_usage(usage_page_ordinal, 1), P(direction))) {
    double deg = std::fmod(std::isfinite(e.direction_deg) ? e.direction_deg : 0.0, 360.0);
    if (deg < 0) deg += 360.0;
    write_field(buf, *d, scaled(d, deg / 360.0));
    put_var(buf, l, K::output, id, hid_usage(usage_page_ordinal, 2), P(direction), 0);
  }
  return buf;
}

std::vector<std::uint8_t> PidReports::set_constant_force(std::uint8_t block_index, double fraction) const {
  using K = HidReportKind;
  const auto& l = *layout_;
  auto buf = make_report(l, K::output, constant_force_id_);
  const std::uint32_t c = P(set_constant_force_report);
  put_var(buf, l, K::output, constant_force_id_, P(effect_block_index), c, block_index);
  const HidField& m = need_var(l, K::output, P(magnitude), c, nullptr, "Magnitude");
  const double v = std::clamp(std::isfinite(fraction) ? fraction : 0.0, -1.0, 1.0);
  write_field(buf, m, std::llround(v * m.logical_max));
  return buf;
}

std::vector<std::uint8_t> PidReports::effect_operation(std::uint8_t block_index, Usage op, int loop_count) const {
  using K = HidReportKind;
  const auto& l = *layout_;
  auto buf = make_report(l, K::output, operation_id_);
  const std::uint32_t c = P(effect_operation_report);
  put_var(buf, l, K::output, operation_id_, P(effect_block_index), c, block_index);
  put_selector(buf, l, K::output, operation_id_, P(op), c, "the effect operation");
  put_var(buf, l, K::output, operation_id_, P(pid::loop_count), c, loop_count);
  return buf;
}

std::vector<std::uint8_t> PidReports::device_gain(double g) const {
  using K = HidReportKind;
  const auto& l = *layout_;
  auto buf = make_report(l, K::output, gain_id_);
  const HidField& f = need_var(l, K::output, P(pid::device_gain), P(device_gain_report), nullptr, "Device Gain");
  write_field(buf, f, scaled(&f, g));
  return buf;
}

std::vector<std::uint8_t> PidReports::device_control(Usage command) const {
  auto buf = make_report(*layout_, HidReportKind::output, control_id_);
  put_selector(buf, *layout_, HidReportKind::output, control_id_, P(command), P(pid::device_control), "the device control command");
  return buf;
}

std::vector<std::uint8_t> PidReports::create_new_effect() const {
  using K = HidReportKind;
  auto buf = make_report(*layout_, K::feature, create_id_);
  put_selector(buf, *layout_, K::feature, create_id_, P(et_constant_force), P(create_new_effect_report), "Constant Force");
  put_var(buf, *layout_, K::feature, create_id_, hid_usage(usage_page_generic_desktop, byte_count), P(create_new_effect_report), 0);
  return buf;
}

std::uint32_t PidReports::block_load_bytes() const { return layout_->report_bytes(HidReportKind::feature, block_load_id_); }

BlockLoad PidReports::parse_block_load(std::span<const std::uint8_t> report) const {
  using K = HidReportKind;
  const auto& l = *layout_;
  const std::uint32_t need = block_load_bytes();
  if (report.size() < need || (block_load_id_ && report[0] != block_load_id_))
    throw Error(StatusCode::io_error, "HID PID: Block Load report of " + std::to_string(report.size()) +
                                          " bytes, expected " + std::to_string(need) + " with ID " + std::to_string(block_load_id_));
  const std::uint32_t c = P(block_load_report);
  BlockLoad b;
  b.block_index = std::uint8_t(read_field(report, need_var(l, K::feature, P(effect_block_index), c, nullptr, "Effect Block Index")));
  if (const HidField* s = l.find_array(K::feature, P(block_load_success), c)) {
    const std::int64_t i = std::int64_t(read_field(report, *s)) - s->logical_min;
    if (i >= 0 && i < std::int64_t(s->usages.size())) b.status = std::uint16_t(s->usages[std::size_t(i)] & 0xFFFF);
  }
  if (const HidField* r = l.find_variable(K::feature, P(ram_pool_available), c)) b.ram_pool_available = read_field(report, *r);
  return b;
}

}  // namespace tessera::haptics::pid
