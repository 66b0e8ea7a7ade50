#include "tessera/app/layers/quality_layer.hpp"

#include "tessera/app/mesh_document.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/params_json.hpp"

namespace tessera::app {

using nlohmann::json;

std::string QualityLayer::label() const { return std::string("quality colours: ") + fe::metric_name(params_.metric); }

json QualityLayer::settings() const { return io::write_fields(quality_layer_fields, params_); }

void QualityLayer::apply_settings(const json& s) {
  if (!s.is_object()) return;
  QualitySettings p = params_;
  io::read_fields(quality_layer_fields, s, p, "session: mesh");
  if (auto r = s.find("range"); r != s.end() && r->is_array() && r->size() == 2) {  // sessions before range_lo/range_hi
    p.range_lo = (*r)[0].get<double>();
    p.range_hi = (*r)[1].get<double>();
  }
  params_ = p;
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
