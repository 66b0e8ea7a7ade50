#include "tessera/haptics/report_stream.hpp"

#include <cctype>
#include <fstream>
#include <sstream>

#include "tessera/core/status.hpp"

namespace tessera::haptics {
namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

ReportStream parse_report_stream(std::string_view text, const std::string& file_name) {
  ReportStream out;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    auto fail = [&](std::size_t col, const std::string& what) {
      throw ParseError({file_name, line_no, int(col) + 1}, what);
    };
    std::size_t i = 0;
    auto skip_space = [&] {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    };
    skip_space();
    if (i == line.size()) continue;  // blank or comment
    TimedReport r;
    const std::size_t t0 = i;
    while (i < line.size() && std::isdigit(static_cast<unsigned char>(line[i]))) {
      if (r.time_us > (UINT64_MAX - 9) / 10) fail(t0, "expected a time in microseconds that fits 64 bits");
      r.time_us = r.time_us * 10 + std::uint64_t(line[i] - '0');
      ++i;
    }
    if (i == t0 || (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r'))
      fail(t0, "expected the time in microseconds (an unsigned integer) first");
    if (!out.reports.empty() && r.time_us < out.reports.back().time_us)
      fail(t0, "expected times that do not decrease (previous " + std::to_string(out.reports.back().time_us) + " us)");
    for (skip_space(); i < line.size(); skip_space()) {
      const int hi = hex_digit(line[i]);
      const int lo = i + 1 < line.size() ? hex_digit(line[i + 1]) : -1;
      const bool ends = i + 2 >= line.size() || line[i + 2] == ' ' || line[i + 2] == '\t' || line[i + 2] == '\r';
      if (hi < 0 || lo < 0 || !ends) fail(i, "expected a report byte as two hex digits");
      if (r.bytes.size() == max_report_bytes) fail(i, "expected at most " + std::to_string(max_report_bytes) + " bytes in a report");
      r.bytes.push_back(std::uint8_t(hi * 16 + lo));
      i += 2;
    }
    if (r.bytes.empty()) fail(i, "expected report bytes (hex, report ID first) after the time");
    out.reports.push_back(std::move(r));
  }
  return out;
}

ReportStream load_report_stream(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(StatusCode::io_error, "cannot open report stream \"" + path.string() + "\"");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_report_stream(ss.str(), path.string());
}

}  // namespace tessera::haptics
