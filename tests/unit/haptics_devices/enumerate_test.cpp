// classify() over the 3Dconnexion table and the PID page, and DeviceWatcher's hot-plug diff.
#include <gtest/gtest.h>

#include "tessera/haptics/device_watcher.hpp"
#include "tessera/haptics/hid_enumerate.hpp"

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
