#include "tessera/app/mesh_edits.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>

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

void replace_model(UndoStack& undo, MeshDocument& doc, std::shared_ptr<const fe::FeModel> after, std::string name) {
  const std::shared_ptr<fe::FeModel> model = doc.model_ptr();
  auto before = std::make_shared<const fe::FeModel>(*model);
  std::weak_ptr<fe::FeModel> weak = model;
  undo.push(UndoCommand{
      std::move(name),
      [weak, after] {
        if (auto m = weak.lock()) m->restore(*after);
      },
      [weak, before] {
        if (auto m = weak.lock()) m->restore(*before);
      }});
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
