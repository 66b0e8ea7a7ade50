#include "tessera/io/params_json.hpp"

#include <vector>

#include "tessera/core/status.hpp"

namespace tessera::io {

using nlohmann::json;

json field_to_json(const FieldInfo& f, const FieldValue& v) {
  switch (f.kind) {
    case FieldKind::flag: return std::get<bool>(v);
    case FieldKind::integer: return std::get<std::int64_t>(v);
    case FieldKind::real: return std::get<double>(v);
    case FieldKind::text:
    case FieldKind::choice: return format_value(f, v);
    case FieldKind::color: {
      const Rgba c = Rgba(std::get<std::int64_t>(v));
      return json::array({red(c), green(c), blue(c), alpha(c)});
    }
    case FieldKind::optional_real: {
      const auto& o = std::get<std::optional<double>>(v);
      return o ? json(*o) : json(nullptr);
    }
    case FieldKind::integer_list: return std::get<std::vector<std::int64_t>>(v);
  }
  return nullptr;
}

FieldValue field_from_json(const FieldInfo& f, const json& j, const std::string& where) {
  auto fail = [&](const std::string& expected) -> FieldValue {
    throw Error(StatusCode::invalid_input, where + ": \"" + f.key + "\" expects " + expected + ", got " + j.dump());
  };
  auto integral = [](const json& x) {
    return x.is_number_integer() || (x.is_number_float() && std::floor(x.get<double>()) == x.get<double>());
  };
  FieldValue v;
  switch (f.kind) {
    case FieldKind::flag:
      if (!j.is_boolean()) return fail("true or false");
      v = j.get<bool>();
      break;
    case FieldKind::integer:
      if (!integral(j)) return fail("an integer");
      if (j.is_number_unsigned() && j.get<std::uint64_t>() > std::uint64_t(INT64_MAX)) return fail("a smaller integer");
      v = j.is_number_float() ? std::int64_t(j.get<double>()) : j.get<std::int64_t>();
      break;
    case FieldKind::real:
      if (!j.is_number()) return fail("a number");
      v = j.get<double>();
      break;
    case FieldKind::text:
      if (!j.is_string()) return fail("a string");
      v = j.get<std::string>();
      break;
    case FieldKind::choice:
      if (!j.is_string()) return fail("a name (" + describe_range(f) + ")");
      try {
        v = parse_value(f, j.get<std::string>());
      } catch (const Error& e) {
        throw Error(StatusCode::invalid_input, where + ": " + e.what());
      }
      break;
    case FieldKind::color: {
      if (!j.is_array() || (j.size() != 3 && j.size() != 4)) return fail("[r, g, b] or [r, g, b, a] (0..255)");
      std::uint8_t ch[4] = {0, 0, 0, 255};
      for (std::size_t i = 0; i < j.size(); ++i) {
        if (!j[i].is_number_integer() || j[i].get<std::int64_t>() < 0 || j[i].get<std::int64_t>() > 255)
          return fail("[r, g, b] or [r, g, b, a] (0..255)");
        ch[i] = std::uint8_t(j[i].get<int>());
      }
      v = std::int64_t(pack_rgba(ch[0], ch[1], ch[2], ch[3]));
      break;
    }
    case FieldKind::optional_real:
      if (j.is_null()) v = std::optional<double>();
      else if (j.is_number()) v = std::optional<double>(j.get<double>());
      else return fail("a number or null");
      break;
    case FieldKind::integer_list: {
      if (!j.is_array()) return fail("a list of integers");
      std::vector<std::int64_t> list;
      for (const auto& x : j) {
        if (!x.is_number_integer()) return fail("a list of integers");
        list.push_back(x.get<std::int64_t>());
      }
      v = std::move(list);
      break;
    }
  }
  try {
    check_value(f, v);
  } catch (const Error& e) {
    throw Error(StatusCode::invalid_input, where + ": " + e.what());
  }
  return v;
}

void write_fields(const FieldList& table, const void* object, json& out) {
  if (!out.is_object()) out = json::object();
  for (const auto& f : table.fields()) out[f.key] = field_to_json(f, f.get(object));
}

void read_fields(const FieldList& table, const json& in, void* object, const std::string& where) {
  if (!in.is_object()) throw Error(StatusCode::invalid_input, where + ": expected a JSON object, got " + in.dump());
  // Everything converted and checked before anything is set: a bad key leaves the object as it was.
  std::vector<std::pair<const FieldInfo*, FieldValue>> values;
  for (const auto& f : table.fields())
    if (auto it = in.find(f.key); it != in.end()) values.emplace_back(&f, field_from_json(f, *it, where));
  for (auto& [f, v] : values) f->set(object, v);
}

}  // namespace tessera::io
