#include "tessera/app/layers/quality_layer.hpp"

#include "tessera/app/mesh_document.hpp"
#include "tessera/core/status.hpp"

namespace tessera::app {

using nlohmann::json;

std::string QualityLayer::label() const { return std::string("quality colours: ") + fe::metric_name(params_.metric); }

json QualityLayer::settings() const {
  return {{"metric", fe::metric_name(params_.metric)},
          {"range", params_.range_lo && params_.range_hi ? json{*params_.range_lo, *params_.range_hi} : json(nullptr)},
          {"highlight_failing", params_.highlight_failing}};
}

void QualityLayer::apply_settings(const json& s) {
  if (!s.is_object()) return;
  if (s.contains("metric")) {
    const auto name = s["metric"].get<std::string>();
    auto m = fe::metric_from_name(name);
    if (!m) throw Error(StatusCode::invalid_input, "session: unknown quality metric \"" + name + "\"");
    params_.metric = *m;
  }
  if (s.contains("range") && s["range"].is_array() && s["range"].size() == 2) {
    params_.range_lo = s["range"][0].get<double>();
    params_.range_hi = s["range"][1].get<double>();
  }
  params_.highlight_failing = s.value("highlight_failing", params_.highlight_failing);
  touch();
}

fe::QualityColorParams QualityLayer::color_params() const {
  auto p = fe::default_color_params(params_.metric);
  if (params_.range_lo) p.lo = *params_.range_lo;
  if (params_.range_hi) p.hi = *params_.range_hi;
  return p;
}

std::vector<Rgba> QualityLayer::element_colors() const {
  const auto& q = doc_.require_quality();
  std::vector<Rgba> out(doc_.model().shell_count());
  auto p = color_params();
  if (params_.highlight_failing) {
    p.hard_fail = q.quality.field.hard_fail.data();
    p.fail_mask = fe::metric_bit(params_.metric);
  }
  fe::quality_colors(q.quality.field[params_.metric], p, out);
  return out;
}

}  // namespace tessera::app
