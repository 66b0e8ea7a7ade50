#pragma once
// Whole-model topology edges drawn over the shown parts: boundary edges (one element, orange) or
// T-joints (three or more elements, magenta). An edge shows when a shown shell has it.
#include "tessera/app/layers/mesh_overlay_layer.hpp"

namespace tessera::app {

enum class TopologyEdges { boundary, nonmanifold };

class TopologyEdgesLayer final : public MeshOverlayLayer {
 public:
  TopologyEdgesLayer(MeshDocument& doc, TopologyEdges which)
      : MeshOverlayLayer(which == TopologyEdges::boundary ? "boundary_edges" : "nonmanifold_edges", doc), which_(which) {}
  std::string label() const override { return which_ == TopologyEdges::boundary ? "boundary edges" : "T-joint edges"; }

 protected:
  void build(LayerBatches& out) override;

 private:
  TopologyEdges which_;
};

}  // namespace tessera::app
