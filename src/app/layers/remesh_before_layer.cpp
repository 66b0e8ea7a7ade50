#include "tessera/app/layers/remesh_before_layer.hpp"

#include <algorithm>
#include <set>
#include <utility>

namespace tessera::app {

std::string RemeshBeforeLayer::label() const {
  if (!part_id_) return "part before the remesh (none yet)";
  return "part " + std::to_string(part_id_) + " before the remesh (" + std::to_string(edge_count()) + " edges)";
}

void RemeshBeforeLayer::set_part(const fe::FeModel& model, std::span<const std::int32_t> shells, std::int64_t part_id) {
  std::set<std::pair<std::int32_t, std::int32_t>> edges;
  for (std::int32_t s : shells) {
    const auto c = model.shell_corners(std::size_t(s));
    const int n = model.shell_corner_count(std::size_t(s));
    for (int k = 0; k < n; ++k) edges.insert(std::minmax(c[k], c[(k + 1) % n]));
  }
  lines_ = LineData{};
  if (!edges.empty()) lines_.origin = model.node_position(std::size_t(edges.begin()->first));
  for (const auto& [a, b] : edges)
    lines_.add(glm::vec3(model.node_position(std::size_t(a)) - lines_.origin), glm::vec3(model.node_position(std::size_t(b)) - lines_.origin),
               edge_color, edge_width_px);
  part_id_ = part_id;
  ++revision_;
}

void RemeshBeforeLayer::build(LayerBatches& out) {
  if (lines_.segment_count()) out.lines.push_back(lines_);
}

}  // namespace tessera::app
