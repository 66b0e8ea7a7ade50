// The only file besides hid_enumerate.cpp that calls hidapi (the fuzz build leaves both out).
#include <hidapi/hidapi.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "tessera/core/status.hpp"
#include "hid_text.hpp"
#include "tessera/haptics/hid_open.hpp"
#include "tessera/haptics/hid_transport.hpp"

namespace tessera::haptics {

struct HidapiTransport::Handle {
  hid_device* dev = nullptr;
};

HidapiTransport::HidapiTransport(const std::string& path) : handle_(std::make_unique<Handle>()), path_(path) {
  if (hid_init() != 0) throw Error(StatusCode::io_error, "hidapi failed to initialise");
  handle_->dev = hid_open_path(path.c_str());
  if (!handle_->dev)
    throw Error(StatusCode::io_error, "cannot open HID device \"" + path + "\" (permissions? see docs/haptics.md)");
  hid_set_nonblocking(handle_->dev, 1);
}

HidapiTransport::~HidapiTransport() {
  if (handle_ && handle_->dev) hid_close(handle_->dev);
}

int HidapiTransport::read(std::span<std::uint8_t> buf, int timeout_ms) {
  return timeout_ms <= 0 ? hid_read(handle_->dev, buf.data(), buf.size())
                         : hid_read_timeout(handle_->dev, buf.data(), buf.size(), timeout_ms);
}

int HidapiTransport::write(std::span<const std::uint8_t> report) {
  return hid_write(handle_->dev, report.data(), report.size());
}

int HidapiTransport::send_feature_report(std::span<const std::uint8_t> report) {
  return hid_send_feature_report(handle_->dev, report.data(), report.size());
}

int HidapiTransport::get_feature_report(std::span<std::uint8_t> buf) {
  return hid_get_feature_report(handle_->dev, buf.data(), buf.size());
}

std::vector<std::uint8_t> HidapiTransport::report_descriptor() {
  // hidapi 0.13 (Debian 12) has no hid_get_report_descriptor; hidraw exposes it in sysfs.
  const auto name = std::filesystem::path(path_).filename().string();
  std::ifstream in("/sys/class/hidraw/" + name + "/device/report_descriptor", std::ios::binary);
  if (!in) return {};
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string HidapiTransport::last_error() const { return narrow(hid_error(handle_->dev)); }

std::unique_ptr<Device> open_hid_device(const HidDeviceInfo& d, const HidOpenParams& params) {
  return open_hid_device(d, std::make_unique<HidapiTransport>(d.path), params);
}

}  // namespace tessera::haptics
