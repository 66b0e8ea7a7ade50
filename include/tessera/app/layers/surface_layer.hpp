#pragma once
// The shaded shells of an FE model with their element edges, coloured by part or one colour (or
// by the visible quality layer), selected elements in cyan and selected nodes as small spheres.
#include "tessera/app/layer.hpp"
#include "tessera/app/mesh_representation.hpp"

namespace tessera::app {

class MeshDocument;

class SurfaceLayer final : public Layer {
 public:
  explicit SurfaceLayer(MeshDocument& doc) : Layer("surface"), doc_(doc) {}
  std::string label() const override { return "surface"; }
  nlohmann::json settings() const override;
  void apply_settings(const nlohmann::json& s) override;
  MeshRepresentation& representation() { return rep_; }
  const MeshRepresentation& representation() const { return rep_; }
  /// Its own element colours (part or uniform), one per shell.
  std::vector<Rgba> element_colors() const;

 protected:
  std::uint64_t source_revision() const override;
  void build(LayerBatches& out) override;

 private:
  MeshDocument& doc_;
  MeshRepresentation rep_;
};

}  // namespace tessera::app
