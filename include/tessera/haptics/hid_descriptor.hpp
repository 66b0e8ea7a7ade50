#pragma once
// HID report descriptor parser (HID 1.11 §6.2.2, short items only) and the bit-level field
// access the PID and joystick backends pack and unpack reports with. Descriptors come from
// devices and the fuzzer: anything malformed throws tessera::ParseError, never crashes.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace tessera::haptics {

enum class HidReportKind : std::uint8_t { input, output, feature };
const char* to_string(HidReportKind kind);

/// An extended usage: page in the high 16 bits, id in the low 16.
constexpr std::uint32_t hid_usage(std::uint16_t page, std::uint16_t id) { return (std::uint32_t(page) << 16) | id; }

/// One main item (Input/Output/Feature) of a report.
struct HidField {
  HidReportKind kind = HidReportKind::input;
  std::uint8_t report_id = 0;   // 0: the descriptor uses no report IDs
  std::uint16_t usage_page = 0; // page of the first usage
  std::uint16_t usage = 0;      // first usage id (0 for padding)
  std::vector<std::uint32_t> usages;      // extended; variables: one per element (last repeated), arrays: the list
  std::vector<std::uint32_t> collections; // extended usages of the enclosing collections, outermost first
  std::uint32_t bit_offset = 0;  // from the start of the buffer as hidapi uses it (report ID byte included)
  std::uint32_t bit_size = 0;    // per element
  std::uint32_t count = 0;       // elements
  std::int32_t logical_min = 0, logical_max = 0;
  std::int32_t physical_min = 0, physical_max = 0;
  std::int32_t unit_exponent = 0;
  std::uint32_t unit = 0;
  bool is_array = false;     // elements hold usage indices (a selector), not values
  bool is_constant = false;  // padding
  bool is_relative = false;

  /// The usage of element i of a variable field.
  std::uint32_t element_usage(std::uint32_t i) const;
  /// The innermost collection usage, 0 at top level.
  std::uint32_t collection_usage() const { return collections.empty() ? 0 : collections.back(); }
  bool in_collection(std::uint32_t usage) const;
  bool is_signed() const { return logical_min < 0; }
};

struct HidReportSize {
  HidReportKind kind = HidReportKind::input;
  std::uint8_t report_id = 0;
  std::uint32_t bytes = 0;  // report ID byte included when IDs are used
};

struct HidReportLayout {
  std::vector<HidField> fields;
  std::vector<HidReportSize> reports;
  bool uses_report_ids = false;

  /// Buffer size of one report (ID byte included), 0 when the descriptor has no such report.
  std::uint32_t report_bytes(HidReportKind kind, std::uint8_t report_id) const;
  /// The first variable field of that kind whose element usage is `usage` (extended) and, when
  /// `collection` is non-zero, that lies inside it; element gets the index within the field.
  const HidField* find_variable(HidReportKind kind, std::uint32_t usage, std::uint32_t collection = 0,
                                std::uint32_t* element = nullptr) const;
  /// The first array field of that kind whose usage list holds `usage` and lies in `collection`.
  const HidField* find_array(HidReportKind kind, std::uint32_t usage, std::uint32_t collection = 0) const;
};

/// Parses a report descriptor. Limits (they bound a fuzzed descriptor's cost): reports up to
/// 4096 bytes, report size up to 32 bits, 64 nested collections, 16 pushed global states.
HidReportLayout parse_hid_descriptor(std::span<const std::uint8_t> descriptor);

/// Bit access to a report buffer, little-endian bit order as HID defines it. Out-of-range bits
/// or sizes over 32 throw tessera::Error (invalid_input).
void write_bits(std::span<std::uint8_t> buf, std::uint32_t bit_offset, std::uint32_t bit_size, std::uint32_t value);
std::uint32_t read_bits(std::span<const std::uint8_t> buf, std::uint32_t bit_offset, std::uint32_t bit_size);

/// Element i of a field: the value clamped to the logical range and packed; read sign-extends
/// when the logical minimum is negative.
void write_field(std::span<std::uint8_t> buf, const HidField& field, std::int64_t value, std::uint32_t element = 0);
std::int32_t read_field(std::span<const std::uint8_t> buf, const HidField& field, std::uint32_t element = 0);
/// A zeroed buffer for one report with its ID in byte 0.
std::vector<std::uint8_t> make_report(const HidReportLayout& layout, HidReportKind kind, std::uint8_t report_id);

}  // namespace tessera::haptics
