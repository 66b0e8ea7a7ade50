// libFuzzer target: the haptics byte parsers. Every input is read as a report stream (text), a HID
// report descriptor and a SpaceMouse report of both layouts. A descriptor that parses must lay
// every field inside its report; when it holds PID reports, all of them must pack.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <string_view>

#include "tessera/core/status.hpp"
#include "tessera/haptics/hid_descriptor.hpp"
#include "tessera/haptics/hid_pid.hpp"
#include "tessera/haptics/hid_pid_device.hpp"
#include "tessera/haptics/report_stream.hpp"
#include "tessera/haptics/spacemouse.hpp"

namespace {

using namespace tessera;
using namespace tessera::haptics;

void check_layout(const HidReportLayout& l) {
  for (const auto& f : l.fields) {
    const std::uint32_t bytes = l.report_bytes(f.kind, f.report_id);
    if (std::uint64_t(f.bit_offset) + std::uint64_t(f.bit_size) * f.count > std::uint64_t(bytes) * 8) __builtin_trap();
    if (f.is_constant || f.bit_size > 32) continue;
    std::vector<std::uint8_t> buf = make_report(l, f.kind, f.report_id);
    // Where the logical range fits the bits, what is written reads back.
    const std::int64_t span = f.bit_size == 0 ? 0 : (std::int64_t(1) << (f.bit_size - (f.is_signed() ? 1 : 0)));
    const bool fits = f.bit_size > 0 && f.bit_size < 32 && f.logical_max < span && f.logical_min >= (f.is_signed() ? -span : 0);
    for (std::uint32_t i = 0; i < f.count && i < 64; ++i) {
      write_field(buf, f, f.logical_max, i);
      if (fits && read_field(buf, f, i) != f.logical_max) __builtin_trap();
      write_field(buf, f, f.logical_min, i);
      if (fits && read_field(buf, f, i) != f.logical_min) __builtin_trap();
    }
  }
  try {
    const pid::PidReports r = pid::PidReports::locate(l);
    r.set_effect({.direction_deg = 123.0});
    r.set_constant_force(1, -0.5);
    r.effect_operation(1, pid::op_effect_stop, 3);
    r.device_gain(0.7);
    r.device_control(pid::dc_stop_all_effects);
    r.create_new_effect();
    std::vector<std::uint8_t> load(r.block_load_bytes(), 0);
    if (!load.empty()) load[0] = r.block_load_report_id();
    r.parse_block_load(load);
  } catch (const Error&) {
  }
}

/// A PID descriptor drives a whole HidPidDevice: the device accepts the block, then gets the
/// input bytes as a report and two forces; nothing may throw out of poll or set_force.
void drive_pid_device(std::span<const std::uint8_t> descriptor, const HidReportLayout& l, std::span<const std::uint8_t> input) {
  std::vector<std::uint8_t> load;
  try {
    const pid::PidReports r = pid::PidReports::locate(l);
    load = make_report(l, HidReportKind::feature, r.block_load_report_id());
    const HidField* index = l.find_variable(HidReportKind::feature, hid_usage(0x0F, pid::effect_block_index), hid_usage(0x0F, pid::block_load_report));
    write_field(load, *index, 1);
    if (const HidField* st = l.find_array(HidReportKind::feature, hid_usage(0x0F, pid::block_load_success), hid_usage(0x0F, pid::block_load_report))) {
      const auto& u = st->usages;
      write_field(load, *st, st->logical_min + (std::find(u.begin(), u.end(), hid_usage(0x0F, pid::block_load_success)) - u.begin()));
    }
  } catch (const Error&) {
    return;
  }
  auto t = std::make_unique<ReplayTransport>(ReportStream{{{0, {input.begin(), input.end()}}}},
                                             std::vector<std::uint8_t>(descriptor.begin(), descriptor.end()));
  t->set_feature_response(load.empty() ? 0 : load[0], load);
  try {
    HidPidDevice d(std::move(t), {});
    d.poll(0.001);
    d.set_force({1.0, 2.0, 0.0});
    d.set_force({-30.0, 0.5, 9.0});
    d.poll(0.001);
  } catch (const Error&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  try {
    parse_report_stream(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.txt");
  } catch (const ParseError&) {
  }
  try {
    const HidReportLayout l = parse_hid_descriptor(bytes);
    check_layout(l);
    drive_pid_device(bytes, l, bytes);
  } catch (const ParseError&) {
  }
  for (auto layout : {SpaceMouseLayout::split7, SpaceMouseLayout::combined13}) {
    const SpaceMouseReport r = decode_spacemouse_report(bytes, layout);
    if (r.ok() == !r.fault.empty()) __builtin_trap();
  }
  return 0;
}
