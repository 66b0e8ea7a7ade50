#include <algorithm>

#include "tessera/haptics/hid_transport.hpp"

namespace tessera::haptics {

ReplayTransport::ReplayTransport(ReportStream stream, std::vector<std::uint8_t> descriptor)
    : stream_(std::move(stream)), descriptor_(std::move(descriptor)) {}

int ReplayTransport::read(std::span<std::uint8_t> buf, int) {
  if (next_ >= unplug_after_) {
    last_error_ = "device unplugged (replay)";
    return -1;
  }
  if (next_ >= stream_.reports.size()) return 0;
  const auto& bytes = stream_.reports[next_++].bytes;
  // Like hidraw: a report longer than the buffer is cut to it.
  const std::size_t n = std::min(bytes.size(), buf.size());
  std::copy_n(bytes.begin(), n, buf.begin());
  return int(n);
}

bool ReplayTransport::write_fails() {
  if (fail_next_ > 0) return --fail_next_, true;
  return fail_writes_ || next_ >= unplug_after_;
}

int ReplayTransport::write(std::span<const std::uint8_t> report) {
  if (write_fails()) {
    last_error_ = "write failed (replay)";
    return -1;
  }
  written_.emplace_back(report.begin(), report.end());
  return int(report.size());
}

int ReplayTransport::send_feature_report(std::span<const std::uint8_t> report) {
  if (write_fails()) {
    last_error_ = "feature report failed (replay)";
    return -1;
  }
  features_sent_.emplace_back(report.begin(), report.end());
  return int(report.size());
}

int ReplayTransport::get_feature_report(std::span<std::uint8_t> buf) {
  if (buf.empty()) return -1;
  auto it = features_.find(buf[0]);
  if (it == features_.end() || next_ >= unplug_after_) {
    last_error_ = "no feature report " + std::to_string(buf[0]) + " (replay)";
    return -1;
  }
  const std::size_t n = std::min(it->second.size(), buf.size());
  std::copy_n(it->second.begin(), n, buf.begin());
  return int(n);
}

}  // namespace tessera::haptics
