// hid_enumerate -> plain structs (one of the two files that call hidapi).
#include <hidapi/hidapi.h>

#include "hid_text.hpp"
#include "tessera/haptics/hid_enumerate.hpp"

namespace tessera::haptics {
std::vector<HidDeviceInfo> enumerate_hid_devices() {
  std::vector<HidDeviceInfo> out;
  if (hid_init() != 0) return out;
  hid_device_info* list = hid_enumerate(0, 0);
  for (const hid_device_info* d = list; d; d = d->next) {
    HidDeviceInfo i;
    i.path = d->path ? d->path : "";
    i.vendor_id = d->vendor_id;
    i.product_id = d->product_id;
    i.usage_page = d->usage_page;
    i.usage = d->usage;
    i.interface_number = d->interface_number;
    i.manufacturer = narrow(d->manufacturer_string);
    i.product = narrow(d->product_string);
    i.serial = narrow(d->serial_number);
    i.family = classify(i.vendor_id, i.product_id, i.usage_page, i.usage);
    out.push_back(std::move(i));
  }
  hid_free_enumeration(list);
  return out;
}

}  // namespace tessera::haptics
