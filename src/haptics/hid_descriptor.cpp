// HID 1.11 §6.2.2: a descriptor is a sequence of items; globals persist (push/pop), locals
// (usages) are consumed by the next main item, which lays out bits within its report.
#include "tessera/haptics/hid_descriptor.hpp"

#include <algorithm>
#include <array>
#include <map>

#include "tessera/core/status.hpp"

namespace tessera::haptics {
namespace {

constexpr std::uint32_t max_report_bits = 4096 * 8;
constexpr std::size_t max_depth = 64, max_push = 16, max_usages = 4096;

struct Globals {
  std::uint16_t usage_page = 0;
  std::int32_t logical_min = 0, logical_max = 0, physical_min = 0, physical_max = 0;
  std::int32_t unit_exponent = 0;
  std::uint32_t unit = 0, report_size = 0, report_count = 0;
  std::uint8_t report_id = 0;
};

struct Parser {
  std::span<const std::uint8_t> d;
  std::size_t at = 0;  // offset of the item being parsed
  HidReportLayout out;
  Globals g;
  std::vector<Globals> stack;
  std::vector<std::uint32_t> usages, collections;
  std::optional<std::uint32_t> usage_min;
  bool data_without_id = false;
  std::map<std::pair<int, int>, std::uint32_t> bit_pos;  // next free bit per (kind, report ID)

  [[noreturn]] void fail(const std::string& what) const {
    throw ParseError({"<HID report descriptor>", 1, int(at) + 1}, what);
  }

  HidReportSize& report(HidReportKind kind, std::uint8_t id) {
    for (auto& r : out.reports)
      if (r.kind == kind && r.report_id == id) return r;
    out.reports.push_back({kind, id, id ? 1u : 0u});
    return out.reports.back();
  }

  void add_usage(std::uint32_t u) {
    if (usages.size() >= max_usages) fail("expected at most " + std::to_string(max_usages) + " usages before a main item");
    usages.push_back(u);
  }

  std::uint32_t extend(std::uint32_t u, int size) const { return size == 4 ? u : hid_usage(g.usage_page, std::uint16_t(u)); }

  void main_data(HidReportKind kind, std::uint32_t flags) {
    if (g.report_size == 0 && g.report_count > 0) fail("expected a Report Size before this main item");
    if (out.uses_report_ids && g.report_id == 0) fail("expected a Report ID (other reports have one)");
    if (g.report_id == 0) data_without_id = true;
    HidField f;
    f.kind = kind;
    f.report_id = g.report_id;
    f.is_constant = flags & 1;
    f.is_array = !(flags & 2);
    f.is_relative = flags & 4;
    if (!f.is_constant && g.report_size > 32) fail("expected a Report Size of at most 32 bits for data");
    const std::uint64_t bits = std::uint64_t(g.report_size) * g.report_count;
    HidReportSize& r = report(kind, g.report_id);
    std::uint32_t& pos = bit_pos[{int(kind), g.report_id}];
    if (pos == 0 && g.report_id) pos = 8;  // the report ID byte comes first
    const std::uint32_t offset = pos;
    if (offset + bits > max_report_bits) fail("expected a report of at most 4096 bytes");
    f.bit_offset = offset;
    f.bit_size = g.report_size;
    f.count = g.report_count;
    f.logical_min = g.logical_min;
    f.logical_max = g.logical_max;
    f.physical_min = g.physical_min;
    f.physical_max = g.physical_max;
    f.unit_exponent = g.unit_exponent;
    f.unit = g.unit;
    f.usages = usages;
    f.collections = collections;
    if (!usages.empty()) {
      f.usage_page = std::uint16_t(usages.front() >> 16);
      f.usage = std::uint16_t(usages.front() & 0xFFFF);
    } else {
      f.usage_page = g.usage_page;
    }
    if (!f.is_constant && f.logical_min > f.logical_max)
      fail("expected Logical Minimum " + std::to_string(f.logical_min) + " <= Logical Maximum " + std::to_string(f.logical_max));
    pos = std::uint32_t(offset + bits);
    r.bytes = (pos + 7) / 8;
    if (bits > 0) out.fields.push_back(std::move(f));
  }

  void run() {
    while (at < d.size()) {
      const std::uint8_t prefix = d[at];
      if (prefix == 0xFE) {  // long item: skipped (none is defined)
        if (at + 2 >= d.size()) fail("expected the long item's size and tag");
        const std::size_t len = d[at + 1];
        if (at + 3 + len > d.size()) fail("expected " + std::to_string(len) + " bytes of long item data");
        at += 3 + len;
        continue;
      }
      static constexpr std::array<int, 4> sizes{0, 1, 2, 4};
      const int size = sizes[prefix & 3];
      const int type = (prefix >> 2) & 3, tag = prefix >> 4;
      if (at + 1 + size > d.size()) fail("expected " + std::to_string(size) + " data bytes after item 0x" + hex(prefix));
      std::uint32_t u = 0;
      for (int i = 0; i < size; ++i) u |= std::uint32_t(d[at + 1 + i]) << (8 * i);
      std::int32_t s = size == 1 ? std::int8_t(u) : size == 2 ? std::int16_t(u) : std::int32_t(u);
      if (type == 0) main_item(tag, u);
      else if (type == 1) global_item(tag, u, s, size);
      else if (type == 2) local_item(tag, u, size);
      else fail("expected a main, global or local item (type 3 is reserved)");
      at += 1 + size;
    }
    if (!collections.empty()) fail("expected End Collection for " + std::to_string(collections.size()) + " open collection(s)");
    if (out.uses_report_ids && data_without_id) fail("expected every report to have a Report ID");
  }

  static std::string hex(std::uint32_t v) {
    static const char* digits = "0123456789abcdef";
    std::string s;
    do s.insert(s.begin(), digits[v & 15]), v >>= 4;
    while (v);
    return s.size() < 2 ? "0" + s : s;
  }

  void main_item(int tag, std::uint32_t u) {
    switch (tag) {
      case 0x8: main_data(HidReportKind::input, u); break;
      case 0x9: main_data(HidReportKind::output, u); break;
      case 0xB: main_data(HidReportKind::feature, u); break;
      case 0xA:
        if (collections.size() >= max_depth) fail("expected at most 64 nested collections");
        collections.push_back(usages.empty() ? 0 : usages.front());
        break;
      case 0xC:
        if (collections.empty()) fail("expected a Collection before End Collection");
        collections.pop_back();
        break;
      default: fail("expected a main item (Input, Output, Feature, Collection, End Collection), got tag 0x" + hex(tag));
    }
    usages.clear();
    usage_min.reset();
  }

  void global_item(int tag, std::uint32_t u, std::int32_t s, int size) {
    switch (tag) {
      case 0: g.usage_page = std::uint16_t(u); break;
      case 1: g.logical_min = s; break;
      case 2: g.logical_max = g.logical_min < 0 ? s : std::int32_t(u); break;  // as Linux reads it
      case 3: g.physical_min = s; break;
      case 4: g.physical_max = g.physical_min < 0 ? s : std::int32_t(u); break;
      case 5: g.unit_exponent = (size == 1 && u < 16) ? (u > 7 ? std::int32_t(u) - 16 : std::int32_t(u)) : s; break;
      case 6: g.unit = u; break;
      case 7: g.report_size = u; break;
      case 8:
        if (u == 0 || u > 255) fail("expected a Report ID from 1 to 255");
        if (data_without_id) fail("expected a Report ID before the first report (others have none)");
        g.report_id = std::uint8_t(u);
        out.uses_report_ids = true;
        break;
      case 9:
        if (u > max_report_bits) fail("expected a Report Count of at most " + std::to_string(max_report_bits));
        g.report_count = u;
        break;
      case 10:
        if (stack.size() >= max_push) fail("expected at most 16 nested Push items");
        stack.push_back(g);
        break;
      case 11:
        if (stack.empty()) fail("expected a Push before Pop");
        g = stack.back();
        stack.pop_back();
        break;
      default: fail("expected a global item, got reserved tag 0x" + hex(tag));
    }
  }

  void local_item(int tag, std::uint32_t u, int size) {
    switch (tag) {
      case 0: add_usage(extend(u, size)); break;
      case 1: usage_min = extend(u, size); break;
      case 2: {
        if (!usage_min) fail("expected Usage Minimum before Usage Maximum");
        const std::uint32_t hi = extend(u, size);
        if (hi < *usage_min || hi - *usage_min >= max_usages) fail("expected a Usage Maximum at or above the minimum, within 4096 of it");
        for (std::uint32_t k = 0; k <= hi - *usage_min; ++k) add_usage(*usage_min + k);
        usage_min.reset();
        break;
      }
      default: break;  // designators, strings, delimiters: not needed to lay out reports
    }
  }
};

}  // namespace

const char* to_string(HidReportKind kind) {
  switch (kind) {
    case HidReportKind::input: return "input";
    case HidReportKind::output: return "output";
    case HidReportKind::feature: return "feature";
  }
  return "?";
}

std::uint32_t HidField::element_usage(std::uint32_t i) const {
  if (usages.empty()) return 0;
  return usages[std::min<std::size_t>(i, usages.size() - 1)];
}

bool HidField::in_collection(std::uint32_t usage) const {
  return std::find(collections.begin(), collections.end(), usage) != collections.end();
}

std::uint32_t HidReportLayout::report_bytes(HidReportKind kind, std::uint8_t report_id) const {
  for (const auto& r : reports)
    if (r.kind == kind && r.report_id == report_id) return r.bytes;
  return 0;
}

const HidField* HidReportLayout::find_variable(HidReportKind kind, std::uint32_t usage, std::uint32_t collection,
                                               std::uint32_t* element) const {
  for (const auto& f : fields) {
    if (f.kind != kind || f.is_array || f.is_constant || (collection && !f.in_collection(collection))) continue;
    for (std::uint32_t i = 0; i < f.count; ++i)
      if (f.element_usage(i) == usage) {
        if (element) *element = i;
        return &f;
      }
  }
  return nullptr;
}

const HidField* HidReportLayout::find_array(HidReportKind kind, std::uint32_t usage, std::uint32_t collection) const {
  for (const auto& f : fields)
    if (f.kind == kind && f.is_array && !f.is_constant && (!collection || f.in_collection(collection)) &&
        std::find(f.usages.begin(), f.usages.end(), usage) != f.usages.end())
      return &f;
  return nullptr;
}

HidReportLayout parse_hid_descriptor(std::span<const std::uint8_t> descriptor) {
  Parser p{descriptor};
  p.run();
  return std::move(p.out);
}

void write_bits(std::span<std::uint8_t> buf, std::uint32_t bit_offset, std::uint32_t bit_size, std::uint32_t value) {
  if (bit_size > 32 || std::uint64_t(bit_offset) + bit_size > std::uint64_t(buf.size()) * 8)
    throw Error(StatusCode::invalid_input, "HID field of " + std::to_string(bit_size) + " bits at bit " +
                                               std::to_string(bit_offset) + " does not fit a " + std::to_string(buf.size()) + "-byte report");
  for (std::uint32_t i = 0; i < bit_size; ++i) {
    const std::uint32_t b = bit_offset + i;
    const std::uint8_t mask = std::uint8_t(1u << (b % 8));
    if ((value >> i) & 1u) buf[b / 8] |= mask;
    else buf[b / 8] &= std::uint8_t(~mask);
  }
}

std::uint32_t read_bits(std::span<const std::uint8_t> buf, std::uint32_t bit_offset, std::uint32_t bit_size) {
  if (bit_size > 32 || std::uint64_t(bit_offset) + bit_size > std::uint64_t(buf.size()) * 8)
    throw Error(StatusCode::invalid_input, "HID field of " + std::to_string(bit_size) + " bits at bit " +
                                               std::to_string(bit_offset) + " lies outside a " + std::to_string(buf.size()) + "-byte report");
  std::uint32_t v = 0;
  for (std::uint32_t i = 0; i < bit_size; ++i) {
    const std::uint32_t b = bit_offset + i;
    v |= std::uint32_t((buf[b / 8] >> (b % 8)) & 1u) << i;
  }
  return v;
}

void write_field(std::span<std::uint8_t> buf, const HidField& field, std::int64_t value, std::uint32_t element) {
  if (element >= field.count) throw Error(StatusCode::invalid_input, "HID field element " + std::to_string(element) + " of " + std::to_string(field.count));
  value = std::clamp<std::int64_t>(value, field.logical_min, std::max(field.logical_min, field.logical_max));
  write_bits(buf, field.bit_offset + element * field.bit_size, field.bit_size, std::uint32_t(value));
}

std::int32_t read_field(std::span<const std::uint8_t> buf, const HidField& field, std::uint32_t element) {
  if (element >= field.count) throw Error(StatusCode::invalid_input, "HID field element " + std::to_string(element) + " of " + std::to_string(field.count));
  const std::uint32_t raw = read_bits(buf, field.bit_offset + element * field.bit_size, field.bit_size);
  if (field.is_signed() && field.bit_size > 0 && field.bit_size < 32 && (raw >> (field.bit_size - 1)) & 1u)
    return std::int32_t(std::int64_t(raw) - (std::int64_t(1) << field.bit_size));
  return std::int32_t(raw);
}

std::vector<std::uint8_t> make_report(const HidReportLayout& layout, HidReportKind kind, std::uint8_t report_id) {
  const std::uint32_t n = layout.report_bytes(kind, report_id);
  if (n == 0)
    throw Error(StatusCode::invalid_input, std::string("the descriptor has no ") + to_string(kind) + " report " + std::to_string(report_id));
  std::vector<std::uint8_t> buf(n, 0);
  if (report_id) buf[0] = report_id;
  return buf;
}

}  // namespace tessera::haptics
