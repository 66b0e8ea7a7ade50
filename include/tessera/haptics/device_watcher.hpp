#pragma once
// Hot-plug by diff: hidapi has no notifications, so the app re-enumerates about once a second
// and reacts to what appeared or vanished (keyed by path, which hidraw renews on replug).
#include <functional>
#include <vector>

#include "tessera/haptics/hid_enumerate.hpp"

namespace tessera::haptics {

struct DeviceChanges {
  std::vector<HidDeviceInfo> added, removed;
  bool empty() const { return added.empty() && removed.empty(); }
};

/// What changed from `before` to `after` (by path); order follows the lists.
DeviceChanges diff_devices(const std::vector<HidDeviceInfo>& before, const std::vector<HidDeviceInfo>& after);

class DeviceWatcher {
 public:
  using Enumerator = std::function<std::vector<HidDeviceInfo>()>;
  /// The enumerator is injectable for tests; by default hidapi's. Nothing is enumerated yet, so
  /// the first poll() reports every present device as added.
  explicit DeviceWatcher(Enumerator enumerate = enumerate_hid_devices);
  DeviceChanges poll();
  const std::vector<HidDeviceInfo>& devices() const { return devices_; }

 private:
  Enumerator enumerate_;
  std::vector<HidDeviceInfo> devices_;
};

}  // namespace tessera::haptics
