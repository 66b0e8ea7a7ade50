#pragma once
// Fig. 2.11: each quad warped beyond the target shows both diagonals, the split with the higher
// warping thick, the other thin; yellow within the hard limit, red beyond. Shown parts only.
#include "tessera/app/layers/mesh_overlay_layer.hpp"

namespace tessera::app {

class WarpDiagonalsLayer final : public MeshOverlayLayer {
 public:
  explicit WarpDiagonalsLayer(MeshDocument& doc) : MeshOverlayLayer("warp_diagonals", doc) {}
  std::string label() const override { return "warped quad diagonals (Fig. 2.11)"; }

 protected:
  void build(LayerBatches& out) override;
};

}  // namespace tessera::app
