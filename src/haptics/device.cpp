#include "tessera/haptics/device.hpp"

namespace tessera::haptics {

const char* to_string(DeviceFamily family) {
  switch (family) {
    case DeviceFamily::virtual_device: return "virtual";
    case DeviceFamily::spacemouse: return "spacemouse";
    case DeviceFamily::hid_pid: return "hid_pid";
    case DeviceFamily::native: return "native";
  }
  return "?";
}

}  // namespace tessera::haptics
