// The deviation map section of the Repair panel (thesis Fig. 2.18): the reference (the mesh as
// loaded, or another open FE document), the colour limits and sampling from fe::deviation_fields,
// Run as a job with progress and cancel, the statistics and the legend of the map layer.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "param_widgets.hpp"
#include "repair_sections.hpp"
#include "tessera/app/layers/deviation_layer.hpp"
#include "tessera/app/workbench.hpp"
#include "tessera/core/palette.hpp"

namespace tessera::app {

namespace {

ImU32 im_color(Rgba c) { return IM_COL32(red(c), green(c), blue(c), 255); }

// The layer may be removed or its document closed while the job runs: look it up again.
bool layer_alive(Workbench& wb, const DeviationLayer* layer) {
  for (auto& d : wb.workspace(WorkspaceKind::fe).documents)
    if (auto* m = dynamic_cast<MeshDocument*>(d.get()))
      for (auto* l : m->layers().all_of<DeviationLayer>())
        if (l == layer) return true;
  return false;
}

DeviationLayer& deviation_layer(MeshDocument& doc) {
  if (auto* l = doc.layers().find_as<DeviationLayer>()) return *l;
  return static_cast<DeviationLayer&>(doc.layers().add(std::make_unique<DeviationLayer>(doc)));
}

void legend(GuiState& gui, const DeviationLayer& layer) {
  const auto& r = *layer.result();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 o = ImGui::GetCursorScreenPos();
  const float w = ImGui::GetContentRegionAvail().x, h = 12, fs = ImGui::GetFontSize();
  const float neutral_w = std::min(24.0f, w / 8);  // the swatch for "at or below the lower limit"
  dl->AddRectFilled(o, ImVec2(o.x + neutral_w, o.y + h), im_color(DeviationLayer::neutral));
  for (int i = 0; i < 64; ++i) {
    const float x0 = o.x + neutral_w + 2 + (w - neutral_w - 2) * float(i) / 64, x1 = o.x + neutral_w + 2 + (w - neutral_w - 2) * float(i + 1) / 64;
    dl->AddRectFilled(ImVec2(x0, o.y), ImVec2(x1, o.y + h), im_color(tessera::ramp_color(Ramp::viridis, (i + 0.5) / 64.0)));
  }
  char a[32], b[32];
  std::snprintf(a, sizeof a, "%.3g", layer.params().lower.value_or(r.lower));
  std::snprintf(b, sizeof b, "%.3g", layer.params().upper.value_or(r.upper));
  const ImU32 text = ImGui::GetColorU32(ImGuiCol_Text);
  dl->AddText(ImVec2(o.x + neutral_w + 2, o.y + h + 2), text, a);
  dl->AddText(ImVec2(o.x + w - ImGui::CalcTextSize(b).x, o.y + h + 2), text, b);
  ImGui::Dummy(ImVec2(w, h + fs + 4));
  note_item(gui, "deviation.legend");
}

void start(Workbench& wb, DeviationLayer& layer) {
  auto out = std::make_shared<fe::DeviationResult>();
  auto work = layer.prepare();
  layer.job = wb.jobs.submit(
      "deviation map", [work, out](Progress& p) { *out = work(p); throw_if_failed(out->status); },
      [&wb, target = &layer, out](const Status& s) {
        if (!layer_alive(wb, target)) return;
        target->job = 0;
        if (!s.ok()) {
          if (s.code != StatusCode::cancelled) wb.log.error(s.message);
          return;
        }
        char line[160];
        std::snprintf(line, sizeof line, "deviation map: max %.4g, mean %.4g, Hausdorff %.4g over %zu nodes", out->max,
                      out->mean, out->hausdorff, out->node_count);
        wb.log.info(line);
        target->set_result(std::move(*out));
        target->set_visible(true);
      });
}

}  // namespace

void draw_deviation_section(GuiState& gui, Workbench& wb, MeshDocument& doc) {
  DeviationLayer* layer = doc.layers().find_as<DeviationLayer>();
  ImGui::TextWrapped("Distance of each node to a reference surface (thesis Fig. 2.18).");
  if (!layer) {
    if (ImGui::Button("Snapshot reference")) layer = &deviation_layer(doc);
    note_item(gui, "deviation.snapshot");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("keeps the shells as they are now as the reference of the map");
    if (!layer) return;
  }
  ImGui::Text("Reference: %s", layer->reference_label().c_str());
  if (ImGui::BeginCombo("##deviation.reference", "another open model...")) {
    for (auto& d : wb.workspace(WorkspaceKind::fe).documents) {
      auto* m = dynamic_cast<MeshDocument*>(d.get());
      if (!m || m == &doc) continue;
      if (ImGui::Selectable(m->path.filename().string().c_str())) {
        try {
          layer->set_reference(fe::shell_surface(m->model()), m->path.filename().string());
        } catch (const Error& e) {
          wb.log.error(e.what());
        }
      }
    }
    ImGui::EndCombo();
  }
  note_item(gui, "deviation.reference");
  if (draw_fields(fe::deviation_fields, layer->params())) layer->touch();

  ImGui::BeginDisabled(layer->job != 0);
  if (ImGui::Button(layer->result() ? "Run again" : "Run")) start(wb, *layer);
  note_item(gui, "deviation.run");
  ImGui::EndDisabled();
  if (layer->job) {
    bool found = false;
    for (const auto& j : wb.jobs.jobs()) {
      if (j.id != layer->job) continue;
      found = true;
      ImGui::ProgressBar(float(j.fraction), ImVec2(-80, 0), j.running ? j.stage.c_str() : "queued");
      note_item(gui, "deviation.progress");
      ImGui::SameLine();
      if (ImGui::Button("Cancel")) wb.jobs.cancel(j.id);
    }
    if (!found) layer->job = 0;
  }
  const auto& r = layer->result();
  if (!r) return;
  if (layer->stale()) ImGui::TextColored(ImVec4(1, 0.8f, 0.2f, 1), "the mesh changed since: run again");
  if (ImGui::BeginTable("deviation.stats", 2, ImGuiTableFlags_SizingStretchProp)) {
    auto row = [](const char* what, double v) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(what);
      ImGui::TableNextColumn();
      ImGui::Text("%.4g", v);
    };
    row("max (nodes)", r->max);
    row("mean", r->mean);
    row("RMS", r->rms);
    row("Hausdorff mesh -> reference", r->hausdorff_forward);
    if (layer->params().backward) row("Hausdorff reference -> mesh", r->hausdorff_backward);
    row("Hausdorff", r->hausdorff);
    ImGui::EndTable();
  }
  note_item(gui, "deviation.stats");
  legend(gui, *layer);
}

}  // namespace tessera::app
