#include "tessera/app/layers/holes_layer.hpp"

#include "tessera/app/mesh_document.hpp"
#include "tessera/io/params_json.hpp"

namespace tessera::app {

nlohmann::json HolesLayer::settings() const { return io::write_fields(fe::hole_fields, params_); }

void HolesLayer::apply_settings(const nlohmann::json& s) {
  if (!s.is_object()) return;
  fe::HoleParams p = params_;
  io::read_fields(fe::hole_fields, s, p, "session: mesh");
  params_ = p;
  touch();
}

std::uint64_t HolesLayer::source_revision() const { return doc_.revision(); }

const fe::HoleResult& HolesLayer::require_holes() {
  return holes_.require({doc_.model().revision(), settings_revision()}, [&] { return fe::detect_holes(doc_.model(), params_); });
}

void HolesLayer::set_highlight(int loop) {
  if (loop == highlight_) return;
  highlight_ = loop;
  touch();
}

Rgba loop_class_color(fe::LoopClass c) {
  switch (c) {
    case fe::LoopClass::hole: return pack_rgba(230, 30, 30);
    case fe::LoopClass::outer_boundary: return pack_rgba(110, 130, 170);
    case fe::LoopClass::open_chain: return pack_rgba(240, 200, 0);
    default: return pack_rgba(120, 20, 20);
  }
}

void HolesLayer::build(LayerBatches& out) {
  const fe::HoleResult& r = require_holes();
  const auto& g = doc_.require_geometry();
  LineData& lines = out.lines.emplace_back();
  lines.origin = doc_.origin();
  for (std::size_t l = 0; l < r.loops.size(); ++l) {
    const auto& loop = r.loops[l];
    const bool lit = int(l) == highlight_;
    const Rgba color = lit ? pack_rgba(255, 255, 255) : loop_class_color(loop.kind);
    const std::size_t n = loop.nodes.size(), edges = loop.closed ? n : n - 1;
    for (std::size_t e = 0; e < edges; ++e) {
      const auto a = std::uint32_t(loop.nodes[e]), b = std::uint32_t(loop.nodes[(e + 1) % n]);
      if (!g.has_edge(a, b)) continue;  // a hidden part's loops do not float in empty space
      lines.add(g.positions[a], g.positions[b], color, lit ? 6.0f : 4.0f);
    }
  }
  // The picked loop's nodes as white spheres: seen even where the surface hides its edges.
  if (highlight_ < 0 || std::size_t(highlight_) >= r.loops.size()) return;
  SphereData& marks = out.spheres.emplace_back();
  marks.origin = doc_.origin();
  const float radius = float(0.25 * (g.mean_edge_length > 0 ? g.mean_edge_length : 1.0));
  for (std::int32_t v : r.loops[std::size_t(highlight_)].nodes)
    if (std::size_t(v) < g.positions.size()) {
      marks.center_radius.push_back(glm::vec4(g.positions[std::size_t(v)], radius));
      marks.colors.push_back(pack_rgba(255, 255, 255));
    }
}

}  // namespace tessera::app
