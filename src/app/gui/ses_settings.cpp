// The SES layer's settings in the workspace tree: selection, probe, colour, cavities, the
// trajectory motion threshold, and what the last build measured. Thin: it edits the layer's
// settings and touches it; the layer builds the surface again on the next draw.
#include <imgui.h>

#include "molecule_tree.hpp"
#include "param_widgets.hpp"
#include "tessera/app/layers/ses_layer.hpp"
#include "tessera/app/molecule_document.hpp"

namespace tessera::app {

void draw_ses_settings(GuiState& gui, MoleculeDocument& doc, SesLayer& layer, const std::string& key) {
  auto& rep = layer.representation();
  auto& params = layer.params();
  bool changed = false;
  push_label_width("Motion threshold");
  bool visible = layer.visible();
  if (ImGui::Checkbox("Visible", &visible)) layer.set_visible(visible);
  changed |= validated_input(gui, key + ".selection", "Selection", rep.selection, [&](const std::string& text) {
    (void)doc.require_selection(text);  // throws ParseError with the column
    rep.selection = text;
  });
  changed |= draw_field(mol::reduced_surface_fields, "probe_radius", params);
  note_item(gui, key + ".probe");
  changed |= draw_field(ses_representation_fields, "color", rep);
  note_item(gui, key + ".color");
  if (rep.color == mol::ColorScheme::uniform) changed |= draw_field(ses_representation_fields, "uniform_color", rep);
  changed |= draw_field(ses_representation_fields, "show_cavities", rep);
  note_item(gui, key + ".cavities");
  if (doc.has_trajectory()) {
    changed |= draw_field(ses_representation_fields, "motion_threshold", rep);
    note_item(gui, key + ".threshold");
  }
  ImGui::PopItemWidth();
  const SesStats& s = layer.stats();
  if (!s.status.ok()) ImGui::TextColored(ImVec4(1, 0.35f, 0.3f, 1), "%s", s.status.message.c_str());
  // Wrapped: the tree is narrow and these lines are long.
  ImGui::TextWrapped("area %.1f \xc3\x85\xc2\xb2, volume %.1f \xc3\x85\xc2\xb3", s.area, s.volume);
  if (s.cavities)
    ImGui::TextWrapped("%d cavities; outer surface %.1f \xc3\x85\xc2\xb2, %.1f \xc3\x85\xc2\xb3", s.cavities, s.outer_area, s.outer_volume);
  ImGui::TextWrapped("%zu convex, %zu tori, %zu concave (%d cut by other probes)", s.convex, s.tori, s.concave, s.singular);
  ImGui::TextWrapped("%zu atoms, built in %.1f ms, %.2f MB to the GPU", s.atoms, s.build_ms, double(s.gpu_bytes) / 1e6);
  note_item(gui, key + ".counts");
  if (doc.has_trajectory())
    ImGui::TextWrapped("%zu piecewise updates, %zu rebuilds; last frame %d atoms moved", s.piecewise_updates, s.rebuilds,
                       s.moved_atoms);
  if (changed) layer.touch();
}

}  // namespace tessera::app
