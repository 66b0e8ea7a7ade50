// The 3Dconnexion decoder on the shared capture and synthetic 7/13-byte streams, and the
// SpaceMouseDevice's position and rate control numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "pid_fixture.hpp"
#include "test_paths.hpp"
#include "tessera/haptics/spacemouse.hpp"

using namespace tessera;
using namespace tessera::haptics;
using test::Bytes;

namespace {

SpaceMouseReport decode(const Bytes& b, SpaceMouseLayout l = SpaceMouseLayout::split7) { return decode_spacemouse_report(b, l); }

std::unique_ptr<SpaceMouseDevice> device_over(ReportStream s, SpaceMouseParams p, ReplayTransport** raw = nullptr,
                                              SpaceMouseLayout layout = SpaceMouseLayout::split7) {
  auto t = std::make_unique<ReplayTransport>(std::move(s));
  if (raw) *raw = t.get();
  DeviceInfo info{.name = "SpaceNavigator", .path = "replay", .vendor_id = 0x046d, .product_id = 0xc626};
  return std::make_unique<SpaceMouseDevice>(std::move(t), info, layout, p);
}

}  // namespace

TEST(SpaceMouseDecoder, SharedCaptureExactValues) {
  const ReportStream s = load_report_stream(test::shared_data("hid/spacenavigator_reports.txt"));
  ASSERT_EQ(s.reports.size(), 6u);
  const auto r0 = decode(s.reports[0].bytes);
  ASSERT_TRUE(r0.ok()) << r0.fault;
  EXPECT_TRUE(r0.has_translation);
  EXPECT_FALSE(r0.has_rotation);
  EXPECT_EQ(r0.translation, glm::ivec3(0, 0, 0));
  // 02 | 00 00 | e2 ff | 00 00: rotation x = 0, y = 0xffe2 = -30, z = 0.
  const auto r1 = decode(s.reports[1].bytes);
  ASSERT_TRUE(r1.ok());
  EXPECT_TRUE(r1.has_rotation);
  EXPECT_EQ(r1.rotation, glm::ivec3(0, -30, 0));
  const auto r2 = decode(s.reports[2].bytes);  // 03 01 00: button 0
  ASSERT_TRUE(r2.has_buttons);
  EXPECT_EQ(r2.buttons, 1u);
  // 01 | 5e 01 | a2 fe | 10 00: 0x015e = 350, 0xfea2 = -350, 0x0010 = 16.
  EXPECT_EQ(decode(s.reports[3].bytes).translation, glm::ivec3(350, -350, 16));
  EXPECT_EQ(decode(s.reports[4].bytes).rotation, glm::ivec3(0, 0, 0));
  EXPECT_EQ(decode(s.reports[5].bytes).buttons, 0u);
}

TEST(SpaceMouseDecoder, ThirteenByteReportCarriesBoth) {
  const auto r = decode({0x01, 0x10, 0x00, 0xf6, 0xff, 0x00, 0x01, 0x01, 0x00, 0x02, 0x00, 0xfd, 0xff},
                        SpaceMouseLayout::combined13);
  ASSERT_TRUE(r.ok()) << r.fault;
  EXPECT_TRUE(r.has_translation && r.has_rotation);
  EXPECT_EQ(r.translation, glm::ivec3(16, -10, 256));
  EXPECT_EQ(r.rotation, glm::ivec3(1, 2, -3));
  const auto b = decode({0x03, 0x03, 0x00}, SpaceMouseLayout::combined13);
  EXPECT_EQ(b.buttons, 3u);
  const auto b4 = decode({0x03, 0x01, 0x02, 0x04, 0x80, 0xff});  // only 32 buttons are kept
  EXPECT_EQ(b4.buttons, 0x80040201u);
}

TEST(SpaceMouseDecoder, WrongLengthOrIdIsAFault) {
  EXPECT_EQ(decode({0x01, 0x00, 0x00}).fault, "report 1: 3 bytes, expected 7 (ID, translation x y z)");
  EXPECT_EQ(decode({0x02, 0, 0, 0, 0, 0, 0, 0}).fault, "report 2: 8 bytes, expected 7 (ID, rotation x y z)");
  EXPECT_EQ(decode({0x05, 0x00}).fault, "unknown report ID 5 (2 bytes), expected 1, 2 or 3");
  EXPECT_EQ(decode({0x03}).fault, "report 3: 1 bytes, expected 2 to 13 (ID, button bitmask)");
  EXPECT_EQ(decode({}).fault, "empty report");
  EXPECT_EQ(decode({0x01, 0, 0, 0, 0, 0, 0}, SpaceMouseLayout::combined13).fault,
            "report 1: 7 bytes, expected 13 (ID, translation, rotation)");
  EXPECT_EQ(decode({0x02, 0, 0, 0, 0, 0, 0}, SpaceMouseLayout::combined13).fault,
            "unknown report ID 2 (7 bytes), expected 1 or 3");
}

TEST(SpaceMouseDevice, PositionControlScalesAndClampsToTheWorkspace) {
  auto d = device_over(load_report_stream(test::shared_data("hid/spacenavigator_reports.txt")),
                       {.control = SpaceMouseControl::position});
  EXPECT_FALSE(d->info().caps.has_force);
  EXPECT_TRUE(d->info().caps.has_orientation);
  const DeviceState s = d->poll(0.001);
  EXPECT_TRUE(s.connected);
  EXPECT_TRUE(s.fault.empty()) << s.fault;
  EXPECT_EQ(s.reports, 6u);
  // (350, -350, 16) counts x 80/350 mm: x = 80 (the box edge), y = -80 clamped to -60, z = 3.657 mm.
  EXPECT_DOUBLE_EQ(s.position_mm.x, 80.0);
  EXPECT_DOUBLE_EQ(s.position_mm.y, -60.0);
  EXPECT_NEAR(s.position_mm.z, 16.0 * 80.0 / 350.0, 1e-12);
  EXPECT_NEAR(s.velocity_mm_s.x, 80.0 / 0.001, 1e-6);
  EXPECT_EQ(s.buttons, 0u);  // pressed then released within the stream
  EXPECT_DOUBLE_EQ(s.orientation.w, 1.0);  // the last rotation report is zero
}

TEST(SpaceMouseDevice, RateControlIntegratesAndStopsAtTheWall) {
  ReplayTransport* t = nullptr;
  auto d = device_over(parse_report_stream("0 01 5e 01 a2 fe 10 00\n"), {.control = SpaceMouseControl::rate}, &t);
  // v = (350, -350, 16) x 200/350 mm/s = (200, -200, 9.142857) mm/s.
  DeviceState s = d->poll(0.1);
  EXPECT_NEAR(s.position_mm.x, 20.0, 1e-12);
  EXPECT_NEAR(s.position_mm.y, -20.0, 1e-12);
  EXPECT_NEAR(s.position_mm.z, 16.0 * 200.0 / 350.0 * 0.1, 1e-12);
  EXPECT_NEAR(s.velocity_mm_s.x, 200.0, 1e-9);
  s = d->poll(0.1);  // deflection held: no new report
  EXPECT_NEAR(s.position_mm.x, 40.0, 1e-12);
  EXPECT_NEAR(s.position_mm.y, -40.0, 1e-12);
  s = d->poll(0.1);
  s = d->poll(0.1);  // y reaches -60 at 0.3 s, x reaches 80 at 0.4 s
  EXPECT_NEAR(s.position_mm.x, 80.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.position_mm.y, -60.0);
  EXPECT_NEAR(s.velocity_mm_s.y, 0.0, 1e-12) << "no velocity into the wall";
  s = d->poll(0.1);
  EXPECT_DOUBLE_EQ(s.position_mm.x, 80.0);
  EXPECT_NEAR(s.velocity_mm_s.x, 0.0, 1e-12);
  EXPECT_NEAR(s.velocity_mm_s.z, 16.0 * 200.0 / 350.0, 1e-9);
}

TEST(SpaceMouseDevice, RateControlTurnsTheOrientation) {
  auto d = device_over(parse_report_stream("0 02 00 00 e2 ff 00 00\n"), {.control = SpaceMouseControl::rate});
  // omega = -30 x 3/350 rad/s about y; after 1 s the angle is 0.257143 rad about -y.
  const DeviceState s = d->poll(1.0);
  const double angle = 30.0 * 3.0 / 350.0;
  EXPECT_NEAR(s.orientation.w, std::cos(angle / 2), 1e-12);
  EXPECT_NEAR(s.orientation.y, -std::sin(angle / 2), 1e-12);
  EXPECT_NEAR(s.orientation.x, 0.0, 1e-12);
  EXPECT_NEAR(s.orientation.z, 0.0, 1e-12);
}

TEST(SpaceMouseDevice, DeadbandZeroesSmallDeflection) {
  auto d = device_over(parse_report_stream("0 01 05 00 fb ff 40 00\n"),
                       {.control = SpaceMouseControl::position, .deadband_counts = 5});
  const DeviceState s = d->poll(0.01);
  EXPECT_DOUBLE_EQ(s.position_mm.x, 0.0);
  EXPECT_DOUBLE_EQ(s.position_mm.y, 0.0);
  EXPECT_NEAR(s.position_mm.z, 64.0 * 80.0 / 350.0, 1e-12);
}

TEST(SpaceMouseDevice, BadReportKeepsTheLastGoodStateAndFaultsThatPoll) {
  ReplayTransport* t = nullptr;
  auto d = device_over(parse_report_stream("0 01 5e 01 00 00 00 00\n"), {.control = SpaceMouseControl::position}, &t);
  DeviceState s = d->poll(0.001);
  EXPECT_DOUBLE_EQ(s.position_mm.x, 80.0);
  t->push({1000, {0x01, 0x00, 0x00}});  // truncated
  t->push({2000, {0x07, 0x00}});        // unknown ID
  s = d->poll(0.001);
  EXPECT_TRUE(s.connected);
  EXPECT_EQ(s.fault, "unknown report ID 7 (2 bytes), expected 1, 2 or 3");
  EXPECT_DOUBLE_EQ(s.position_mm.x, 80.0);
  EXPECT_EQ(s.reports, 1u);
  s = d->poll(0.001);
  EXPECT_TRUE(s.fault.empty()) << "a fault is the poll's, not sticky";
}

TEST(SpaceMouseDevice, UnplugMidStreamDisconnects) {
  ReplayTransport* t = nullptr;
  auto d = device_over(load_report_stream(test::shared_data("hid/spacenavigator_reports.txt")),
                       {.control = SpaceMouseControl::position}, &t);
  t->unplug_after(3);
  DeviceState s = d->poll(0.001);
  EXPECT_FALSE(s.connected);
  EXPECT_NE(s.fault.find("unplugged"), std::string::npos) << s.fault;
  EXPECT_EQ(s.reports, 3u);
  EXPECT_EQ(s.buttons, 1u);  // the button report before the unplug
  s = d->poll(0.001);
  EXPECT_FALSE(s.connected);
  EXPECT_EQ(t->reports_read(), 3u) << "no reads after the device is gone";
}

TEST(SpaceMouseDevice, LedIsOutputReportFour) {
  ReplayTransport* t = nullptr;
  auto d = device_over({}, {}, &t);
  d->set_led(true);
  d->set_led(false);
  d->set_force({5, 0, 0});  // input only: ignored
  ASSERT_EQ(t->written().size(), 2u);
  EXPECT_EQ(t->written()[0], (Bytes{0x04, 0x01}));
  EXPECT_EQ(t->written()[1], (Bytes{0x04, 0x00}));
}

TEST(SpaceMouseDevice, ThirteenByteStream) {
  auto d = device_over(parse_report_stream("0 01 af 00 51 ff 00 00 00 00 00 00 00 00\n"), {.control = SpaceMouseControl::position},
                       nullptr, SpaceMouseLayout::combined13);
  const DeviceState s = d->poll(0.001);
  EXPECT_TRUE(s.fault.empty()) << s.fault;
  // 0x00af = 175 -> 40 mm, 0xff51 = -175 -> -40 mm.
  EXPECT_NEAR(s.position_mm.x, 40.0, 1e-12);
  EXPECT_NEAR(s.position_mm.y, -40.0, 1e-12);
}
