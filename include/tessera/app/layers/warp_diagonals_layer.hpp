#pragma once
// Fig. 2.11: each quad warped beyond the target shows both diagonals, the split with the higher
// warping thick, the other thin; yellow within the hard limit, red beyond. Shown parts only.
#include "tessera/app/layer.hpp"

namespace tessera::app {

class MeshDocument;

class WarpDiagonalsLayer final : public Layer {
 public:
  explicit WarpDiagonalsLayer(MeshDocument& doc) : Layer("warp_diagonals"), doc_(doc) {}
  std::string label() const override { return "warped quad diagonals (Fig. 2.11)"; }
  nlohmann::json settings() const override { return nlohmann::json::object(); }
  void apply_settings(const nlohmann::json&) override {}

 protected:
  std::uint64_t source_revision() const override;
  void build(LayerBatches& out) override;

 private:
  MeshDocument& doc_;
};

}  // namespace tessera::app
