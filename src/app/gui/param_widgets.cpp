#include "param_widgets.hpp"

#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <string>

#include "tessera/core/status.hpp"

namespace tessera::app {
namespace {

// Sliders over a span this wide would be unusable; such fields get a drag box instead.
constexpr double slider_span_max = 1e4;

bool draw_real(const FieldInfo& f, const char* label, double& v) {
  if (f.range.bounded() && f.range.hi - f.range.lo <= slider_span_max) {
    float x = float(v);
    const bool log = f.range.lo > 0 && f.range.hi / f.range.lo >= 100;  // 0.01 .. 10: each decade the same width
    if (!ImGui::SliderFloat(label, &x, float(f.range.lo), float(f.range.hi), "%.3g",
                            log ? ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp : ImGuiSliderFlags_AlwaysClamp))
      return false;
    v = double(x);
    return true;
  }
  if (!ImGui::InputDouble(label, &v, 0.0, 0.0, "%.6g")) return false;
  v = std::clamp(v, f.range.lo, f.range.hi);
  return true;
}

// `fallback`: the value an optional field takes when its box is cleared; `none_is_off`: the
// field has a value by default, so none turns something off rather than choosing automatically.
bool draw_value(const FieldInfo& f, const char* label, FieldValue& value, double fallback, bool none_is_off) {
  switch (f.kind) {
    case FieldKind::flag: return ImGui::Checkbox(label, &std::get<bool>(value));
    case FieldKind::integer: {
      auto& v = std::get<std::int64_t>(value);
      const std::int64_t lo = std::isfinite(f.range.lo) ? std::int64_t(std::max(f.range.lo, f.limits.lo)) : std::int64_t(f.limits.lo);
      const std::int64_t hi = std::isfinite(f.range.hi) ? std::int64_t(std::min(f.range.hi, f.limits.hi)) : std::int64_t(f.limits.hi);
      if (!ImGui::InputScalar(label, ImGuiDataType_S64, &v)) return false;
      v = std::clamp(v, lo, hi);
      return true;
    }
    case FieldKind::real: return draw_real(f, label, std::get<double>(value));
    case FieldKind::text: {
      auto& s = std::get<std::string>(value);
      char buf[512];
      std::snprintf(buf, sizeof buf, "%s", s.c_str());
      // Applied on Enter: a selection half typed would not parse.
      if (!ImGui::InputText(label, buf, sizeof buf, ImGuiInputTextFlags_EnterReturnsTrue)) return false;
      s = buf;
      return true;
    }
    case FieldKind::choice: {
      int v = int(std::get<std::int64_t>(value));
      if (!ImGui::Combo(label, &v, [](void* data, int i, const char** out) {
            *out = static_cast<const FieldInfo*>(data)->choices.name(i);
            return true;
          }, const_cast<FieldInfo*>(&f), f.choices.count))
        return false;
      value = std::int64_t(v);
      return true;
    }
    case FieldKind::color: {
      const Rgba c = Rgba(std::get<std::int64_t>(value));
      float rgba[4] = {red(c) / 255.0f, green(c) / 255.0f, blue(c) / 255.0f, alpha(c) / 255.0f};
      if (!ImGui::ColorEdit4(label, rgba, ImGuiColorEditFlags_AlphaBar)) return false;
      value = std::int64_t(pack_rgbaf(rgba[0], rgba[1], rgba[2], rgba[3]));
      return true;
    }
    case FieldKind::optional_real: {
      auto& o = std::get<std::optional<double>>(value);
      bool automatic = !o;
      ImGui::PushID(label);
      bool changed = ImGui::Checkbox(none_is_off ? "off" : "auto", &automatic);
      ImGui::PopID();
      if (changed) o = automatic ? std::optional<double>() : std::optional<double>(fallback);
      if (o) {
        ImGui::SameLine();
        double v = *o;
        if (draw_real(f, label, v)) {
          o = v;
          changed = true;
        }
      } else {
        ImGui::SameLine();
        const char* end = std::strstr(label, "##");  // the ID part is not text
        ImGui::TextUnformatted(label, end);
      }
      return changed;
    }
    case FieldKind::integer_list: {
      std::string text = format_value(f, value);
      char buf[512];
      std::snprintf(buf, sizeof buf, "%s", text.c_str());
      if (!ImGui::InputText(label, buf, sizeof buf, ImGuiInputTextFlags_EnterReturnsTrue)) return false;
      try {
        value = parse_value(f, buf);
      } catch (const Error&) {
        return false;  // not a list of integers: keep what was there
      }
      return true;
    }
  }
  return false;
}

}  // namespace

void push_label_width(const char* longest) {
  ImGui::PushItemWidth(-(ImGui::CalcTextSize(longest).x + ImGui::GetStyle().ItemInnerSpacing.x + 2));
}

std::string field_label(const FieldInfo& f) {
  std::string s = f.key;
  std::replace(s.begin(), s.end(), '_', ' ');
  if (!s.empty()) s[0] = char(std::toupper(static_cast<unsigned char>(s[0])));
  if (*f.unit) s += std::string(" [") + f.unit + "]";
  return s;
}

bool draw_field(const FieldInfo& f, void* object, const FieldList* table) {
  FieldValue value = f.get(object);
  const std::string label = field_label(f) + "##" + f.key;
  double fallback = std::isfinite(f.range.lo) ? f.range.lo : 0.0;
  bool none_is_off = false;
  if (table && f.kind == FieldKind::optional_real)
    if (const auto d = std::get<std::optional<double>>(table->default_value(f))) fallback = *d, none_is_off = true;
  const bool changed = draw_value(f, label.c_str(), value, fallback, none_is_off);
  if (*f.help && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", f.help);
  if (!changed) return false;
  try {
    check_value(f, value);
  } catch (const Error&) {
    return false;  // the widgets clamp; anything else outside the range is not applied
  }
  f.set(object, value);
  return true;
}

bool draw_fields(const FieldList& table, void* object, std::span<const std::string_view> skip) {
  bool changed = false;
  for (const FieldInfo& f : table.fields())
    if (std::find(skip.begin(), skip.end(), std::string_view(f.key)) == skip.end()) changed |= draw_field(f, object, &table);
  return changed;
}

}  // namespace tessera::app
