// The cartoon layer's settings in the workspace tree: colours, per-frame secondary structure, the
// geometry table (level of detail first) and what the last build drew. Thin: it edits the
// layer's settings and touches it; the layer rebuilds on the next draw.
#include <imgui.h>

#include <array>
#include <string_view>

#include "molecule_tree.hpp"
#include "param_widgets.hpp"
#include "tessera/app/layers/cartoon_layer.hpp"

namespace tessera::app {

void draw_cartoon_settings(GuiState& gui, CartoonLayer& layer, const std::string& key) {
  auto& rep = layer.representation();
  auto& params = layer.params();
  bool changed = false;
  push_label_width("Segments per section");
  bool visible = layer.visible();
  if (ImGui::Checkbox("Visible", &visible)) layer.set_visible(visible);
  changed |= draw_field(cartoon_representation_fields, "color", rep);
  note_item(gui, key + ".color");
  if (rep.color == CartoonColorBy::secondary_structure)
    for (const char* k : {"helix_color", "sheet_color", "turn_color", "coil_color"}) changed |= draw_field(cartoon_representation_fields, k, rep);
  if (rep.color == CartoonColorBy::uniform) changed |= draw_field(cartoon_representation_fields, "uniform_color", rep);
  changed |= draw_field(cartoon_representation_fields, "recompute_per_frame", rep);
  note_item(gui, key + ".recompute");
  // Level of detail: the segment count drives the triangle count (and the build time) most.
  changed |= draw_field(mol::cartoon_fields, "segments_per_section", params);
  note_item(gui, key + ".segments");
  if (ImGui::TreeNode("Geometry")) {
    static constexpr std::array<std::string_view, 1> drawn_above = {"segments_per_section"};
    changed |= draw_fields(mol::cartoon_fields, params, drawn_above);
    ImGui::TreePop();
  }
  ImGui::PopItemWidth();
  const CartoonStats& s = layer.stats();
  if (!s.status.ok()) ImGui::TextColored(ImVec4(1, 0.35f, 0.3f, 1), "%s", s.status.message.c_str());
  ImGui::Text("%d pieces, %d chain breaks", s.pieces, s.chain_breaks);  // one line was cut by the panel edge
  ImGui::Text("%d flips corrected", s.flips_corrected);
  ImGui::Text("%d residues drawn, %d skipped", s.residues_drawn, s.residues_skipped);
  ImGui::Text("%zu triangles, built in %.1f ms", s.triangle_count, s.build_ms);
  note_item(gui, key + ".counts");
  if (rep.recompute_per_frame)
    ImGui::TextDisabled("DSSP cached for %zu of the last %zu frames", layer.secondary_structure_cache().size(),
                        layer.secondary_structure_cache().capacity());
  if (changed) layer.touch();
}

}  // namespace tessera::app
