#pragma once
// One call from an enumerated HID device to its backend: what the app does when the watcher
// reports a device it can drive.
#include <memory>

#include "tessera/haptics/device.hpp"
#include "tessera/haptics/hid_enumerate.hpp"
#include "tessera/haptics/hid_pid_device.hpp"
#include "tessera/haptics/hid_transport.hpp"
#include "tessera/haptics/spacemouse.hpp"

namespace tessera::haptics {

struct HidOpenParams {
  SpaceMouseParams spacemouse;  // for the spacemouse family
  HidPidParams pid;             // for the hid_pid family
};

/// The DeviceInfo a backend starts from: product name, path, serial, IDs, family, default caps.
DeviceInfo device_info(const HidDeviceInfo& d);

/// The backend for d over a given transport (tests, replays). Throws tessera::Error
/// (unsupported) when no backend drives d, and whatever the backend throws while opening.
std::unique_ptr<Device> open_hid_device(const HidDeviceInfo& d, std::unique_ptr<HidTransport> transport,
                                        const HidOpenParams& params = {});
/// The same over hidapi (opens d.path); defined beside HidapiTransport.
std::unique_ptr<Device> open_hid_device(const HidDeviceInfo& d, const HidOpenParams& params = {});

}  // namespace tessera::haptics
