#include "tessera/core/params.hpp"

#include <charconv>
#include <cstdio>
#include <cstdlib>

#include "tessera/core/status.hpp"

namespace tessera {
namespace {

[[noreturn]] void fail(const FieldInfo& f, const std::string& what) {
  throw Error(StatusCode::invalid_input, "\"" + std::string(f.key) + "\" " + what);
}

std::string number_text(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);  // shortest form that reads back exactly
  return std::string(buf, ec == std::errc() ? end : buf);
}

std::optional<double> parse_number(std::string_view t) {
  double v = 0;
  auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size() || t.empty()) return std::nullopt;
  return v;
}

std::optional<std::int64_t> parse_integer(std::string_view t) {
  std::int64_t v = 0;
  auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size() || t.empty()) return std::nullopt;
  return v;
}

std::string color_text(Rgba c) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x%02x", red(c), green(c), blue(c), alpha(c));
  return buf;
}

std::optional<Rgba> parse_color(std::string_view t) {
  if (!t.empty() && t[0] == '#' && (t.size() == 7 || t.size() == 9)) {
    std::uint8_t ch[4] = {0, 0, 0, 255};
    for (std::size_t i = 0; i + 1 < t.size(); i += 2) {
      unsigned v = 0;
      auto [end, ec] = std::from_chars(t.data() + 1 + i, t.data() + 3 + i, v, 16);
      if (ec != std::errc() || end != t.data() + 3 + i) return std::nullopt;
      ch[i / 2] = std::uint8_t(v);
    }
    return pack_rgba(ch[0], ch[1], ch[2], ch[3]);
  }
  std::vector<std::int64_t> parts;
  std::size_t start = 0;
  while (start <= t.size()) {
    const std::size_t comma = std::min(t.find(',', start), t.size());
    auto v = parse_integer(t.substr(start, comma - start));
    if (!v || *v < 0 || *v > 255) return std::nullopt;
    parts.push_back(*v);
    start = comma + 1;
  }
  if (parts.size() != 3 && parts.size() != 4) return std::nullopt;
  return pack_rgba(std::uint8_t(parts[0]), std::uint8_t(parts[1]), std::uint8_t(parts[2]),
                   std::uint8_t(parts.size() == 4 ? parts[3] : 255));
}

const char* choice_name(const FieldInfo& f, std::int64_t v) {
  return v >= 0 && v < f.choices.count ? f.choices.name(int(v)) : "?";
}

std::string choice_list(const FieldInfo& f) {
  std::string s;
  for (int i = 0; i < f.choices.count; ++i) s += (i ? " | " : "") + std::string(f.choices.name(i));
  return s;
}

void check_number(const FieldInfo& f, double v) {
  if (std::isnan(v) || v < f.range.lo || v > f.range.hi) fail(f, "must be " + describe_range(f) + ", got " + number_text(v));
  if (v < f.limits.lo || v > f.limits.hi) fail(f, "is out of the range its type holds, got " + number_text(v));
}

}  // namespace

const char* to_string(FieldKind kind) {
  switch (kind) {
    case FieldKind::flag: return "bool";
    case FieldKind::integer: return "integer";
    case FieldKind::real: return "number";
    case FieldKind::text: return "text";
    case FieldKind::choice: return "choice";
    case FieldKind::color: return "colour";
    case FieldKind::optional_real: return "number or none";
    case FieldKind::integer_list: return "integer list";
  }
  return "?";
}

const FieldInfo* FieldList::find(std::string_view key) const {
  for (const auto& f : fields_)
    if (key == f.key) return &f;
  return nullptr;
}

namespace params_detail {
double float_as_double(float v) {
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::strtod(std::string(buf, end).c_str(), nullptr) : double(v);
}
}  // namespace params_detail

std::string format_value(const FieldInfo& f, const FieldValue& value) {
  switch (f.kind) {
    case FieldKind::flag: return std::get<bool>(value) ? "true" : "false";
    case FieldKind::integer: return std::to_string(std::get<std::int64_t>(value));
    case FieldKind::real: return number_text(std::get<double>(value));
    case FieldKind::text: return std::get<std::string>(value);
    case FieldKind::choice: return choice_name(f, std::get<std::int64_t>(value));
    case FieldKind::color: return color_text(Rgba(std::get<std::int64_t>(value)));
    case FieldKind::optional_real: {
      const auto& v = std::get<std::optional<double>>(value);
      return v ? number_text(*v) : "none";
    }
    case FieldKind::integer_list: {
      std::string s;
      for (auto v : std::get<std::vector<std::int64_t>>(value)) s += (s.empty() ? "" : ",") + std::to_string(v);
      return s;
    }
  }
  return "";
}

FieldValue parse_value(const FieldInfo& f, std::string_view t) {
  const std::string got = "got \"" + std::string(t) + "\"";
  switch (f.kind) {
    case FieldKind::flag:
      if (t == "true" || t == "1" || t == "on" || t == "yes") return true;
      if (t == "false" || t == "0" || t == "off" || t == "no") return false;
      fail(f, "expects true or false, " + got);
    case FieldKind::integer:
      if (auto v = parse_integer(t)) return *v;
      fail(f, "expects an integer, " + got);
    case FieldKind::real:
      if (auto v = parse_number(t)) return *v;
      fail(f, "expects a number, " + got);
    case FieldKind::text: return std::string(t);
    case FieldKind::choice:
      for (int i = 0; i < f.choices.count; ++i)
        if (t == f.choices.name(i)) return std::int64_t(i);
      fail(f, "expects one of " + choice_list(f) + ", " + got);
    case FieldKind::color:
      if (auto c = parse_color(t)) return std::int64_t(*c);
      fail(f, "expects a colour #rrggbb, #rrggbbaa or r,g,b[,a] (0..255), " + got);
    case FieldKind::optional_real:
      if (t == "none" || t.empty()) return std::optional<double>();
      if (auto v = parse_number(t)) return std::optional<double>(*v);
      fail(f, "expects a number or none, " + got);
    case FieldKind::integer_list: {
      std::vector<std::int64_t> out;
      std::size_t start = 0;
      while (!t.empty() && start <= t.size()) {
        const std::size_t comma = std::min(t.find(',', start), t.size());
        auto v = parse_integer(t.substr(start, comma - start));
        if (!v) fail(f, "expects integers separated by commas, " + got);
        out.push_back(*v);
        start = comma + 1;
      }
      return out;
    }
  }
  fail(f, "has an unknown kind");
}

void check_value(const FieldInfo& f, const FieldValue& value) {
  switch (f.kind) {
    case FieldKind::flag:
      if (!std::holds_alternative<bool>(value)) fail(f, "expects true or false");
      return;
    case FieldKind::integer:
    case FieldKind::choice:
    case FieldKind::color:
      if (!std::holds_alternative<std::int64_t>(value)) fail(f, "expects an integer");
      if (f.kind == FieldKind::color) {
        if (std::get<std::int64_t>(value) < 0 || std::get<std::int64_t>(value) > 0xffffffffLL) fail(f, "is not an RGBA colour");
        return;
      }
      if (f.kind == FieldKind::choice && (std::get<std::int64_t>(value) < 0 || std::get<std::int64_t>(value) >= f.choices.count))
        fail(f, "expects one of " + choice_list(f));
      check_number(f, double(std::get<std::int64_t>(value)));
      return;
    case FieldKind::real:
      if (!std::holds_alternative<double>(value)) fail(f, "expects a number");
      check_number(f, std::get<double>(value));
      return;
    case FieldKind::text:
      if (!std::holds_alternative<std::string>(value)) fail(f, "expects text");
      return;
    case FieldKind::optional_real:
      if (!std::holds_alternative<std::optional<double>>(value)) fail(f, "expects a number or none");
      if (const auto& v = std::get<std::optional<double>>(value)) check_number(f, *v);
      return;
    case FieldKind::integer_list:
      if (!std::holds_alternative<std::vector<std::int64_t>>(value)) fail(f, "expects a list of integers");
      for (auto v : std::get<std::vector<std::int64_t>>(value)) check_number(f, double(v));
      return;
  }
}

std::string describe_range(const FieldInfo& f) {
  if (f.kind == FieldKind::choice) return choice_list(f);
  if (f.kind == FieldKind::color || f.kind == FieldKind::flag || f.kind == FieldKind::text) return "";
  const bool lo = std::isfinite(f.range.lo), hi = std::isfinite(f.range.hi);
  if (lo && hi) return number_text(f.range.lo) + " .. " + number_text(f.range.hi);
  if (lo) return ">= " + number_text(f.range.lo);
  if (hi) return "<= " + number_text(f.range.hi);
  return "";
}

std::string markdown_table(const FieldList& table) {
  std::string s = "| key | type | default | range | unit | meaning |\n|---|---|---|---|---|---|\n";
  auto cell = [](std::string v) {
    std::string out;
    for (char c : v) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out.empty() ? std::string("") : "`" + out + "`";
  };
  for (const auto& f : table.fields()) {
    s += "| `" + std::string(f.key) + "` | " + to_string(f.kind) + " | " + cell(format_value(f, table.default_value(f))) +
         " | " + cell(describe_range(f)) + " | " + f.unit + " | " + f.help + " |\n";
  }
  return s;
}

}  // namespace tessera
