#pragma once
// Recorded HID input report streams (data/hid/*.txt): one report per line, "t_us  hex bytes",
// report ID first as hidapi returns it; '#' starts a comment. Used by ReplayTransport, the
// `tessera haptics replay` command and the tests.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace tessera::haptics {

struct TimedReport {
  std::uint64_t time_us = 0;
  std::vector<std::uint8_t> bytes;  // report ID first
};

struct ReportStream {
  std::vector<TimedReport> reports;
};

/// Longest report a line may hold (hidapi buffers are 64 bytes at full speed, 1024 at high speed).
inline constexpr std::size_t max_report_bytes = 4096;

/// Parses the text; a bad line throws tessera::ParseError "file:line:col: expected ...".
/// Times must not decrease.
ReportStream parse_report_stream(std::string_view text, const std::string& file_name = "<reports>");
/// Reads and parses a file; a missing file throws tessera::Error (io_error).
ReportStream load_report_stream(const std::filesystem::path& path);

}  // namespace tessera::haptics
