#include "tessera/app/layers/remesh_before_layer.hpp"

#include <algorithm>
#include <set>
#include <utility>

namespace tessera::app {

void RemeshBeforeState::show(std::shared_ptr<const RemeshBefore> before, std::shared_ptr<const RemeshBefore> undone_one) {
  shown = std::move(before);
  undone = shown ? nullptr : std::move(undone_one);
  ++revision;
}

std::string RemeshBeforeLayer::label() const {
  if (const RemeshBefore* b = shown())
    return "part " + std::to_string(b->part_id) + " before the remesh (" + std::to_string(b->lines.segment_count()) + " edges)";
  if (state_->undone) return "part before the remesh (none: the remesh of part " + std::to_string(state_->undone->part_id) + " was undone)";
  return "part before the remesh (none yet)";
}

std::shared_ptr<const RemeshBefore> RemeshBeforeLayer::snapshot(const fe::FeModel& model, std::span<const std::int32_t> shells, std::int64_t part_id) {
  std::set<std::pair<std::int32_t, std::int32_t>> edges;
  for (std::int32_t s : shells) {
    const auto c = model.shell_corners(std::size_t(s));
    const int n = model.shell_corner_count(std::size_t(s));
    for (int k = 0; k < n; ++k) edges.insert(std::minmax(c[k], c[(k + 1) % n]));
  }
  auto before = std::make_shared<RemeshBefore>();
  LineData& lines = before->lines;
  if (!edges.empty()) lines.origin = model.node_position(std::size_t(edges.begin()->first));
  for (const auto& [a, b] : edges)
    lines.add(glm::vec3(model.node_position(std::size_t(a)) - lines.origin), glm::vec3(model.node_position(std::size_t(b)) - lines.origin),
              edge_color, edge_width_px);
  before->part_id = part_id;
  return before;
}

void RemeshBeforeLayer::set_part(const fe::FeModel& model, std::span<const std::int32_t> shells, std::int64_t part_id) {
  state_->show(snapshot(model, shells, part_id));
}

void RemeshBeforeLayer::build(LayerBatches& out) {
  if (const RemeshBefore* b = shown(); b && b->lines.segment_count()) out.lines.push_back(b->lines);
}

}  // namespace tessera::app
