// The Workspace panel: the FE / Molecular switch and the tree of the workspace's documents, a mesh
// with its Save buttons, display settings, layers and parts, a molecule with its representations.
// The trajectory drop targets (molecule rows) are recorded here.
#include <imgui.h>

#include <algorithm>

#include "file_actions.hpp"
#include "tessera/app/layers/atom_layer.hpp"
#include "tessera/app/layers/quality_layer.hpp"
#include "tessera/app/layers/registry.hpp"
#include "tessera/app/layers/surface_layer.hpp"
#include "tessera/app/mesh_document.hpp"
#include "tessera/app/molecule_document.hpp"

namespace tessera::app {

namespace {

std::string plural(std::size_t n, const std::string& word) { return std::to_string(n) + " " + word + (n == 1 ? "" : "s"); }

// Widgets leave room for their label: "Selectic" and "Radius s" were cut by the panel edge.
void push_label_width(const char* longest) {
  ImGui::PushItemWidth(-(ImGui::CalcTextSize(longest).x + ImGui::GetStyle().ItemInnerSpacing.x + 2));
}

void mesh_tree(Workbench& wb, GuiState& gui, MeshDocument& d, std::size_t doc_index) {
  auto& rep = d.surface().representation();
  const std::string doc_key = doc_index ? "doc" + std::to_string(doc_index) + "." : std::string();  // item names
  bool changed = false;
  // Save first: with many parts the list below runs past the fold.
  if (ImGui::SmallButton(d.modified() ? "Save *" : "Save")) save_mesh(wb, gui, d, d.path);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("write %s (untouched cards kept as they were)", d.path.filename().string().c_str());
  note_item(gui, doc_key + "mesh.save");
  ImGui::SameLine();
  if (ImGui::SmallButton("Save as...")) {
    const auto& docs = wb.workspace(WorkspaceKind::fe).documents;
    for (std::size_t i = 0; i < docs.size(); ++i)
      if (docs[i].get() == &d)
        gui.browser = {.open = true, .save_mode = true, .save_document = i, .dir = d.path.parent_path(), .filename = d.path.filename().string()};
  }
  push_label_width("Colour by");
  const char* shading[] = {"flat", "smooth"};
  int sh = rep.smooth ? 1 : 0;
  if (ImGui::Combo("Shading", &sh, shading, 2)) {
    rep.smooth = sh == 1;
    changed = true;
  }
  changed |= ImGui::Checkbox("Element edges", &rep.show_edges);
  int by = d.quality_colors().visible() ? 2 : int(rep.color_by);
  const char* bys[] = {"uniform", "part", "metric"};  // MeshColorBy order, then the quality layer
  if (ImGui::Combo("Colour by", &by, bys, 3)) {
    d.quality_colors().set_visible(by == 2);
    if (by < 2) rep.color_by = MeshColorBy(by);
    changed = true;
  }
  ImGui::PopItemWidth();
  draw_layer_stack(gui, d, doc_key + "layers", [](Layer&) {});
  const auto& m = d.model();
  if (ImGui::TreeNodeEx("parts", ImGuiTreeNodeFlags_DefaultOpen, "%s", plural(m.part_count(), "part").c_str())) {
    PartFilter parts = d.parts();
    bool parts_changed = false;
    for (std::size_t p = 0; p < m.part_count(); ++p) {
      auto id = m.part(p).id;
      bool shown = d.part_shown(id);  // parts hidden by an isolation lose their tick too
      ImGui::PushID(int(p));
      if (ImGui::Checkbox("##shown", &shown)) {
        auto& hidden = parts.hidden;
        hidden.erase(std::remove(hidden.begin(), hidden.end(), id), hidden.end());
        if (!parts.isolated.empty()) {
          auto& iso = parts.isolated;
          if (shown) iso.push_back(id);
          else iso.erase(std::remove(iso.begin(), iso.end(), id), iso.end());
          if (iso.empty()) hidden.push_back(id);  // the last isolated part unticked: hide it plainly
        } else if (!shown) {
          hidden.push_back(id);
        }
        parts_changed = true;
      }
      ImGui::SameLine();
      bool isolated = parts.isolated.size() == 1 && parts.isolated[0] == id;
      if (ImGui::SmallButton(isolated ? "all" : "only")) {
        parts.isolated = isolated ? std::vector<std::int64_t>{} : std::vector<std::int64_t>{id};
        if (isolated) parts.hidden.clear();
        parts_changed = true;
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip(isolated ? "show every part again" : "show only this part");
      ImGui::SameLine();
      // The whole name, wrapped rather than cut.
      const std::string label = "PID " + std::to_string(id) + (m.part(p).name.empty() ? "" : " " + m.part(p).name);
      ImGui::PushTextWrapPos(0.0f);
      ImGui::TextUnformatted(label.c_str());
      ImGui::PopTextWrapPos();
      note_item(gui, doc_key + "part" + std::to_string(p));
      ImGui::PopID();
    }
    if (parts_changed) d.set_parts(std::move(parts));
    ImGui::TreePop();
  }
  if (changed) d.surface().touch();
}

void molecule_tree(Workbench& wb, GuiState& gui, MoleculeDocument& d, std::size_t doc_index) {
  (void)wb;
  const auto layers = d.atom_layers();
  const std::string prefix = doc_index ? "doc" + std::to_string(doc_index) + "." : std::string();
  std::optional<std::size_t> up, remove;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    AtomLayer& layer = *layers[i];
    auto& r = layer.representation();
    bool changed = false;
    ImGui::PushID(int(i));
    const std::string key = prefix + "rep" + std::to_string(i);
    // A fixed ID: the label shows style and selection, and changes when they do; the entry stays open.
    const bool open = ImGui::TreeNodeEx("rep", ImGuiTreeNodeFlags_None, "%s: %s", to_string(r.style), r.selection.c_str());
    note_item(gui, key);
    ImGui::SameLine();
    if (ImGui::SmallButton("^") && i > 0) up = i;  // layers are drawn in this order
    ImGui::SameLine();
    if (ImGui::SmallButton("x")) remove = i;
    if (open) {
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
      ImGui::TreePop();
    }
    if (changed) layer.touch();
    ImGui::PopID();
  }
  auto index_of = [&](std::size_t i) {  // position of the i-th atom layer in the whole stack
    for (std::size_t k = 0; k < d.layers().size(); ++k)
      if (&d.layers()[k] == layers[i]) return k;
    return std::size_t(0);
  };
  if (up) d.layers().move(index_of(*up), index_of(*up - 1));
  if (remove) d.layers().remove(index_of(*remove));
  if (ImGui::SmallButton("+ representation")) d.layers().add(make_molecule_layer("spacefill", d));
  if (auto* p = d.player()) ImGui::TextWrapped("trajectory %s: %zu frames", p->path().filename().string().c_str(), p->frame_count());
}

}  // namespace

std::optional<std::size_t> molecule_row_at(const GuiState& gui, glm::vec2 q) {
  for (const auto& r : gui.molecule_rows)
    if (q.x >= r.min.x && q.x <= r.max.x && q.y >= r.min.y && q.y <= r.max.y) return r.molecule;
  return std::nullopt;
}

void draw_workspace_panel(Workbench& wb, GuiState& gui) {
  begin_tiled(gui, "Workspace", gui.tiles.workspace);
  int active = wb.active_kind() == WorkspaceKind::fe ? 0 : 1;
  if (ImGui::RadioButton("FE", active == 0)) wb.set_active(WorkspaceKind::fe);
  ImGui::SameLine();
  if (ImGui::RadioButton("Molecular", active == 1)) wb.set_active(WorkspaceKind::mol);
  ImGui::Separator();
  auto& docs = wb.active().documents;
  if (docs.empty()) ImGui::TextWrapped("Drop files here or use File > Open");
  std::optional<std::size_t> close;
  gui.molecule_rows.clear();
  for (std::size_t i = 0; i < docs.size(); ++i) {
    auto& d = *docs[i];
    ImGui::PushID(int(i));
    ImGui::Checkbox("##visible", &d.visible);
    ImGui::SameLine();
    const bool open = ImGui::TreeNodeEx("doc", ImGuiTreeNodeFlags_DefaultOpen | (wb.active_document() == &d ? ImGuiTreeNodeFlags_Selected : 0),
                                        "%s", d.path.filename().string().c_str());
    if (ImGui::IsItemClicked()) wb.set_current(wb.active_kind(), i);  // the document the panels act on
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", d.path.string().c_str());
    if (wb.active_kind() == WorkspaceKind::mol)  // a trajectory dropped here attaches to this structure
      gui.molecule_rows.push_back({i, {ImGui::GetItemRectMin().x, ImGui::GetItemRectMin().y}, {ImGui::GetItemRectMax().x, ImGui::GetItemRectMax().y}});
    if (open) {
      ImGui::TextWrapped("%s", d.summary().c_str());
      if (auto* m = dynamic_cast<MeshDocument*>(&d)) mesh_tree(wb, gui, *m, i);
      if (auto* m = dynamic_cast<MoleculeDocument*>(&d)) molecule_tree(wb, gui, *m, i);
      if (ImGui::SmallButton("Close")) close = i;
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
  if (close) wb.close(wb.active_kind(), *close);
  ImGui::End();
}

}  // namespace tessera::app
