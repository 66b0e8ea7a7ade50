// A document's layers in the workspace tree: tick to show, arrows to reorder, x to remove, and a
// menu of the registered types to add one.
#include <imgui.h>

#include "tessera/app/layers/registry.hpp"
#include "tessera/app/mesh_document.hpp"
#include "tessera/app/molecule_document.hpp"
#include "tessera/app/panels.hpp"

namespace tessera::app {

void draw_layer_stack(Document& doc, const std::function<void(Layer&)>& details) {
  LayerStack& layers = doc.layers();
  auto* mesh = dynamic_cast<MeshDocument*>(&doc);
  auto* molecule = dynamic_cast<MoleculeDocument*>(&doc);
  std::optional<std::size_t> remove, up, down;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    Layer& l = layers[i];
    ImGui::PushID(int(i));
    bool shown = l.visible();
    if (ImGui::Checkbox("##shown", &shown)) l.set_visible(shown);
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

}  // namespace tessera::app
