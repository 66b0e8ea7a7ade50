// Repair panel: feature lines. The detection parameters are the features layer's settings (so
// they live in the session); editing them re-detects and redraws. Counts come from the layer.
#include <imgui.h>

#include "param_widgets.hpp"
#include "repair_sections.hpp"
#include "tessera/app/layers/features_layer.hpp"
#include "tessera/app/layers/registry.hpp"

namespace tessera::app {

/// The document's features layer, added (hidden) when it has none.
FeaturesLayer& features_layer(MeshDocument& doc) {
  if (auto* l = doc.layers().find_as<FeaturesLayer>()) return *l;
  Layer& l = doc.layers().add(make_mesh_layer("features", doc));
  l.set_visible(false);
  return static_cast<FeaturesLayer&>(l);
}

const fe::FeatureParams& repair_feature_params(MeshDocument& doc) { return features_layer(doc).params(); }

void draw_features_section(GuiState& gui, Workbench& wb, MeshDocument& doc) {
  FeaturesLayer& layer = features_layer(doc);
  bool shown = layer.visible();
  if (ImGui::Checkbox("Show feature lines and corners", &shown)) layer.set_visible(shown);
  note_item(gui, "repair.features.show");
  if (draw_fields(fe::feature_fields, layer.params())) layer.touch();
  note_item(gui, "repair.features.params");
  const fe::FeatureResult& f = layer.require_features();
  if (!f.status.ok()) {
    ImGui::TextWrapped("feature detection failed: %s", f.status.message.c_str());
    return;
  }
  ImGui::TextWrapped("%d lines, %d corners", f.line_count, f.corner_count);
  note_item(gui, "repair.features.counts");
  ImGui::TextWrapped("edges: %d crease, %d boundary, %d part border, %d T-joint; %d isolated kinks dropped", f.crease_edge_count,
                     f.boundary_edge_count, f.part_border_edge_count, f.t_joint_edge_count, f.isolated_crease_count);
  ImGui::PushTextWrapPos(0.0f);  // wraps at the column's edge (it was cut)
  ImGui::TextDisabled("green crease, orange boundary, blue part border, magenta T-joint; corners white");
  ImGui::PopTextWrapPos();
}

}  // namespace tessera::app
