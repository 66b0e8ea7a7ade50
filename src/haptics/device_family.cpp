// Which backend drives which device (the VID:PID table of ../shared/data/README.md).
#include <algorithm>
#include <array>

#include "tessera/haptics/hid_enumerate.hpp"

namespace tessera::haptics {
namespace {

struct VidPid {
  std::uint16_t vid, pid;
};

constexpr std::array<VidPid, 13> split7_devices{{{0x046d, 0xc603}, {0x046d, 0xc605}, {0x046d, 0xc606},
                                                 {0x046d, 0xc621}, {0x046d, 0xc623}, {0x046d, 0xc625},
                                                 {0x046d, 0xc626}, {0x046d, 0xc627}, {0x046d, 0xc628},
                                                 {0x046d, 0xc629}, {0x046d, 0xc62b}, {0x256f, 0xc635},
                                                 {0x256f, 0xc636}}};
constexpr std::array<VidPid, 7> combined13_devices{{{0x256f, 0xc62c}, {0x256f, 0xc62e}, {0x256f, 0xc62f},
                                                    {0x256f, 0xc631}, {0x256f, 0xc632}, {0x256f, 0xc633},
                                                    {0x256f, 0xc652}}};

template <std::size_t N>
bool listed(const std::array<VidPid, N>& table, std::uint16_t vid, std::uint16_t pid) {
  return std::any_of(table.begin(), table.end(), [&](const VidPid& v) { return v.vid == vid && v.pid == pid; });
}

}  // namespace

std::optional<SpaceMouseLayout> spacemouse_layout(std::uint16_t vendor_id, std::uint16_t product_id) {
  if (listed(split7_devices, vendor_id, product_id)) return SpaceMouseLayout::split7;
  if (listed(combined13_devices, vendor_id, product_id)) return SpaceMouseLayout::combined13;
  return std::nullopt;
}

std::optional<DeviceFamily> classify(std::uint16_t vendor_id, std::uint16_t product_id, std::uint16_t usage_page,
                                     std::uint16_t usage) {
  if (usage_page == usage_page_pid) return DeviceFamily::hid_pid;
  // Receivers expose extra collections (keyboard, vendor pages); the 6-DOF one is generic desktop.
  if (spacemouse_layout(vendor_id, product_id) && (usage_page == 0 || usage_page == usage_page_generic_desktop))
    return DeviceFamily::spacemouse;
  return std::nullopt;
}

DeviceCaps default_caps(DeviceFamily family) {
  DeviceCaps c;
  switch (family) {
    case DeviceFamily::spacemouse:
      c.has_orientation = true;
      c.has_led = true;
      c.button_count = 2;
      break;
    case DeviceFamily::hid_pid:
      c.has_force = true;
      c.button_count = 8;
      c.workspace_min_mm = {-50.0, -50.0, -50.0};
      c.workspace_max_mm = {50.0, 50.0, 50.0};
      c.max_force_n = 4.0;
      c.max_stiffness_n_per_mm = 0.2;
      break;
    case DeviceFamily::virtual_device:
    case DeviceFamily::native: break;
  }
  return c;
}

}  // namespace tessera::haptics
