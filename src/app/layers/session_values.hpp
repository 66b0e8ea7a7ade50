#pragma once
// Session values shared by the layers' settings (colours as [r, g, b, a]).
#include <nlohmann/json.hpp>

#include "tessera/core/color.hpp"

namespace tessera::app {

inline nlohmann::json rgba_json(Rgba c) { return nlohmann::json::array({red(c), green(c), blue(c), alpha(c)}); }

inline Rgba json_rgba(const nlohmann::json& j, Rgba fallback) {
  if (!j.is_array() || j.size() < 3) return fallback;
  return pack_rgba(j[0].get<std::uint8_t>(), j[1].get<std::uint8_t>(), j[2].get<std::uint8_t>(),
                   j.size() > 3 ? j[3].get<std::uint8_t>() : 255);
}

}  // namespace tessera::app
