// The descriptor parser's fields on the PID joystick fixture, bit packing, and malformed input.
#include <gtest/gtest.h>

#include "pid_fixture.hpp"
#include "tessera/core/status.hpp"
#include "tessera/haptics/hid_descriptor.hpp"

using namespace tessera;
using namespace tessera::haptics;
using test::Bytes;

namespace {

constexpr std::uint32_t pid_u(std::uint16_t id) { return hid_usage(0x0F, id); }
constexpr std::uint32_t gd(std::uint16_t id) { return hid_usage(0x01, id); }

}  // namespace

TEST(HidDescriptor, FixtureReportSizes) {
  const HidReportLayout l = parse_hid_descriptor(test::pid_joystick_descriptor());
  EXPECT_TRUE(l.uses_report_ids);
  EXPECT_EQ(l.report_bytes(HidReportKind::input, 1), 8u);
  EXPECT_EQ(l.report_bytes(HidReportKind::output, 1), 14u);
  EXPECT_EQ(l.report_bytes(HidReportKind::output, 5), 4u);
  EXPECT_EQ(l.report_bytes(HidReportKind::output, 0x0A), 4u);
  EXPECT_EQ(l.report_bytes(HidReportKind::output, 0x0C), 2u);
  EXPECT_EQ(l.report_bytes(HidReportKind::output, 0x0D), 2u);
  EXPECT_EQ(l.report_bytes(HidReportKind::feature, 5), 4u);
  EXPECT_EQ(l.report_bytes(HidReportKind::feature, 6), 5u);
  EXPECT_EQ(l.report_bytes(HidReportKind::input, 2), 0u);
}

TEST(HidDescriptor, FixtureFieldOffsetsAndRanges) {
  const HidReportLayout l = parse_hid_descriptor(test::pid_joystick_descriptor());
  std::uint32_t e = 99;
  const HidField* y = l.find_variable(HidReportKind::input, gd(0x31), 0, &e);
  ASSERT_NE(y, nullptr);
  EXPECT_EQ(e, 1u);
  EXPECT_EQ(y->bit_offset, 8u);
  EXPECT_EQ(y->bit_size, 16u);
  EXPECT_EQ(y->count, 3u);
  EXPECT_EQ(y->logical_min, -32767);
  EXPECT_EQ(y->logical_max, 32767);
  EXPECT_EQ(y->collections, (std::vector<std::uint32_t>{gd(0x04), gd(0x01)}));

  const HidField* b = l.find_variable(HidReportKind::input, hid_usage(0x09, 8), 0, &e);
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->bit_offset, 56u);
  EXPECT_EQ(b->bit_size, 1u);
  EXPECT_EQ(b->count, 8u);
  EXPECT_EQ(e, 7u);

  const HidField* type = l.find_array(HidReportKind::output, pid_u(0x26), pid_u(0x21));
  ASSERT_NE(type, nullptr);
  EXPECT_TRUE(type->is_array);
  EXPECT_EQ(type->bit_offset, 16u);
  EXPECT_EQ(type->usages, (std::vector<std::uint32_t>{pid_u(0x26), pid_u(0x27), pid_u(0x30), pid_u(0x31)}));
  EXPECT_EQ(type->collection_usage(), pid_u(0x25));

  const HidField* dur = l.find_variable(HidReportKind::output, pid_u(0x51), pid_u(0x21), &e);
  ASSERT_NE(dur, nullptr);
  EXPECT_EQ(e, 2u);  // Sample Period is the third element
  EXPECT_EQ(dur->bit_offset, 24u);
  EXPECT_EQ(dur->logical_max, 65535);  // a 4-byte item: 0xFFFF is not -1
  EXPECT_EQ(dur->unit, 0x1003u);
  EXPECT_EQ(dur->unit_exponent, -3);

  const HidField* axis_y = l.find_variable(HidReportKind::output, gd(0x31), pid_u(0x55), &e);
  ASSERT_NE(axis_y, nullptr);
  EXPECT_EQ(axis_y->bit_offset, 88u);
  EXPECT_EQ(e, 1u);
  const HidField* dir = l.find_variable(HidReportKind::output, hid_usage(0x0A, 2), pid_u(0x57), &e);
  ASSERT_NE(dir, nullptr);
  EXPECT_EQ(dir->bit_offset, 96u);
  EXPECT_EQ(dir->count, 2u);
  EXPECT_EQ(dir->physical_max, 360);
  EXPECT_EQ(dir->unit, 0x14u);
  EXPECT_EQ(dir->collections, (std::vector<std::uint32_t>{gd(0x04), pid_u(0x21), pid_u(0x57)}));

  const HidField* mag = l.find_variable(HidReportKind::output, pid_u(0x70), pid_u(0x73));
  ASSERT_NE(mag, nullptr);
  EXPECT_EQ(mag->report_id, 5u);
  EXPECT_EQ(mag->bit_offset, 16u);
  EXPECT_EQ(mag->logical_min, -10000);
  EXPECT_EQ(mag->logical_max, 10000);

  const HidField* bytes = l.find_variable(HidReportKind::feature, gd(0x3B), pid_u(0xAB));
  ASSERT_NE(bytes, nullptr);
  EXPECT_EQ(bytes->bit_offset, 16u);
  EXPECT_EQ(bytes->bit_size, 10u);
  EXPECT_EQ(bytes->logical_max, 511);
}

TEST(HidDescriptor, BitPackingRoundTripsAcrossBytes) {
  Bytes buf(4, 0);
  write_bits(buf, 6, 10, 0x3FF);
  EXPECT_EQ(buf, (Bytes{0xC0, 0xFF, 0x00, 0x00}));
  EXPECT_EQ(read_bits(buf, 6, 10), 0x3FFu);
  write_bits(buf, 7, 4, 0);
  EXPECT_EQ(buf, (Bytes{0x40, 0xF8, 0x00, 0x00}));
  write_bits(buf, 0, 32, 0xDEADBEEF);
  EXPECT_EQ(buf, (Bytes{0xEF, 0xBE, 0xAD, 0xDE}));
  EXPECT_THROW(write_bits(buf, 30, 4, 0), Error);
  EXPECT_THROW(read_bits(buf, 0, 33), Error);

  HidField f{.bit_offset = 8, .bit_size = 16, .count = 1, .logical_min = -10000, .logical_max = 10000};
  Bytes r(3, 0);
  write_field(r, f, -10000);
  EXPECT_EQ(r, (Bytes{0x00, 0xF0, 0xD8}));
  EXPECT_EQ(read_field(r, f), -10000);
  write_field(r, f, 99999);  // clamped to the logical maximum
  EXPECT_EQ(read_field(r, f), 10000);
  EXPECT_THROW(write_field(r, f, 0, 1), Error);
}

namespace {

std::string descriptor_error(const Bytes& d) {
  try {
    parse_hid_descriptor(d);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(HidDescriptor, MalformedDescriptorsAreRefused) {
  EXPECT_EQ(descriptor_error({0x05}), "<HID report descriptor>:1:1: expected 1 data bytes after item 0x05");
  EXPECT_EQ(descriptor_error({0xC0}), "<HID report descriptor>:1:1: expected a Collection before End Collection");
  EXPECT_EQ(descriptor_error({0xA1, 0x01}), "<HID report descriptor>:1:3: expected End Collection for 1 open collection(s)");
  EXPECT_EQ(descriptor_error({0xB4}), "<HID report descriptor>:1:1: expected a Push before Pop");
  EXPECT_EQ(descriptor_error({0x85, 0x00}), "<HID report descriptor>:1:1: expected a Report ID from 1 to 255");
  EXPECT_EQ(descriptor_error({0x75, 0x21, 0x95, 0x01, 0x81, 0x02}),
            "<HID report descriptor>:1:5: expected a Report Size of at most 32 bits for data");
  EXPECT_EQ(descriptor_error({0x15, 0x05, 0x25, 0x01, 0x75, 0x08, 0x95, 0x01, 0x81, 0x02}),
            "<HID report descriptor>:1:9: expected Logical Minimum 5 <= Logical Maximum 1");
  EXPECT_EQ(descriptor_error({0x75, 0x08, 0x95, 0x01, 0x81, 0x02, 0x85, 0x01}),
            "<HID report descriptor>:1:7: expected a Report ID before the first report (others have none)");
  EXPECT_EQ(descriptor_error({0x29, 0x05}), "<HID report descriptor>:1:1: expected Usage Minimum before Usage Maximum");
  EXPECT_EQ(descriptor_error({0xFE, 0x05, 0x00, 0x01}), "<HID report descriptor>:1:1: expected 5 bytes of long item data");
  EXPECT_EQ(descriptor_error({0x75, 0x08, 0x96, 0xFF, 0x0F, 0x81, 0x03, 0x81, 0x03}),
            "<HID report descriptor>:1:8: expected a report of at most 4096 bytes");
  Bytes deep(65 * 2, 0);
  for (std::size_t i = 0; i < deep.size(); i += 2) deep[i] = 0xA1;
  EXPECT_EQ(descriptor_error(deep), "<HID report descriptor>:1:129: expected at most 64 nested collections");
  EXPECT_NO_THROW(parse_hid_descriptor(Bytes{}));
}
