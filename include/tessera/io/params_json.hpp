#pragma once
// Session JSON of a field table (core/params.hpp): every field written under its key, and read
// back validated — a wrong type, an unknown choice name or a value outside the field's range
// throws Error(invalid_input) naming `where` and the key. Reading takes only the keys present
// (the others keep their value) and changes nothing when any field is bad. Keys the table does
// not know are left alone: the caller keeps the loaded object and writes known keys over it.
#include <nlohmann/json.hpp>
#include <string>

#include "tessera/core/params.hpp"

namespace tessera::io {

nlohmann::json field_to_json(const FieldInfo& field, const FieldValue& value);
/// Converted and checked; throws Error(invalid_input) "where: \"key\" ...".
FieldValue field_from_json(const FieldInfo& field, const nlohmann::json& value, const std::string& where);

void write_fields(const FieldList& table, const void* object, nlohmann::json& out);
void read_fields(const FieldList& table, const nlohmann::json& in, void* object, const std::string& where);

template <class S>
void write_fields(const FieldTable<S>& table, const S& object, nlohmann::json& out) {
  write_fields(static_cast<const FieldList&>(table), &object, out);
}
template <class S>
nlohmann::json write_fields(const FieldTable<S>& table, const S& object) {
  nlohmann::json out = nlohmann::json::object();
  write_fields(table, object, out);
  return out;
}
template <class S>
void read_fields(const FieldTable<S>& table, const nlohmann::json& in, S& object, const std::string& where = "session") {
  read_fields(static_cast<const FieldList&>(table), in, &object, where);
}

}  // namespace tessera::io
