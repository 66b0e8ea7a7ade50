#include "tessera/app/layers/topology_edges_layer.hpp"

#include "tessera/app/mesh_document.hpp"

namespace tessera::app {

void TopologyEdgesLayer::build(LayerBatches& out) {
  const auto& topo = doc_.require_topology();
  const auto& g = doc_.require_geometry();
  const bool boundary = which_ == TopologyEdges::boundary;
  const auto& edges = boundary ? topo.boundary_edges : topo.nonmanifold_edge_list;
  const Rgba color = boundary ? pack_rgba(255, 140, 0) : pack_rgba(220, 0, 220);
  LineData& lines = out.lines.emplace_back();
  lines.origin = doc_.origin();
  for (const auto& e : edges) {
    const auto a = std::uint32_t(e[0]), b = std::uint32_t(e[1]);
    if (g.has_edge(a, b)) lines.add(g.positions[a], g.positions[b], color, 3.0f);
  }
}

}  // namespace tessera::app
