#pragma once
// ImGui widgets drawn from a field table (core/params.hpp): the label is the key in words with
// its unit, the help line is the tooltip, numbers are clamped to the field's range. A panel draws
// one field where it needs a custom layout, or the whole table.
#include <span>
#include <string_view>

#include "tessera/core/params.hpp"

namespace tessera::app {

/// PushItemWidth that leaves room for the longest label beside it (pop with ImGui::PopItemWidth):
/// "Selectic" and "Radius s" were cut by the panel edge.
void push_label_width(const char* longest);

/// "radius_scale" -> "Radius scale", "probe_radius" with unit "Å" -> "Probe radius [Å]".
std::string field_label(const FieldInfo& field);

/// Draws one field of `object` (the table's struct); returns whether the user changed it.
/// `table` (optional) gives the default an optional field returns to when "auto"/"off" is cleared.
bool draw_field(const FieldInfo& field, void* object, const FieldList* table = nullptr);
/// Every field of the table, in table order, but those whose key is in `skip` (set elsewhere in
/// the panel); returns whether any changed.
bool draw_fields(const FieldList& table, void* object, std::span<const std::string_view> skip = {});

template <class S>
bool draw_field(const FieldTable<S>& table, std::string_view key, S& object) {
  const FieldInfo* f = table.find(key);
  return f && draw_field(*f, &object, &table);
}
template <class S>
bool draw_fields(const FieldTable<S>& table, S& object, std::span<const std::string_view> skip = {}) {
  return draw_fields(static_cast<const FieldList&>(table), &object, skip);
}

}  // namespace tessera::app
