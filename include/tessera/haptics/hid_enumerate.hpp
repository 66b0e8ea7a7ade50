#pragma once
// What hidapi sees on the machine, as plain structs, and which backend drives each device.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tessera/haptics/device.hpp"

namespace tessera::haptics {

inline constexpr std::uint16_t usage_page_generic_desktop = 0x01;
inline constexpr std::uint16_t usage_page_button = 0x09;
inline constexpr std::uint16_t usage_page_ordinal = 0x0A;
inline constexpr std::uint16_t usage_page_pid = 0x0F;

struct HidDeviceInfo {
  std::string path;  // hidapi path (/dev/hidrawN)
  std::uint16_t vendor_id = 0, product_id = 0;
  std::uint16_t usage_page = 0, usage = 0;  // top-level collection (0 when the backend cannot tell)
  int interface_number = -1;
  std::string manufacturer, product, serial;
  std::optional<DeviceFamily> family;  // empty: no backend here drives it
};

/// 3Dconnexion report layouts: ID 1 translation + ID 2 rotation (7 bytes each), or one 13-byte
/// ID 1 report with both.
enum class SpaceMouseLayout : std::uint8_t { split7, combined13 };

/// The layout of a 3Dconnexion VID:PID, empty for other devices (docs/haptics.md lists them).
std::optional<SpaceMouseLayout> spacemouse_layout(std::uint16_t vendor_id, std::uint16_t product_id);
/// The backend for a device: spacemouse by VID:PID, hid_pid by usage page 0x0F, else empty.
std::optional<DeviceFamily> classify(std::uint16_t vendor_id, std::uint16_t product_id, std::uint16_t usage_page,
                                     std::uint16_t usage);
/// What a family can do before the device is opened (the backend may refine it).
DeviceCaps default_caps(DeviceFamily family);

/// hid_enumerate over all devices; an empty list when there are none or hidapi cannot start.
std::vector<HidDeviceInfo> enumerate_hid_devices();

}  // namespace tessera::haptics
