// The Workspace panel: the FE / Molecular switch and the tree of the workspace's documents, a mesh
// with its Save buttons, display settings, layers and parts, a molecule with its representations.
// The trajectory drop targets (molecule rows) are recorded here.
#include <imgui.h>

#include <algorithm>

#include "file_actions.hpp"
#include "dti_tree.hpp"
#include "molecule_tree.hpp"
#include "param_widgets.hpp"
#include "tessera/app/layers/atom_layer.hpp"
#include "tessera/app/layers/quality_layer.hpp"
#include "tessera/app/layers/registry.hpp"
#include "tessera/app/layers/surface_layer.hpp"
#include "tessera/app/mesh_document.hpp"
#include "tessera/app/dti_document.hpp"
#include "tessera/app/molecule_document.hpp"

namespace tessera::app {

namespace {

std::string plural(std::size_t n, const std::string& word) { return std::to_string(n) + " " + word + (n == 1 ? "" : "s"); }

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
      if (auto* m = dynamic_cast<MoleculeDocument*>(&d)) draw_molecule_tree(gui, *m, i);
      if (auto* t = dynamic_cast<DtiDocument*>(&d)) draw_dti_tree(wb, gui, *t, i);
      if (ImGui::SmallButton("Close")) close = i;
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
  if (close) wb.close(wb.active_kind(), *close);
  ImGui::End();
}

}  // namespace tessera::app
