#pragma once
// Feature lines and corners (fe/features, thesis §2.3): the edges and nodes the repair tools keep.
// Lines coloured by kind (crease green, boundary orange, part border blue, T-joint magenta; an
// edge of several kinds takes the first of T-joint, boundary, part border, crease), corners as
// white spheres. Shown parts only. Its settings are the detection parameters (fe::feature_fields),
// so the crease angle lives in the session; the Repair panel edits them and reads the counts.
#include <cstdint>
#include <utility>

#include "tessera/app/cached.hpp"
#include "tessera/app/layer.hpp"
#include "tessera/fe/features/features.hpp"

namespace tessera::app {

class MeshDocument;

class FeaturesLayer final : public Layer {
 public:
  explicit FeaturesLayer(MeshDocument& doc) : Layer("features"), doc_(doc) {}
  std::string label() const override { return "feature lines and corners"; }
  nlohmann::json settings() const override;
  void apply_settings(const nlohmann::json& s) override;
  /// Edit in place, then touch().
  fe::FeatureParams& params() { return params_; }
  const fe::FeatureParams& params() const { return params_; }
  /// Detection over the whole model for the current parameters (cached by model revision and
  /// this layer's settings).
  const fe::FeatureResult& require_features();

 protected:
  std::uint64_t source_revision() const override;
  void build(LayerBatches& out) override;

 private:
  MeshDocument& doc_;
  fe::FeatureParams params_;
  Cached<fe::FeatureResult, std::pair<std::uint64_t, std::uint64_t>> features_;
};

/// The colour of a feature edge of these FeatureEdgeKind bits.
Rgba feature_edge_color(std::uint8_t kinds);

}  // namespace tessera::app
