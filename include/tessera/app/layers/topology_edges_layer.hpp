#pragma once
// Whole-model topology edges drawn over the shown parts: boundary edges (one element, orange) or
// T-joints (three or more elements, magenta). An edge shows when a shown shell has it.
#include "tessera/app/layer.hpp"

namespace tessera::app {

class MeshDocument;

enum class TopologyEdges { boundary, nonmanifold };

class TopologyEdgesLayer final : public Layer {
 public:
  TopologyEdgesLayer(MeshDocument& doc, TopologyEdges which)
      : Layer(which == TopologyEdges::boundary ? "boundary_edges" : "nonmanifold_edges"), doc_(doc), which_(which) {}
  std::string label() const override { return which_ == TopologyEdges::boundary ? "boundary edges" : "T-joint edges"; }
  nlohmann::json settings() const override { return nlohmann::json::object(); }
  void apply_settings(const nlohmann::json&) override {}

 protected:
  std::uint64_t source_revision() const override;
  void build(LayerBatches& out) override;

 private:
  MeshDocument& doc_;
  TopologyEdges which_;
};

}  // namespace tessera::app
