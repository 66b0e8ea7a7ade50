#include "molecule_tree.hpp"

#include <imgui.h>

#include <optional>

#include "param_widgets.hpp"
#include "tessera/app/layers/atom_layer.hpp"
#include "tessera/app/layers/cartoon_layer.hpp"
#include "tessera/app/layers/registry.hpp"
#include "tessera/app/layers/haptics_layer.hpp"
#include "tessera/app/layers/pathlines_layer.hpp"
#include "tessera/app/layers/solvent_filter_layer.hpp"
#include "tessera/app/layers/ses_layer.hpp"
#include "tessera/app/molecule_document.hpp"

namespace tessera::app {

namespace {

// Returns whether the representation changed.
bool atom_settings(GuiState& gui, MoleculeDocument& d, AtomLayer& layer, const std::string& key) {
  auto& r = layer.representation();
  bool changed = false;
  push_label_width("Radius scale");
  bool visible = layer.visible();
  if (ImGui::Checkbox("Visible", &visible)) layer.set_visible(visible);
  int style = int(r.style);
  const char* styles[] = {"spacefill", "sas", "stick", "ball_and_stick", "lines"};
  if (ImGui::Combo("Style", &style, styles, 5)) {
    r.style = AtomStyle(style);
    changed = true;
  }
  changed |= validated_input(gui, key + ".selection", "Selection", r.selection, [&](const std::string& text) {
    (void)d.require_selection(text);  // throws ParseError with the column
    r.selection = text;
  });
  const char* schemes[] = {"element", "chain", "residue_type", "secondary_structure", "b_factor", "charge", "index", "uniform", "per_atom (RMSF)"};
  int cs = int(r.color);  // mol::ColorScheme order
  if (ImGui::Combo("Colour", &cs, schemes, 9)) { r.color = mol::ColorScheme(cs); changed = true; }
  changed |= ImGui::SliderFloat("Radius scale", &r.radius_scale, 0.1f, 2.0f);
  note_item(gui, key + ".radius");
  if (r.style == AtomStyle::sas) changed |= ImGui::SliderFloat("Probe [\xc3\x85]", &r.probe_radius, 0.5f, 3.0f);
  ImGui::PopItemWidth();
  return changed;
}

}  // namespace

void draw_molecule_tree(GuiState& gui, MoleculeDocument& d, std::size_t doc_index) {
  LayerStack& layers = d.layers();
  const std::string prefix = doc_index ? "doc" + std::to_string(doc_index) + "." : std::string();
  std::optional<std::size_t> up, remove;
  std::size_t atom_index = 0, cartoon_index = 0, ses_index = 0, haptics_index = 0, pathlines_index = 0, filter_index = 0;  // item names count each kind on its own
  for (std::size_t i = 0; i < layers.size(); ++i) {
    Layer& layer = layers[i];
    auto* atoms = dynamic_cast<AtomLayer*>(&layer);
    auto* cartoon = dynamic_cast<CartoonLayer*>(&layer);
    auto* ses = dynamic_cast<SesLayer*>(&layer);
    auto* haptic = dynamic_cast<HapticsLayer*>(&layer);
    auto* paths = dynamic_cast<PathlinesLayer*>(&layer);
    auto* filter = dynamic_cast<SolventFilterLayer*>(&layer);
    if (!atoms && !cartoon && !ses && !haptic && !paths && !filter) continue;
    ImGui::PushID(int(i));
    const std::string key = prefix + (atoms     ? "rep" + std::to_string(atom_index++)
                                      : cartoon ? "cartoon" + std::to_string(cartoon_index++)
                                      : ses     ? "ses" + std::to_string(ses_index++)
                                      : filter  ? "filter" + std::to_string(filter_index++)
                                      : haptic  ? "haptics" + std::to_string(haptics_index++)
                                                : "pathlines" + std::to_string(pathlines_index++));
    // A fixed ID: the label shows style and selection, and changes when they do; the entry stays open.
    const bool open = atoms ? ImGui::TreeNodeEx("rep", ImGuiTreeNodeFlags_None, "%s: %s", to_string(atoms->representation().style),
                                                atoms->representation().selection.c_str())
                            : ImGui::TreeNodeEx("rep", ImGuiTreeNodeFlags_None, "%s", layer.label().c_str());
    note_item(gui, key);
    ImGui::SameLine();
    if (ImGui::SmallButton("^") && i > 0) up = i;  // layers are drawn in this order
    ImGui::SameLine();
    if (ImGui::SmallButton("x")) remove = i;
    if (open) {
      if (atoms && atom_settings(gui, d, *atoms, key)) atoms->touch();
      if (cartoon) draw_cartoon_settings(gui, *cartoon, key);
      if (ses) draw_ses_settings(gui, d, *ses, key);
      if (haptic) draw_haptics_settings(gui, d, *haptic, key);
      if (paths) draw_pathlines_settings(gui, d, *paths, key);
      if (filter) draw_solvent_filter_settings(gui, d, *filter, key);
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
  if (up) layers.move(*up, *up - 1);
  if (remove) layers.remove(*remove);
  if (ImGui::SmallButton("+ representation")) layers.add(make_molecule_layer("spacefill", d));
  // Each further button on the row only where it fits: the tree is narrow (a cut "+ cartoon" was
  // all that showed of the row before).
  auto same_line_if_fits = [](const char* label) {
    const float w = ImGui::CalcTextSize(label).x + 2 * ImGui::GetStyle().FramePadding.x;
    const float right = ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + w;
    if (right <= ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x) ImGui::SameLine();
  };
  same_line_if_fits("+ cartoon");
  if (ImGui::SmallButton("+ cartoon")) layers.add(make_molecule_layer("cartoon", d));
  note_item(gui, prefix + "add_cartoon");
  same_line_if_fits("+ SES");
  if (ImGui::SmallButton("+ SES")) layers.add(make_molecule_layer("ses", d));
  note_item(gui, prefix + "add_ses");
  same_line_if_fits("+ haptics");
  if (ImGui::SmallButton("+ haptics")) layers.add(make_molecule_layer("haptics", d));
  note_item(gui, prefix + "add_haptics");
  if (d.has_trajectory()) {  // pathlines follow solvent through the frames
    same_line_if_fits("+ pathlines");
    if (ImGui::SmallButton("+ pathlines")) layers.add(make_molecule_layer("pathlines", d));
    note_item(gui, prefix + "add_pathlines");
  }
  same_line_if_fits("+ solvent filter");
  if (ImGui::SmallButton("+ solvent filter")) layers.add(make_molecule_layer("solvent_filter", d));
  note_item(gui, prefix + "add_solvent_filter");
  if (auto* p = d.player()) ImGui::TextWrapped("trajectory %s: %zu frames", p->path().filename().string().c_str(), p->frame_count());
}

}  // namespace tessera::app
