#pragma once
// Parameters declared once (docs/architecture.md "How to add a parameter"): each Params or
// representation struct gets one table of fields — key, member, range, unit, one-line help — and
// everything else is derived from it: the session JSON (io/params_json.hpp), the ImGui widgets
// (app/gui/param_widgets.hpp), the CLI flags (src/cli/param_options.hpp) and the docs table
// (markdown_table, compared with docs/parameters.md by a test).
//
// A field's default is the struct's own member initialiser, read from a default-constructed
// object: the literal is written exactly once. Tables are plain data (function pointers, no
// templates in the consumers), so core needs no JSON, UI or CLI library.
//
//   struct RelaxParams { double damping = 0.5; /* 1/s */ };
//   inline const FieldTable<RelaxParams> relax_fields{"relax", "Spring-mass relaxation", {
//       field<&RelaxParams::damping>("damping", range(0.0, 10.0), "1/s", "gamma of eq. 2.9")}};
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "tessera/core/color.hpp"

namespace tessera {

enum class FieldKind : std::uint8_t {
  flag,           // bool
  integer,        // int, std::size_t, ... (range clipped to the member's type)
  real,           // float, double
  text,           // std::string
  choice,         // an enum (or a bool with two names) written by name
  color,          // Rgba, written [r, g, b, a] / "#rrggbbaa"
  optional_real,  // std::optional<double>: absent means "automatic"
  integer_list,   // std::vector<std::int64_t>
};

const char* to_string(FieldKind kind);

/// A field's value, whatever its member type: flag bool; integer, choice (the enum's value) and
/// color int64; real double; text string; optional_real optional; integer_list vector.
using FieldValue = std::variant<bool, std::int64_t, double, std::string, std::optional<double>, std::vector<std::int64_t>>;

/// Closed interval of allowed values (numbers and optional numbers); infinite sides are open.
struct FieldRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool bounded() const { return std::isfinite(lo) && std::isfinite(hi); }
};
constexpr FieldRange range(double lo, double hi) { return {lo, hi}; }
constexpr FieldRange at_least(double lo) { return {lo, std::numeric_limits<double>::infinity()}; }

/// The names of a choice field's values 0..count-1, from the enum's own to_string.
struct Choices {
  int count = 0;
  const char* (*name)(int value) = nullptr;
};
template <class E, int Count, const char* (*Name)(E)>
constexpr Choices choices() {
  return {Count, [](int v) { return Name(E(v)); }};
}

/// One field of a table, untyped: the consumers (JSON, ImGui, CLI, docs) work on these.
struct FieldInfo {
  const char* key = "";   // session key; CLI flag --key-with-dashes
  FieldKind kind = FieldKind::real;
  FieldRange range;       // numbers only: the allowed values
  FieldRange limits;      // what the member's type can hold (integers); checked beside range
  const char* unit = "";  // "" for none; shown in --help, widgets and docs
  const char* help = "";  // one line
  Choices choices;        // choice only
  const char* cli_alias = nullptr;  // an extra CLI name ("--ref"); on a flag field a bare flag
                                    // that sets true, or with a leading '!' ("!--no-fit") false
  FieldValue (*get)(const void* object) = nullptr;
  void (*set)(void* object, const FieldValue& value) = nullptr;  // value already checked
};

/// The untyped table: what the consumers iterate.
class FieldList {
 public:
  FieldList(std::string name, std::string title, std::vector<FieldInfo> fields)
      : name_(std::move(name)), title_(std::move(title)), fields_(std::move(fields)) {}
  virtual ~FieldList() = default;
  const std::string& name() const { return name_; }    // table name (docs heading, `tessera params NAME`)
  const std::string& title() const { return title_; }  // one line for the docs
  std::span<const FieldInfo> fields() const { return fields_; }
  const FieldInfo* find(std::string_view key) const;
  /// A default-constructed object of the table's struct (the defaults come from here).
  virtual std::shared_ptr<void> make_default() const = 0;
  FieldValue default_value(const FieldInfo& field) const { return field.get(make_default().get()); }

 private:
  std::string name_, title_;
  std::vector<FieldInfo> fields_;
};

/// A field known to belong to struct S (so a table cannot mix structs by accident).
template <class S>
struct Field {
  FieldInfo info;
  /// An extra CLI name, e.g. "--ref"; for a flag field "--average" (sets true) or "!--no-fit".
  Field alias(const char* cli_name) const {
    Field f = *this;
    f.info.cli_alias = cli_name;
    return f;
  }
};

template <class S>
class FieldTable final : public FieldList {
 public:
  FieldTable(std::string name, std::string title, std::initializer_list<Field<S>> fields)
      : FieldList(std::move(name), std::move(title), infos(fields)) {}
  std::shared_ptr<void> make_default() const override { return std::make_shared<S>(); }
  FieldValue get(const FieldInfo& f, const S& s) const { return f.get(&s); }

 private:
  static std::vector<FieldInfo> infos(std::initializer_list<Field<S>> fields) {
    std::vector<FieldInfo> out;
    for (const auto& f : fields) out.push_back(f.info);
    return out;
  }
};

// ---- value text (CLI, docs) and checks, shared by every consumer ----

/// "true", "12", "0.25", "#c8c8c8ff", "none", "1,2,3", or the choice's name.
std::string format_value(const FieldInfo& field, const FieldValue& value);
/// The inverse of format_value; throws Error(invalid_input) naming the key on bad text.
/// Colours also read "r,g,b[,a]" (0..255).
FieldValue parse_value(const FieldInfo& field, std::string_view text);
/// Throws Error(invalid_input) "\"key\" must be in [lo, hi], got v" (or a wrong kind / name).
void check_value(const FieldInfo& field, const FieldValue& value);
/// "0 .. 10", ">= 0", the choice names joined by " | ", or "" when anything goes.
std::string describe_range(const FieldInfo& field);
/// Markdown table: key | type | default | range | unit | meaning.
std::string markdown_table(const FieldList& table);

namespace params_detail {

template <class T>
struct member_of;
template <class S, class M>
struct member_of<M S::*> {
  using object = S;
  using type = M;
};

template <class M>
constexpr FieldKind kind_of() {
  if constexpr (std::is_same_v<M, bool>) return FieldKind::flag;
  else if constexpr (std::is_integral_v<M>) return FieldKind::integer;
  else if constexpr (std::is_floating_point_v<M>) return FieldKind::real;
  else if constexpr (std::is_same_v<M, std::string>) return FieldKind::text;
  else if constexpr (std::is_same_v<M, std::optional<double>>) return FieldKind::optional_real;
  else if constexpr (std::is_same_v<M, std::vector<std::int64_t>>) return FieldKind::integer_list;
  else static_assert(sizeof(M) == 0, "no field kind for this member type (enums: choice_field, Rgba: color_field)");
}

/// Floats travel as the double their shortest decimal form reads as, so 1.4f is written 1.4.
double float_as_double(float v);

template <class M>
FieldValue to_value(const M& m) {
  if constexpr (std::is_same_v<M, bool>) return m;
  else if constexpr (std::is_integral_v<M>) return std::int64_t(m);
  else if constexpr (std::is_same_v<M, float>) return float_as_double(m);
  else if constexpr (std::is_floating_point_v<M>) return double(m);
  else return m;
}

template <class M>
void from_value(const FieldValue& v, M& m) {
  if constexpr (std::is_same_v<M, bool>) {
    m = std::holds_alternative<bool>(v) ? std::get<bool>(v) : std::get<std::int64_t>(v) != 0;  // choice over a bool
  } else if constexpr (std::is_enum_v<M> || std::is_integral_v<M>) {
    m = M(std::get<std::int64_t>(v));
  } else if constexpr (std::is_floating_point_v<M>) {
    m = M(std::get<double>(v));
  } else {
    m = std::get<M>(v);
  }
}

template <auto Member, FieldKind Kind>
Field<typename member_of<decltype(Member)>::object> make(const char* key, FieldRange r, const char* unit,
                                                         const char* help, Choices c = {}) {
  using S = typename member_of<decltype(Member)>::object;
  using M = typename member_of<decltype(Member)>::type;
  FieldInfo f;
  if constexpr (std::is_integral_v<M> && !std::is_same_v<M, bool>) {
    // What the member can hold (int64 at most: FieldValue's integer); unsigned fields say ">= 0".
    f.limits = {double(std::numeric_limits<M>::min()),
                std::min(double(std::numeric_limits<M>::max()), double(std::numeric_limits<std::int64_t>::max()))};
    if constexpr (std::is_unsigned_v<M>) r.lo = std::max(r.lo, 0.0);
  }
  f.key = key;
  f.kind = Kind;
  f.range = r;
  f.unit = unit;
  f.help = help;
  f.choices = c;
  f.get = [](const void* o) -> FieldValue {
    const M& m = static_cast<const S*>(o)->*Member;
    if constexpr (Kind == FieldKind::choice) return std::int64_t(m);  // an enum, or a bool with two names
    else return to_value(m);
  };
  f.set = [](void* o, const FieldValue& v) { from_value(v, static_cast<S*>(o)->*Member); };
  return {f};
}

}  // namespace params_detail

/// A bool, number, string, optional number or integer-list field.
template <auto Member>
auto field(const char* key, FieldRange r, const char* unit, const char* help) {
  using M = typename params_detail::member_of<decltype(Member)>::type;
  return params_detail::make<Member, params_detail::kind_of<M>()>(key, r, unit, help);
}
template <auto Member>
auto field(const char* key, const char* unit, const char* help) {
  return field<Member>(key, FieldRange{}, unit, help);
}

/// An enum (or a bool with two names) written by name.
template <auto Member>
auto choice_field(const char* key, Choices names, const char* help) {
  using M = typename params_detail::member_of<decltype(Member)>::type;
  static_assert(std::is_enum_v<M> || std::is_same_v<M, bool>, "choice_field needs an enum or bool member");
  return params_detail::make<Member, FieldKind::choice>(key, range(0, names.count - 1), "", help, names);
}

/// An Rgba colour.
template <auto Member>
auto color_field(const char* key, const char* help) {
  using M = typename params_detail::member_of<decltype(Member)>::type;
  static_assert(std::is_same_v<M, Rgba>, "color_field needs an Rgba member");
  return params_detail::make<Member, FieldKind::color>(key, FieldRange{}, "", help);
}

}  // namespace tessera
