#pragma once
// The seam between a device backend and the USB HID stack: backends speak HidTransport, so every
// byte they consume or send can come from a recording (ReplayTransport) in tests and the fuzzer.
// Buffers are as hidapi uses them: report ID first (0 when the device has no report IDs).
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "tessera/haptics/report_stream.hpp"

namespace tessera::haptics {

class HidTransport {
 public:
  virtual ~HidTransport() = default;
  /// One input report into buf, waiting at most timeout_ms (0: do not wait). Returns the bytes
  /// read, 0 when nothing is pending, < 0 on an error (the device is gone).
  virtual int read(std::span<std::uint8_t> buf, int timeout_ms) = 0;
  /// Sends an output report (report[0] = report ID). Returns bytes written, < 0 on error.
  virtual int write(std::span<const std::uint8_t> report) = 0;
  virtual int send_feature_report(std::span<const std::uint8_t> report) = 0;
  /// buf[0] names the report ID on entry; returns bytes read (ID included), < 0 on error.
  virtual int get_feature_report(std::span<std::uint8_t> buf) = 0;
  /// The raw HID report descriptor, empty when the platform cannot tell.
  virtual std::vector<std::uint8_t> report_descriptor() { return {}; }
  /// Why the last call failed (hidapi's text), for fault messages.
  virtual std::string last_error() const { return {}; }
};

/// A real device through hidapi (hidraw backend); reads never block longer than asked.
class HidapiTransport : public HidTransport {
 public:
  /// Opens the hidapi path; throws tessera::Error (io_error) naming it when it cannot.
  explicit HidapiTransport(const std::string& path);
  ~HidapiTransport() override;
  HidapiTransport(const HidapiTransport&) = delete;
  HidapiTransport& operator=(const HidapiTransport&) = delete;

  int read(std::span<std::uint8_t> buf, int timeout_ms) override;
  int write(std::span<const std::uint8_t> report) override;
  int send_feature_report(std::span<const std::uint8_t> report) override;
  int get_feature_report(std::span<std::uint8_t> buf) override;
  std::vector<std::uint8_t> report_descriptor() override;  // from sysfs (hidapi 0.13 has no call)
  std::string last_error() const override;

 private:
  struct Handle;  // hidapi's hid_device, kept out of the public header
  std::unique_ptr<Handle> handle_;
  std::string path_;
};

/// Replays a recorded report stream, one report per read, and records what the backend sends.
/// Tests script failures: an unplug after n reports, failing writes, feature report answers.
class ReplayTransport : public HidTransport {
 public:
  explicit ReplayTransport(ReportStream stream = {}, std::vector<std::uint8_t> descriptor = {});

  /// After this many reports have been read, every read returns -1 (the device was unplugged).
  void unplug_after(std::size_t reports) { unplug_after_ = reports; }
  void unplug_now() { unplug_after_ = next_; }
  /// Writes and feature sends fail (return -1) while set.
  void fail_writes(bool fail) { fail_writes_ = fail; }
  /// Only the next n writes (output or feature) fail.
  void fail_next_writes(int n) { fail_next_ = n; }
  /// What get_feature_report returns for report_id (bytes, report ID first).
  void set_feature_response(std::uint8_t report_id, std::vector<std::uint8_t> bytes) { features_[report_id] = std::move(bytes); }
  void push(TimedReport report) { stream_.reports.push_back(std::move(report)); }

  int read(std::span<std::uint8_t> buf, int timeout_ms) override;
  int write(std::span<const std::uint8_t> report) override;
  int send_feature_report(std::span<const std::uint8_t> report) override;
  int get_feature_report(std::span<std::uint8_t> buf) override;
  std::vector<std::uint8_t> report_descriptor() override { return descriptor_; }
  std::string last_error() const override { return last_error_; }

  const std::vector<std::vector<std::uint8_t>>& written() const { return written_; }
  const std::vector<std::vector<std::uint8_t>>& features_sent() const { return features_sent_; }
  void clear_written() { written_.clear(); features_sent_.clear(); }
  std::size_t reports_read() const { return next_; }

 private:
  ReportStream stream_;
  std::vector<std::uint8_t> descriptor_;
  std::size_t next_ = 0;
  std::size_t unplug_after_ = SIZE_MAX;
  bool fail_writes_ = false;
  int fail_next_ = 0;
  bool write_fails();
  std::map<std::uint8_t, std::vector<std::uint8_t>> features_;
  std::vector<std::vector<std::uint8_t>> written_, features_sent_;
  std::string last_error_;
};

}  // namespace tessera::haptics
