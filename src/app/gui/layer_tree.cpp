// A document's layers in the workspace tree: tick to show, arrows to reorder, x to remove, and a
// menu of the registered types to add one. The node and each row's tick and buttons are named
// items, so scripted runs show and hide layers as a user does.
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

// The longest start of `text` that fits in `width` px with "..." after it (whole UTF-8 characters).
std::string fit_text(const std::string& text, float width) {
  if (ImGui::CalcTextSize(text.c_str()).x <= width) return text;
  std::size_t lo = 0, hi = text.size();  // a prefix of lo bytes fits, hi does not
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    if (ImGui::CalcTextSize((text.substr(0, mid) + "...").c_str()).x <= width) lo = mid;
    else hi = mid;
  }
  while (lo > 0 && (static_cast<unsigned char>(text[lo]) & 0xC0) == 0x80) --lo;
  return text.substr(0, lo) + "...";
}

void draw_rows(GuiState& gui, Document& doc, const std::string& key, const std::function<void(Layer&)>& details) {
  LayerStack& layers = doc.layers();
  auto* mesh = dynamic_cast<MeshDocument*>(&doc);
  auto* molecule = dynamic_cast<MoleculeDocument*>(&doc);
  std::optional<std::size_t> remove, up, down;
  const ImGuiStyle& style = ImGui::GetStyle();
  const char* buttons[] = {"^", "v", "x"};
  float buttons_w = 2 * style.ItemInnerSpacing.x;  // close together: the label has little room
  for (const char* b : buttons) buttons_w += ImGui::CalcTextSize(b).x + 2 * style.FramePadding.x;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    Layer& l = layers[i];
    const std::string id = key + "." + layer_item_id(layers, i);
    ImGui::PushID(int(i));
    bool shown = l.visible();
    if (ImGui::Checkbox("##shown", &shown)) l.set_visible(shown);
    note_item(gui, id + ".visible");
    ImGui::SameLine();
    // The buttons at the panel's right edge, the label cut with "..." before them: a long label
    // pushed them out of sight.
    const float buttons_x = ImGui::GetCursorPosX() + ImGui::GetContentRegionAvail().x - buttons_w;
    const float label_w = ImGui::GetContentRegionAvail().x - buttons_w - ImGui::GetFontSize() - 2 * style.FramePadding.x - style.ItemSpacing.x;
    const std::string label = l.label(), fitted = fit_text(label, std::max(0.0f, label_w));
    const bool open = ImGui::TreeNode("layer", "%s", fitted.c_str());
    if (fitted != label && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", label.c_str());
    ImGui::SameLine();
    ImGui::SetCursorPosX(std::max(ImGui::GetCursorPosX(), buttons_x));
    if (ImGui::SmallButton(buttons[0]) && i > 0) up = i;
    note_item(gui, id + ".up");
    ImGui::SameLine(0, style.ItemInnerSpacing.x);
    if (ImGui::SmallButton(buttons[1]) && i + 1 < layers.size()) down = i;
    note_item(gui, id + ".down");
    ImGui::SameLine(0, style.ItemInnerSpacing.x);
    if (ImGui::SmallButton(buttons[2])) remove = i;
    note_item(gui, id + ".remove");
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
