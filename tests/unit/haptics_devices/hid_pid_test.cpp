// PID reports byte-exact on the fixture (expected bytes computed by hand from its layout), and
// HidPidDevice: start sequence, force clamping, bandwidth, release on destruct/fault/unplug.
#include <gtest/gtest.h>

#include <cmath>

#include "pid_fixture.hpp"
#include "tessera/core/status.hpp"
#include "tessera/haptics/hid_pid.hpp"
#include "tessera/haptics/hid_pid_device.hpp"

using namespace tessera;
using namespace tessera::haptics;
using test::Bytes;

namespace {

struct Fixture {
  HidReportLayout layout = parse_hid_descriptor(test::pid_joystick_descriptor());
  pid::PidReports reports = pid::PidReports::locate(layout);
};

// Set Effect, output 1: ID | block | type | duration LE16 | repeat LE16 | sample LE16 | gain | trigger |
// axes X,Y + direction enable (bits 0..2) | direction ordinal 1 | ordinal 2.
const Bytes start_effect{0x01, 0x01, 0x01, 0xFF, 0xFF, 0x00, 0x00, 0x00, 0x00, 0xFF, 0x00, 0x07, 0x00, 0x00};

std::unique_ptr<ReplayTransport> pid_transport(Bytes block_load = {0x06, 0x01, 0x01, 0x00, 0x10}) {
  auto t = std::make_unique<ReplayTransport>(ReportStream{}, test::pid_joystick_descriptor());
  t->set_feature_response(0x06, std::move(block_load));
  return t;
}

/// Lends a test-owned ReplayTransport to a device, so what it sends while dying can be read after.
class Borrowed : public HidTransport {
 public:
  explicit Borrowed(ReplayTransport& t) : t_(t) {}
  int read(std::span<std::uint8_t> b, int ms) override { return t_.read(b, ms); }
  int write(std::span<const std::uint8_t> r) override { return t_.write(r); }
  int send_feature_report(std::span<const std::uint8_t> r) override { return t_.send_feature_report(r); }
  int get_feature_report(std::span<std::uint8_t> b) override { return t_.get_feature_report(b); }
  std::vector<std::uint8_t> report_descriptor() override { return t_.report_descriptor(); }

 private:
  ReplayTransport& t_;
};

}  // namespace

TEST(HidPidReports, SetEffectBytes) {
  Fixture f;
  EXPECT_EQ(f.reports.set_effect({.block_index = 1}), start_effect);
  // 500 ms, gain 0.5 -> 128, 270 deg -> 191.25 -> 191 (0xBF), x only.
  EXPECT_EQ(f.reports.set_effect({.block_index = 2, .duration_ms = 500, .gain = 0.5, .enable_y = false, .direction_deg = 270.0}),
            (Bytes{0x01, 0x02, 0x01, 0xF4, 0x01, 0x00, 0x00, 0x00, 0x00, 0x80, 0x00, 0x05, 0xBF, 0x00}));
  EXPECT_EQ(f.reports.set_effect({.direction_deg = -90.0})[12], 0xBF) << "angles wrap";
}

TEST(HidPidReports, ConstantForceOperationGainControlBytes) {
  Fixture f;
  EXPECT_EQ(f.reports.set_constant_force(1, 0.5), (Bytes{0x05, 0x01, 0x88, 0x13}));   // 5000
  EXPECT_EQ(f.reports.set_constant_force(3, -1.0), (Bytes{0x05, 0x03, 0xF0, 0xD8}));  // -10000
  EXPECT_EQ(f.reports.set_constant_force(1, 7.0), (Bytes{0x05, 0x01, 0x10, 0x27}));   // clamped to 10000
  EXPECT_EQ(f.reports.effect_operation(1, pid::op_effect_start, 1), (Bytes{0x0A, 0x01, 0x01, 0x01}));
  EXPECT_EQ(f.reports.effect_operation(1, pid::op_effect_start_solo, 0), (Bytes{0x0A, 0x01, 0x02, 0x00}));
  EXPECT_EQ(f.reports.effect_operation(2, pid::op_effect_stop, 1), (Bytes{0x0A, 0x02, 0x03, 0x01}));
  EXPECT_EQ(f.reports.device_gain(1.0), (Bytes{0x0D, 0xFF}));
  EXPECT_EQ(f.reports.device_gain(0.5), (Bytes{0x0D, 0x80}));
  EXPECT_EQ(f.reports.device_control(pid::dc_enable_actuators), (Bytes{0x0C, 0x01}));
  EXPECT_EQ(f.reports.device_control(pid::dc_stop_all_effects), (Bytes{0x0C, 0x03}));
  EXPECT_EQ(f.reports.device_control(pid::dc_device_reset), (Bytes{0x0C, 0x04}));
  EXPECT_EQ(f.reports.device_control(pid::dc_device_continue), (Bytes{0x0C, 0x06}));
  EXPECT_EQ(f.reports.create_new_effect(), (Bytes{0x05, 0x01, 0x00, 0x00}));
  const pid::BlockLoad b = f.reports.parse_block_load(Bytes{0x06, 0x02, 0x01, 0x00, 0x10});
  EXPECT_EQ(b.block_index, 2u);
  EXPECT_EQ(b.status, pid::block_load_success);
  EXPECT_EQ(b.ram_pool_available, 4096);
  EXPECT_EQ(f.reports.parse_block_load(Bytes{0x06, 0x00, 0x02, 0x00, 0x00}).status, pid::block_load_full);
  EXPECT_THROW(f.reports.parse_block_load(Bytes{0x06, 0x01}), Error);
}

TEST(HidPidReports, DescriptorWithoutPidIsUnsupported) {
  const Bytes full = test::pid_joystick_descriptor();
  Bytes joystick_only(full.begin(), full.begin() + 47);  // the joystick part, before the PID page
  joystick_only.push_back(0xC0);
  const HidReportLayout l = parse_hid_descriptor(joystick_only);
  EXPECT_EQ(l.report_bytes(HidReportKind::input, 1), 8u);
  try {
    pid::PidReports::locate(l);
    FAIL() << "no PID reports";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), StatusCode::unsupported);
    EXPECT_NE(std::string(e.what()).find("Set Effect Report"), std::string::npos) << e.what();
  }
}

TEST(HidPidDevice, StartSequenceCreatesAndStartsOneConstantForce) {
  auto t = pid_transport();
  ReplayTransport* raw = t.get();
  HidPidDevice d(std::move(t), {.name = "FFB stick", .path = "replay"});
  EXPECT_TRUE(d.info().caps.has_force);
  EXPECT_EQ(d.info().caps.button_count, 8);
  EXPECT_EQ(d.effect_block(), 1u);
  ASSERT_EQ(raw->features_sent().size(), 1u);
  EXPECT_EQ(raw->features_sent()[0], (Bytes{0x05, 0x01, 0x00, 0x00}));
  const std::vector<Bytes> expected{{0x0C, 0x04}, {0x0C, 0x01}, {0x0D, 0xFF}, start_effect,
                                    {0x05, 0x01, 0x00, 0x00}, {0x0A, 0x01, 0x01, 0x01}};
  EXPECT_EQ(raw->written(), expected);
}

TEST(HidPidDevice, RefusedBlockThrows) {
  EXPECT_THROW(HidPidDevice(pid_transport({0x06, 0x00, 0x02, 0x00, 0x00}), {}), Error);
  EXPECT_THROW(HidPidDevice(std::make_unique<ReplayTransport>(), {}), Error) << "no descriptor";
}

TEST(HidPidDevice, ForceIsClampedAndDirectionSentOnlyWhenItTurns) {
  auto t = pid_transport();
  ReplayTransport* raw = t.get();
  {
    HidPidDevice d(std::make_unique<Borrowed>(*t), {}, {.max_force_n = 4.0, .safety_limit_n = 4.0});
    raw->clear_written();
    d.set_force({10.0, 0.0, 3.0});  // 10 N along +x: clamped to 4 N, full magnitude
    EXPECT_DOUBLE_EQ(d.last_force_n().x, 4.0);
    Bytes east = start_effect;
    east[12] = 0xBF;  // pushing +x comes from the west: 270 deg
    ASSERT_EQ(raw->written().size(), 2u);
    EXPECT_EQ(raw->written()[0], east);
    EXPECT_EQ(raw->written()[1], (Bytes{0x05, 0x01, 0x10, 0x27}));
    d.set_force({10.0, 0.05, 0.0});  // same clamped magnitude, 0.3 deg turn: nothing to send
    EXPECT_EQ(raw->written().size(), 2u);
    d.set_force({0.0, 2.0, 0.0});  // 2 N along +y: 0 deg, half magnitude
    ASSERT_EQ(raw->written().size(), 4u);
    EXPECT_EQ(raw->written()[2], start_effect);
    EXPECT_EQ(raw->written()[3], (Bytes{0x05, 0x01, 0x88, 0x13}));
    raw->clear_written();
  }
  // Destruction: zero force, then Stop All Effects.
  const std::vector<Bytes> expected{{0x05, 0x01, 0x00, 0x00}, {0x0C, 0x03}};
  EXPECT_EQ(raw->written(), expected);
}

TEST(HidPidDevice, SafetyLimitAndGainApply) {
  auto t = pid_transport();
  ReplayTransport* raw = t.get();
  HidPidDevice d(std::move(t), {}, {.max_force_n = 4.0, .safety_limit_n = 1.0, .gain = 0.5});
  raw->clear_written();
  d.set_force({0.0, 1.0, 0.0});  // x0.5 = 0.5 N of 4 N: 1250
  EXPECT_EQ(raw->written().back(), (Bytes{0x05, 0x01, 0xE2, 0x04}));
  d.set_force({0.0, 100.0, 0.0});  // limited to 1 N: 2500
  EXPECT_EQ(raw->written().back(), (Bytes{0x05, 0x01, 0xC4, 0x09}));
  d.set_force({0.0, std::nan(""), 0.0});  // not finite: zero
  EXPECT_EQ(raw->written().back(), (Bytes{0x05, 0x01, 0x00, 0x00}));
}

TEST(HidPidDevice, WriteFailureStopsAllEffects) {
  auto t = pid_transport();
  ReplayTransport* raw = t.get();
  HidPidDevice d(std::move(t), {});
  raw->clear_written();
  raw->fail_next_writes(1);
  d.set_force({0.0, 1.0, 0.0});  // its Set Constant Force fails
  const std::vector<Bytes> expected{{0x05, 0x01, 0x00, 0x00}, {0x0C, 0x03}};
  EXPECT_EQ(raw->written(), expected);
  d.set_force({0.0, 1.0, 0.0});  // released: ignored
  EXPECT_EQ(raw->written().size(), 2u);
  EXPECT_NE(d.poll(0.001).fault.find("Set Constant Force failed"), std::string::npos);
}

TEST(HidPidDevice, JoystickInputDecodesThroughTheDescriptor) {
  auto t = pid_transport();
  ReplayTransport* raw = t.get();
  HidPidDevice d(std::move(t), {});
  // X = 32767 (right edge), Y = -32767 (top), Z = 0, buttons 1 and 3.
  raw->push({0, {0x01, 0xFF, 0x7F, 0x01, 0x80, 0x00, 0x00, 0x05}});
  DeviceState s = d.poll(0.01);
  EXPECT_TRUE(s.fault.empty()) << s.fault;
  EXPECT_EQ(s.reports, 1u);
  EXPECT_DOUBLE_EQ(s.position_mm.x, 80.0);  // the caps' workspace, default -80..80 x -60..60 x -60..60
  EXPECT_DOUBLE_EQ(s.position_mm.y, -60.0);
  EXPECT_NEAR(s.position_mm.z, 0.0, 1e-12);
  EXPECT_EQ(s.buttons, 0x5u);
  raw->push({1, {0x01, 0x00}});  // short
  raw->push({2, {0x09, 0x00}});  // unknown
  s = d.poll(0.01);
  EXPECT_EQ(s.fault, "unknown input report ID 9");
  EXPECT_DOUBLE_EQ(s.position_mm.x, 80.0);
  EXPECT_TRUE(s.connected);
}

TEST(HidPidDevice, UnplugDisconnectsAndReleases) {
  auto t = pid_transport();
  ReplayTransport* raw = t.get();
  HidPidDevice d(std::move(t), {});
  d.set_force({0.0, 2.0, 0.0});
  raw->clear_written();
  raw->unplug_now();
  const DeviceState s = d.poll(0.001);
  EXPECT_FALSE(s.connected);
  EXPECT_NE(s.fault.find("unplugged"), std::string::npos) << s.fault;
  EXPECT_DOUBLE_EQ(d.last_force_n().y, 0.0);
  d.set_force({0.0, 2.0, 0.0});
  EXPECT_TRUE(raw->written().empty()) << "nothing is sent to a device that is gone";
}
