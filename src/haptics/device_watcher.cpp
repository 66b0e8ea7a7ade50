#include "tessera/haptics/device_watcher.hpp"

#include <algorithm>

namespace tessera::haptics {

DeviceChanges diff_devices(const std::vector<HidDeviceInfo>& before, const std::vector<HidDeviceInfo>& after) {
  auto has = [](const std::vector<HidDeviceInfo>& list, const std::string& path) {
    return std::any_of(list.begin(), list.end(), [&](const HidDeviceInfo& d) { return d.path == path; });
  };
  DeviceChanges c;
  for (const auto& d : after)
    if (!has(before, d.path)) c.added.push_back(d);
  for (const auto& d : before)
    if (!has(after, d.path)) c.removed.push_back(d);
  return c;
}

DeviceWatcher::DeviceWatcher(Enumerator enumerate) : enumerate_(std::move(enumerate)) {}

DeviceChanges DeviceWatcher::poll() {
  std::vector<HidDeviceInfo> now = enumerate_ ? enumerate_() : std::vector<HidDeviceInfo>{};
  DeviceChanges c = diff_devices(devices_, now);
  devices_ = std::move(now);
  return c;
}

}  // namespace tessera::haptics
