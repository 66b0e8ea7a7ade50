#include "tessera/app/layers/warp_diagonals_layer.hpp"

#include "tessera/app/mesh_document.hpp"

namespace tessera::app {

void WarpDiagonalsLayer::build(LayerBatches& out) {
  const auto& shown = doc_.require_shown_shells();
  const auto& pos = doc_.require_geometry().positions;
  auto color = [](fe::WarpSeverity s) { return s == fe::WarpSeverity::beyond_limit ? pack_rgba(230, 20, 20) : pack_rgba(255, 220, 0); };
  LineData& lines = out.lines.emplace_back();
  lines.origin = doc_.origin();
  for (const auto& h : doc_.require_quality().warped) {
    if (!shown[std::size_t(h.shell)]) continue;  // a hidden part's diagonals do not float in empty space
    lines.add(pos[std::size_t(h.thick.nodes[0])], pos[std::size_t(h.thick.nodes[1])], color(h.thick.severity), 3.5f);
    lines.add(pos[std::size_t(h.thin.nodes[0])], pos[std::size_t(h.thin.nodes[1])], color(h.thin.severity), 1.5f);
  }
}

}  // namespace tessera::app
