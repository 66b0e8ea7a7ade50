// Repair panel: warping removal (thesis §2.3.1). Runs fe::unwarp as a job on a copy of the model
// (the UI may go on editing), applies the new positions through app::move_nodes (one undo entry)
// when the model has not changed meanwhile, and shows the report: figures, failing counts before
// and after per criterion, and the quads still warped, each a click that selects and frames it.
#include <imgui.h>

#include <cmath>
#include <cstdio>

#include "param_widgets.hpp"
#include "repair_sections.hpp"
#include "repair_state.hpp"
#include "tessera/app/mesh_edits.hpp"

namespace tessera::app {

namespace {

struct Scope {
  std::vector<std::int32_t> shells, nodes;
  std::string what;  // for the job name and the log
};

/// The shells and nodes the run is restricted to; nullopt with a reason when there are none.
std::optional<Scope> scope_of(const UnwarpSectionState& st, const MeshDocument& doc, std::string& why) {
  Scope s;
  const fe::FeModel& m = doc.model();
  switch (st.scope) {
    case RepairScope::whole_model: s.what = "whole model"; break;
    case RepairScope::part:
      if (st.part < 0 || std::size_t(st.part) >= m.part_count()) { why = "no such part"; return std::nullopt; }
      s.shells = m.part_shells(st.part);
      s.what = "part " + std::to_string(m.part(std::size_t(st.part)).id);
      if (s.shells.empty()) { why = "the part has no shells"; return std::nullopt; }
      break;
    case RepairScope::selection:
      s.shells = doc.selection().shells;
      s.nodes = doc.selection().nodes;
      s.what = "selection";
      if (s.shells.empty() && s.nodes.empty()) { why = "nothing selected"; return std::nullopt; }
      if (s.shells.empty()) {  // nodes only: the quads around them may flatten, only those nodes move
        std::vector<std::uint8_t> in(m.node_count(), 0);
        for (auto v : s.nodes) in[std::size_t(v)] = 1;
        for (std::size_t e = 0; e < m.shell_count(); ++e) {
          const auto c = m.shell_corners(e);
          for (int i = 0; i < m.shell_corner_count(e); ++i)
            if (in[std::size_t(c[i])]) { s.shells.push_back(std::int32_t(e)); break; }
        }
      }
      break;
  }
  return s;
}

void start_unwarp(GuiState& gui, Workbench& wb, MeshDocument& doc) {
  UnwarpSectionState& st = repair_state(gui).unwarp;
  std::string why;
  auto scope = scope_of(st, doc, why);
  if (!scope) { st.message = why; return; }
  auto model = std::make_shared<const fe::FeModel>(doc.model());  // the job never reads what the UI edits
  auto in = std::make_shared<const Scope>(std::move(*scope));
  auto out = std::make_shared<fe::UnwarpResult>();
  const std::uint64_t revision = doc.model().revision();
  std::weak_ptr<fe::FeModel> target = doc.model_ptr();
  fe::UnwarpParams params = st.params;
  params.crease_angle = repair_feature_params(doc).crease_angle;  // the features the panel shows
  params.corner_angle = repair_feature_params(doc).corner_angle;
  st.message.clear();
  st.job = wb.jobs.submit(
      "Unwarp " + in->what,
      [model, in, out, params](Progress& p) {
        fe::UnwarpParams q = params;
        q.only_shells = in->shells;
        q.only_nodes = in->nodes;
        *out = fe::unwarp(*model, q, p);
        throw_if_failed(out->status);
      },
      [&gui, &wb, out, target, revision, what = in->what](const Status& s) {
        UnwarpSectionState& st = repair_state(gui).unwarp;
        if (!s.ok()) {
          st.message = s.code == StatusCode::cancelled ? "cancelled: the model is unchanged" : s.message;
          if (s.code != StatusCode::cancelled) wb.log.error("unwarp: " + s.message);
          return;
        }
        MeshDocument* doc = document_of(wb, target.lock());
        if (!doc || doc->model().revision() != revision) {
          st.message = "the model changed while unwarping; nothing applied";
          return;
        }
        if (!out->nodes.empty()) move_nodes(wb.undo, *doc, out->nodes, out->positions, "Unwarp " + what);
        st.report = out;
        wb.log.info("unwarp (" + what + "): " + std::to_string(out->nodes_moved_count) + " nodes moved, " +
                    std::to_string(out->warped_before_count) + " -> " + std::to_string(out->warped_after_count) + " quads above the limit");
      });
}


/// Selects the shell and frames it with its neighbourhood (about five elements across).
void focus_shell(GuiState& gui, Workbench& wb, MeshDocument& doc, std::int32_t shell) {
  const fe::FeModel& m = doc.model();
  Bounds b;
  const auto c = m.shell_corners(std::size_t(shell));
  for (int i = 0; i < m.shell_corner_count(std::size_t(shell)); ++i) b.add(m.node_position(std::size_t(c[i])));
  doc.set_selection({"selection", {}, {shell}, {}});
  gui.pick = GuiState::Pick{std::min(wb.active().current, wb.active().documents.size() - 1), shell, -1, b.center()};
  if (b.empty()) return;
  const glm::dvec3 half = 2.5 * glm::dvec3(std::max(b.radius(), 1e-9));
  wb.camera().fit(Bounds{b.center() - half, b.center() + half});
}

void report_section(GuiState& gui, Workbench& wb, MeshDocument& doc, const fe::UnwarpResult& r) {
  ImGui::TextWrapped("%d quads above the limit before, %d after; %d iterations", r.warped_before_count, r.warped_after_count, r.iteration_count);
  note_item(gui, "repair.unwarp.report");
  ImGui::TextWrapped("%d nodes moved, max %.4g; max %.4g off the surface; %d corners fixed", r.nodes_moved_count, r.max_displacement,
                     r.max_surface_distance, r.corner_count);
  if (r.degenerate_count || r.duplicate_count)
    ImGui::TextWrapped("skipped: %d degenerate or non-finite, %d duplicate quads", r.degenerate_count, r.duplicate_count);
  draw_failing_tables("unwarp", r.quality_before, r.quality_after);
  note_item(gui, "repair.unwarp.quality");
  if (r.remaining.empty()) return;
  ImGui::TextUnformatted("Still warped (click: select and frame):");
  if (ImGui::BeginChild("unwarp_remaining", ImVec2(0, 140), true)) {
    const fe::FeModel& m = doc.model();
    for (std::size_t i = 0; i < r.remaining.size(); ++i) {
      const auto& q = r.remaining[i];
      if (std::size_t(q.shell) >= m.shell_count()) continue;
      char label[128];
      std::snprintf(label, sizeof label, "element %lld  %.1f deg  %s##rem%zu", static_cast<long long>(m.shell_id(std::size_t(q.shell))),
                    q.warping_deg, fe::to_string(q.reason), i);
      if (ImGui::Selectable(label)) focus_shell(gui, wb, doc, q.shell);
      note_item(gui, "repair.unwarp.remaining." + std::to_string(i));
    }
  }
  ImGui::EndChild();
}

}  // namespace

void draw_unwarp_section(GuiState& gui, Workbench& wb, MeshDocument& doc) {
  UnwarpSectionState& st = repair_state(gui).unwarp;
  draw_fields(fe::unwarp_fields, st.params, feature_keys);
  int scope = int(st.scope);
  ImGui::RadioButton("Whole model", &scope, int(RepairScope::whole_model));
  ImGui::SameLine();
  ImGui::RadioButton("Part", &scope, int(RepairScope::part));
  ImGui::SameLine();
  ImGui::RadioButton("Selection", &scope, int(RepairScope::selection));
  st.scope = RepairScope(scope);
  const fe::FeModel& m = doc.model();
  if (st.scope == RepairScope::part && m.part_count() > 0) {
    st.part = std::clamp(st.part, 0, int(m.part_count()) - 1);
    const auto& p = m.part(std::size_t(st.part));
    const std::string preview = std::to_string(p.id) + " " + p.name;
    if (ImGui::BeginCombo("Part##unwarp", preview.c_str())) {
      for (std::size_t i = 0; i < m.part_count(); ++i)
        if (ImGui::Selectable((std::to_string(m.part(i).id) + " " + m.part(i).name + "##p" + std::to_string(i)).c_str(), int(i) == st.part))
          st.part = int(i);
      ImGui::EndCombo();
    }
  }
  const bool busy = job_progress(wb, gui, st.job, "repair.unwarp");
  if (!busy) {
    if (ImGui::Button("Unwarp")) start_unwarp(gui, wb, doc);
    note_item(gui, "repair.unwarp.run");
  }
  if (!st.message.empty()) ImGui::TextWrapped("%s", st.message.c_str());
  if (st.report) report_section(gui, wb, doc, *st.report);
}

}  // namespace tessera::app
