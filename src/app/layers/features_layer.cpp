#include "tessera/app/layers/features_layer.hpp"

#include "tessera/app/mesh_document.hpp"
#include "tessera/io/params_json.hpp"

namespace tessera::app {

nlohmann::json FeaturesLayer::settings() const { return io::write_fields(fe::feature_fields, params_); }

void FeaturesLayer::apply_settings(const nlohmann::json& s) {
  if (!s.is_object()) return;
  fe::FeatureParams p = params_;
  io::read_fields(fe::feature_fields, s, p, "session: mesh");
  params_ = p;
  touch();
}

std::uint64_t FeaturesLayer::source_revision() const { return doc_.revision(); }

const fe::FeatureResult& FeaturesLayer::require_features() {
  return features_.require({doc_.model().revision(), settings_revision()}, [&] { return fe::detect_features(doc_.model(), params_); });
}

Rgba feature_edge_color(std::uint8_t kinds) {
  if (kinds & fe::feature_t_joint) return pack_rgba(220, 0, 220);
  if (kinds & fe::feature_boundary) return pack_rgba(255, 140, 0);
  if (kinds & fe::feature_part_border) return pack_rgba(40, 110, 255);
  return pack_rgba(0, 200, 60);
}

void FeaturesLayer::build(LayerBatches& out) {
  const fe::FeatureResult& f = require_features();
  const auto& g = doc_.require_geometry();
  LineData& lines = out.lines.emplace_back();
  lines.origin = doc_.origin();
  std::vector<std::uint8_t> drawn(g.positions.size(), 0);
  for (std::size_t e = 0; e < f.feature_edges.size(); ++e) {
    const auto a = std::uint32_t(f.feature_edges[e][0]), b = std::uint32_t(f.feature_edges[e][1]);
    if (!g.has_edge(a, b)) continue;  // a hidden part's lines do not float in empty space
    lines.add(g.positions[a], g.positions[b], feature_edge_color(f.feature_edge_kinds[e]), 3.0f);
    drawn[a] = drawn[b] = 1;
  }
  SphereData& corners = out.spheres.emplace_back();
  corners.origin = doc_.origin();
  const float radius = float(0.2 * (g.mean_edge_length > 0 ? g.mean_edge_length : 1.0));
  for (auto c : f.corner_nodes)
    if (drawn[std::size_t(c)]) {
      corners.center_radius.push_back(glm::vec4(g.positions[std::size_t(c)], radius));
      corners.colors.push_back(pack_rgba(255, 255, 255));
    }
}

}  // namespace tessera::app
