// classify() over the 3Dconnexion table and the PID page, DeviceWatcher's hot-plug diff, and
// open_hid_device picking the backend.
#include <gtest/gtest.h>

#include "tessera/haptics/device_watcher.hpp"
#include "tessera/haptics/hid_enumerate.hpp"
#include "tessera/haptics/hid_open.hpp"
#include "tessera/core/status.hpp"

using namespace tessera::haptics;

TEST(HidClassify, ThreeDconnexionFamiliesAndPid) {
  EXPECT_EQ(classify(0x046d, 0xc626, 0x01, 0x08), DeviceFamily::spacemouse);
  EXPECT_EQ(classify(0x046d, 0xc603, 0, 0), DeviceFamily::spacemouse);
  EXPECT_EQ(classify(0x256f, 0xc652, 0x01, 0x08), DeviceFamily::spacemouse);
  EXPECT_EQ(classify(0x1234, 0x5678, 0x0F, 0x01), DeviceFamily::hid_pid);
  EXPECT_EQ(classify(0x046d, 0xc52b, 0x01, 0x02), std::nullopt);   // a Logitech receiver
  EXPECT_EQ(classify(0x046d, 0xc626, 0x0C, 0x01), std::nullopt);   // its consumer-control collection
  EXPECT_EQ(spacemouse_layout(0x046d, 0xc62b), SpaceMouseLayout::split7);
  EXPECT_EQ(spacemouse_layout(0x256f, 0xc635), SpaceMouseLayout::split7);
  EXPECT_EQ(spacemouse_layout(0x256f, 0xc636), SpaceMouseLayout::split7);
  for (std::uint16_t pid : {0xc62c, 0xc62e, 0xc62f, 0xc631, 0xc632, 0xc633, 0xc652})
    EXPECT_EQ(spacemouse_layout(0x256f, pid), SpaceMouseLayout::combined13) << std::hex << pid;
  EXPECT_EQ(spacemouse_layout(0x046d, 0xc635), std::nullopt) << "c635 is a 256f PID";
  EXPECT_TRUE(default_caps(DeviceFamily::hid_pid).has_force);
  EXPECT_FALSE(default_caps(DeviceFamily::spacemouse).has_force);
}

TEST(DeviceWatcher, ReportsAddedAndRemovedByPath) {
  const HidDeviceInfo a{.path = "/dev/hidraw0", .vendor_id = 0x046d, .product_id = 0xc626};
  const HidDeviceInfo b{.path = "/dev/hidraw1", .vendor_id = 0x1234, .product_id = 0x0001};
  const HidDeviceInfo c{.path = "/dev/hidraw2", .vendor_id = 0x256f, .product_id = 0xc652};
  std::vector<std::vector<HidDeviceInfo>> script{{a, b}, {b, c}, {b, c}, {}};
  std::size_t call = 0;
  DeviceWatcher w([&] { return script[std::min(call++, script.size() - 1)]; });
  DeviceChanges ch = w.poll();
  ASSERT_EQ(ch.added.size(), 2u);
  EXPECT_EQ(ch.added[0].path, "/dev/hidraw0");
  EXPECT_TRUE(ch.removed.empty());
  ch = w.poll();
  ASSERT_EQ(ch.added.size(), 1u);
  EXPECT_EQ(ch.added[0].path, "/dev/hidraw2");
  ASSERT_EQ(ch.removed.size(), 1u);
  EXPECT_EQ(ch.removed[0].path, "/dev/hidraw0");
  EXPECT_TRUE(w.poll().empty());
  ch = w.poll();
  EXPECT_EQ(ch.removed.size(), 2u);
  EXPECT_TRUE(w.devices().empty());
}

TEST(HidOpen, PicksTheBackendByFamily) {
  const HidDeviceInfo nav{.path = "/dev/hidraw3", .vendor_id = 0x046d, .product_id = 0xc626, .usage_page = 1, .usage = 8,
                          .product = "SpaceNavigator", .family = DeviceFamily::spacemouse};
  auto d = open_hid_device(nav, std::make_unique<ReplayTransport>(parse_report_stream("0 01 af 00 00 00 00 00\n")),
                           {.spacemouse = {.control = SpaceMouseControl::position}});
  EXPECT_EQ(d->info().name, "SpaceNavigator");
  EXPECT_EQ(d->info().path, "/dev/hidraw3");
  EXPECT_EQ(d->info().family, DeviceFamily::spacemouse);
  EXPECT_FALSE(d->info().caps.has_force);
  EXPECT_NEAR(d->poll(0.001).position_mm.x, 40.0, 1e-12);  // 175 counts x 80/350 mm

  HidDeviceInfo wireless = nav;
  wireless.vendor_id = 0x256f;
  wireless.product_id = 0xc652;
  d = open_hid_device(wireless, std::make_unique<ReplayTransport>(parse_report_stream("0 01 af 00 00 00 00 00 00 00 00 00 00 00\n")),
                      {.spacemouse = {.control = SpaceMouseControl::position}});
  const DeviceState s = d->poll(0.001);
  EXPECT_TRUE(s.fault.empty()) << "13-byte layout chosen by PID: " << s.fault;
  EXPECT_NEAR(s.position_mm.x, 40.0, 1e-12);

  const HidDeviceInfo mouse{.path = "/dev/hidraw0", .vendor_id = 0x046d, .product_id = 0xc077, .product = "USB Optical Mouse"};
  try {
    open_hid_device(mouse, std::make_unique<ReplayTransport>());
    FAIL() << "a mouse has no backend";
  } catch (const tessera::Error& e) {
    EXPECT_EQ(e.code(), tessera::StatusCode::unsupported);
    EXPECT_NE(std::string(e.what()).find("046d:c077"), std::string::npos) << e.what();
  }
}
