// A document's layers in the workspace tree: tick to show, arrows to reorder, x to remove, and a
// menu of the registered types to add one. The node and each row's tick are named items, so
// scripted runs show and hide layers as a user does.
#include <imgui.h>

#include <algorithm>
#include <string>

#include "tessera/app/layers/registry.hpp"
#include "tessera/app/mesh_document.hpp"
#include "tessera/app/molecule_document.hpp"
#include "tessera/app/panels.hpp"

namespace tessera::app {

namespace {

// The layer's type names it; a second layer of the same type gets ".2", so an id stays put when
// layers of other types are added, moved or removed. Spaces would split the items file's columns.
std::string layer_item_id(const LayerStack& layers, std::size_t i) {
  std::string id = layers[i].type();
  std::replace(id.begin(), id.end(), ' ', '_');
  int same = 1;
  for (std::size_t j = 0; j < i; ++j) same += layers[j].type() == layers[i].type();
  return same > 1 ? id + "." + std::to_string(same) : id;
}

void draw_rows(GuiState& gui, Document& doc, const std::string& key, const std::function<void(Layer&)>& details) {
  LayerStack& layers = doc.layers();
  auto* mesh = dynamic_cast<MeshDocument*>(&doc);
  auto* molecule = dynamic_cast<MoleculeDocument*>(&doc);
  std::optional<std::size_t> remove, up, down;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    Layer& l = layers[i];
    ImGui::PushID(int(i));
    bool shown = l.visible();
    if (ImGui::Checkbox("##shown", &shown)) l.set_visible(shown);
    note_item(gui, key + "." + layer_item_id(layers, i) + ".visible");
    ImGui::SameLine();
    const bool open = ImGui::TreeNode("layer", "%s", l.label().c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("^") && i > 0) up = i;
    ImGui::SameLine();
    if (ImGui::SmallButton("v") && i + 1 < layers.size()) down = i;
    ImGui::SameLine();
    if (ImGui::SmallButton("x")) remove = i;
    if (open) {
      details(l);
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
  if (up) layers.move(*up, *up - 1);
  if (down) layers.move(*down, *down + 1);
  if (remove) layers.remove(*remove);
  if (ImGui::BeginCombo("##add", "+ layer")) {
    const auto& types = mesh ? mesh_layer_types() : molecule_layer_types();
    for (const auto& t : types)
      if (ImGui::Selectable(t.label)) {
        if (mesh) layers.add(make_mesh_layer(t.type, *mesh));
        else if (molecule) layers.add(make_molecule_layer(t.type, *molecule));
      }
    ImGui::EndCombo();
  }
}

}  // namespace

void draw_layer_stack(GuiState& gui, Document& doc, const std::string& key, const std::function<void(Layer&)>& details) {
  const std::size_t n = doc.layers().size();
  const bool open = ImGui::TreeNodeEx("layers", ImGuiTreeNodeFlags_None, "%zu %s", n, n == 1 ? "layer" : "layers");
  note_item(gui, key);
  if (!open) return;
  draw_rows(gui, doc, key, details);
  ImGui::TreePop();
}

}  // namespace tessera::app
