#pragma once
// The shaded shells of an FE model with their element edges, coloured by part or one colour (or
// by the visible quality layer), selected elements in cyan and selected nodes as small spheres.
#include "tessera/app/layer.hpp"

namespace tessera::app {

class MeshDocument;

enum class MeshColorBy { uniform, part };
const char* to_string(MeshColorBy c);

struct MeshRepresentation {
  bool smooth = false;                         // false: flat shading per element
  bool show_edges = true;                      // element-edge overlay (quad edges, not diagonals)
  MeshColorBy color_by = MeshColorBy::part;    // when no quality layer is shown
  Rgba color = pack_rgba(190, 195, 205);       // uniform colour
  Rgba edge_color = pack_rgba(20, 20, 25);
  float edge_width_px = 1.0f;
};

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
