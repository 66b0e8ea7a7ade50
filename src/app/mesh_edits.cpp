#include "tessera/app/mesh_edits.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "tessera/app/layers/remesh_before_layer.hpp"

namespace tessera::app {

void move_nodes(UndoStack& undo, MeshDocument& doc, std::vector<std::int32_t> nodes, std::vector<glm::dvec3> positions,
                std::string name) {
  if (nodes.size() != positions.size()) throw std::out_of_range("move_nodes: nodes and positions differ in size");
  if (nodes.empty()) return;
  const std::shared_ptr<fe::FeModel> model = doc.model_ptr();
  auto before = std::make_shared<const fe::FeModel::NodeState>(model->node_state(nodes));  // validates indices
  auto after = std::make_shared<const std::pair<std::vector<std::int32_t>, std::vector<glm::dvec3>>>(std::move(nodes), std::move(positions));
  std::weak_ptr<fe::FeModel> weak = model;
  undo.push(UndoCommand{
      std::move(name),
      [weak, after] {
        if (auto m = weak.lock()) m->apply_node_moves(after->first, after->second);
      },
      [weak, before] {
        if (auto m = weak.lock()) m->restore_node_state(*before);
      }});
}

void replace_model(UndoStack& undo, MeshDocument& doc, std::shared_ptr<const fe::FeModel> after, std::string name,
                   std::function<void(bool applied)> also) {
  const std::shared_ptr<fe::FeModel> model = doc.model_ptr();
  auto before = std::make_shared<const fe::FeModel>(*model);
  std::weak_ptr<fe::FeModel> weak = model;
  undo.push(UndoCommand{
      std::move(name),
      [weak, after, also] {
        auto m = weak.lock();
        if (!m) return;
        m->restore(*after);
        if (also) also(true);
      },
      [weak, before, also] {
        auto m = weak.lock();
        if (!m) return;
        m->restore(*before);
        if (also) also(false);
      }});
}

RemeshBeforeLayer& replace_part_by_remesh(UndoStack& undo, MeshDocument& doc, std::shared_ptr<const fe::FeModel> after,
                                          std::span<const std::int32_t> old_shells, std::int32_t part, std::string name) {
  auto* layer = doc.layers().find_as<RemeshBeforeLayer>();
  if (!layer) layer = &static_cast<RemeshBeforeLayer&>(doc.layers().add(std::make_unique<RemeshBeforeLayer>(doc)));
  layer->set_visible(false);  // the layer tree shows it over the new mesh
  const fe::FeModel& m = doc.model();
  auto old_part = RemeshBeforeLayer::snapshot(m, old_shells, m.part(std::size_t(part)).id);
  // Weakly: a layer the user removed stays removed, and its entries do nothing.
  std::weak_ptr<RemeshBeforeState> state = layer->state();
  std::shared_ptr<const RemeshBefore> earlier = layer->state()->shown;
  replace_model(undo, doc, std::move(after), std::move(name), [state, old_part, earlier](bool applied) {
    if (auto s = state.lock()) s->show(applied ? old_part : earlier, old_part);
  });
  return *layer;
}

std::size_t translate_selection(UndoStack& undo, MeshDocument& doc, const glm::dvec3& offset) {
  const auto& m = doc.model();
  const auto& sel = doc.selection();
  std::vector<std::int32_t> nodes = sel.nodes;
  for (auto s : sel.shells) {
    const auto c = m.shell_corners(std::size_t(s));
    for (int k = 0; k < m.shell_corner_count(std::size_t(s)); ++k) nodes.push_back(c[k]);
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  if (nodes.empty() || offset == glm::dvec3(0.0)) return 0;
  std::vector<glm::dvec3> to;
  to.reserve(nodes.size());
  for (auto n : nodes) to.push_back(m.node_position(std::size_t(n)) + offset);
  const std::size_t count = nodes.size();
  move_nodes(undo, doc, std::move(nodes), std::move(to), "Move " + std::to_string(count) + " node" + (count == 1 ? "" : "s"));
  return count;
}

}  // namespace tessera::app
