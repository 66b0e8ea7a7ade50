#pragma once
// Quality colours (thesis §2.1.2): when shown, the surface takes its element colours from one
// metric on a ramp (good end bright), elements beyond a hard limit in red. It draws nothing of its
// own: like a Polyscope colour quantity it colours the structure it belongs to.
#include <optional>

#include "tessera/app/layer.hpp"
#include "tessera/core/params.hpp"
#include "tessera/fe/quality/quality_colors.hpp"

namespace tessera::app {

class MeshDocument;

struct QualitySettings {
  fe::Metric metric = fe::Metric::warping;     // the metric coloured
  std::optional<double> range_lo, range_hi;    // colour range; default per metric
  bool highlight_failing = true;               // elements beyond a hard limit of `metric` in red
};

inline const FieldTable<QualitySettings> quality_layer_fields{
    "quality_layer", "Quality colours of a mesh document (keys of its session entry)", {
    choice_field<&QualitySettings::metric>("metric", choices<fe::Metric, fe::metric_count, fe::metric_name>(), "quality metric coloured"),
    field<&QualitySettings::range_lo>("range_lo", "", "colour ramp start (none: the metric's default)"),
    field<&QualitySettings::range_hi>("range_hi", "", "colour ramp end (none: the metric's default)"),
    field<&QualitySettings::highlight_failing>("highlight_failing", "", "elements beyond a hard limit of the metric in red"),
}};

class QualityLayer final : public Layer {
 public:
  explicit QualityLayer(MeshDocument& doc) : Layer("quality"), doc_(doc) {}
  std::string label() const override;
  nlohmann::json settings() const override;
  void apply_settings(const nlohmann::json& s) override;
  QualitySettings& params() { return params_; }
  const QualitySettings& params() const { return params_; }
  fe::QualityColorParams color_params() const;  // the metric ramp in effect
  std::vector<Rgba> element_colors() const;     // one per shell

 protected:
  std::uint64_t source_revision() const override { return 0; }
  void build(LayerBatches&) override {}

 private:
  MeshDocument& doc_;
  QualitySettings params_;
};

}  // namespace tessera::app
