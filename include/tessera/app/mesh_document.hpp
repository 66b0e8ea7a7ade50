#pragma once
// FE model or surface mesh in the viewport: shaded shells, element edges, colour by part.
#include <memory>

#include "tessera/app/document.hpp"
#include "tessera/fe/model.hpp"

namespace tessera::app {

enum class MeshColorBy { uniform, part };

struct MeshRepresentation {
  bool smooth = false;                         // false: flat shading per element
  bool show_edges = true;                      // element-edge overlay (quad edges, not diagonals)
  MeshColorBy color_by = MeshColorBy::part;
  Rgba color = pack_rgba(190, 195, 205);       // uniform colour
  Rgba edge_color = pack_rgba(20, 20, 25);
  float edge_width_px = 1.0f;
  std::vector<std::int64_t> hidden_parts;      // part ids (PIDs) not drawn
};

class MeshDocument final : public Document {
 public:
  explicit MeshDocument(std::shared_ptr<fe::FeModel> model);
  const char* kind() const override { return "mesh"; }
  Bounds bounds() const override { return model_->bounds(); }
  void draw(const render::Renderer& renderer, const render::FrameView& frame) override;
  void release_gpu() override;
  nlohmann::json settings() const override;
  void apply_settings(const nlohmann::json& s) override;
  std::string summary() const override;

  const fe::FeModel& model() const { return *model_; }
  std::shared_ptr<fe::FeModel> model_ptr() { return model_; }
  MeshRepresentation& representation() { return rep_; }
  void mark_dirty() { dirty_ = true; }  // after a model edit or a representation change

 private:
  void rebuild();
  std::shared_ptr<fe::FeModel> model_;
  MeshRepresentation rep_;
  bool dirty_ = true;
  std::unique_ptr<render::GpuMesh> mesh_;
  std::unique_ptr<render::GpuLines> edges_;
};

}  // namespace tessera::app
