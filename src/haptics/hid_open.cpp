#include "tessera/haptics/hid_open.hpp"

#include <cstdio>

#include "tessera/core/status.hpp"

namespace tessera::haptics {

DeviceInfo device_info(const HidDeviceInfo& d) {
  DeviceInfo i;
  i.name = !d.product.empty() ? d.product : d.family ? to_string(*d.family) : "HID device";
  i.path = d.path;
  i.serial = d.serial;
  i.vendor_id = d.vendor_id;
  i.product_id = d.product_id;
  if (d.family) {
    i.family = *d.family;
    i.caps = default_caps(*d.family);
  }
  return i;
}

std::unique_ptr<Device> open_hid_device(const HidDeviceInfo& d, std::unique_ptr<HidTransport> transport,
                                        const HidOpenParams& params) {
  const DeviceInfo info = device_info(d);
  if (d.family == DeviceFamily::spacemouse) {
    const auto layout = spacemouse_layout(d.vendor_id, d.product_id).value_or(SpaceMouseLayout::split7);
    return std::make_unique<SpaceMouseDevice>(std::move(transport), info, layout, params.spacemouse);
  }
  if (d.family == DeviceFamily::hid_pid) return std::make_unique<HidPidDevice>(std::move(transport), info, params.pid);
  char ids[16];
  std::snprintf(ids, sizeof ids, "%04x:%04x", d.vendor_id, d.product_id);
  throw Error(StatusCode::unsupported, std::string("no haptics backend drives HID device ") + ids + " \"" + d.product +
                                           "\" (neither a 3Dconnexion device nor HID PID)");
}

}  // namespace tessera::haptics
