// The report-stream text format and the replay transport, on the shared SpaceNavigator capture.
#include <gtest/gtest.h>

#include "pid_fixture.hpp"
#include "test_paths.hpp"
#include "tessera/core/status.hpp"
#include "tessera/haptics/hid_transport.hpp"
#include "tessera/haptics/report_stream.hpp"

using namespace tessera;
using namespace tessera::haptics;
using test::Bytes;

TEST(ReportStream, SharedCaptureParses) {
  const ReportStream s = load_report_stream(test::shared_data("hid/spacenavigator_reports.txt"));
  ASSERT_EQ(s.reports.size(), 6u);
  EXPECT_EQ(s.reports[1].time_us, 8000u);
  EXPECT_EQ(s.reports[1].bytes, (Bytes{0x02, 0x00, 0x00, 0xe2, 0xff, 0x00, 0x00}));
  EXPECT_EQ(s.reports[2].bytes, (Bytes{0x03, 0x01, 0x00}));
  EXPECT_EQ(s.reports[5].time_us, 40000u);
  // The bundled copy is the same capture.
  const ReportStream bundled = load_report_stream(test::source_dir("data/hid/spacenavigator_reports.txt"));
  ASSERT_EQ(bundled.reports.size(), 6u);
  EXPECT_EQ(bundled.reports[3].bytes, s.reports[3].bytes);
}

TEST(ReportStream, CommentsAndBlankLinesAreSkipped) {
  const ReportStream s = parse_report_stream("# header\n\n  10 01 02  # trailing\r\n20\tAB cd\n");
  ASSERT_EQ(s.reports.size(), 2u);
  EXPECT_EQ(s.reports[0].time_us, 10u);
  EXPECT_EQ(s.reports[0].bytes, (Bytes{0x01, 0x02}));
  EXPECT_EQ(s.reports[1].bytes, (Bytes{0xab, 0xcd}));
}

namespace {

std::string parse_error(const std::string& text) {
  try {
    parse_report_stream(text, "x.txt");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(ReportStream, BadLinesNameFileLineColumnAndWhatWasExpected) {
  EXPECT_EQ(parse_error("0 01 0g\n"), "x.txt:1:6: expected a report byte as two hex digits");
  EXPECT_EQ(parse_error("0 01\nabc 01\n"), "x.txt:2:1: expected the time in microseconds (an unsigned integer) first");
  EXPECT_EQ(parse_error("100\n"), "x.txt:1:4: expected report bytes (hex, report ID first) after the time");
  EXPECT_EQ(parse_error("5 01\n4 02\n"), "x.txt:2:1: expected times that do not decrease (previous 5 us)");
  EXPECT_EQ(parse_error("0 012\n"), "x.txt:1:3: expected a report byte as two hex digits");
  EXPECT_EQ(parse_error("99999999999999999999999 01\n"), "x.txt:1:1: expected a time in microseconds that fits 64 bits");
  EXPECT_THROW(load_report_stream("/nonexistent/reports.txt"), Error);
}

TEST(ReplayTransport, ReplaysThenUnplugs) {
  ReplayTransport t(parse_report_stream("0 01 02 03\n1 04\n2 05\n"));
  t.unplug_after(2);
  std::uint8_t buf[2];
  EXPECT_EQ(t.read(buf, 0), 2);  // cut to the buffer, like hidraw
  EXPECT_EQ(buf[0], 0x01);
  EXPECT_EQ(t.read(buf, 0), 1);
  EXPECT_EQ(buf[0], 0x04);
  EXPECT_LT(t.read(buf, 0), 0);
  EXPECT_LT(t.write(Bytes{0x04, 0x01}), 0);
  ReplayTransport empty;
  EXPECT_EQ(empty.read(buf, 0), 0);
  EXPECT_EQ(empty.write(Bytes{0x04, 0x01}), 2);
  ASSERT_EQ(empty.written().size(), 1u);
  EXPECT_EQ(empty.written()[0], (Bytes{0x04, 0x01}));
}
