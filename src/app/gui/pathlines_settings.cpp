// The pathlines layer in the workspace tree (thesis §3.6.2, docs/pathlines.md "In the workbench"):
// the ROI (refused text in red), persistence and extension with Extract (a job: progress and
// Cancel), direct or clustered, the smoothing and clustering sliders (re-clustered synchronously
// on the next draw), the colour encodings, and what the last extraction and clustering gave.
// Thin: it edits the layer's settings and asks for an extraction; update_pathlines runs the job.
#include <imgui.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "molecule_tree.hpp"
#include "param_widgets.hpp"
#include "tessera/app/layers/pathlines_export.hpp"
#include "tessera/app/layers/pathlines_layer.hpp"
#include "tessera/app/molecule_document.hpp"
#include "tessera/app/workbench.hpp"

namespace tessera::app {

namespace {

bool layer_is_open(Workbench& wb, const MoleculeDocument* doc, const PathlinesLayer* layer) {
  for (auto& d : wb.workspace(WorkspaceKind::mol).documents)
    if (d.get() == doc)
      for (auto* l : dynamic_cast<MoleculeDocument&>(*d).layers().all_of<PathlinesLayer>())
        if (l == layer) return true;
  return false;
}

/// Opens the save dialog for one of the layer's exports; Save writes (atomically) and logs.
void ask_export(GuiState& gui, MoleculeDocument& doc, PathlinesLayer& layer, bool pymol) {
  const std::filesystem::path dir = doc.path.parent_path().empty() ? gui.browser.dir : doc.path.parent_path();
  auto action = [doc_ptr = &doc, layer_ptr = &layer, pymol](Workbench& wb, const std::filesystem::path& p) {
    if (!layer_is_open(wb, doc_ptr, layer_ptr)) {  // removed while the dialog was open
      wb.log.error("pathlines: the layer to export was removed");
      return;
    }
    try {
      const PathlinesExportCounts n = pymol ? export_pathlines_pymol(*layer_ptr, p) : export_pathlines_json(*layer_ptr, p);
      char b[160];
      std::snprintf(b, sizeof b, ": %zu paths, %zu clusters, %zu edges", n.paths, n.clusters, n.edges);
      std::string m = "pathlines: wrote ";
      m.append(p.string()).append(b);
      wb.log.info(m);
    } catch (const std::exception& e) {
      std::string m = "pathlines: export to ";
      m.append(p.string()).append(" failed: ").append(e.what());
      wb.log.error(m);
    }
  };
  gui.browser = {.open = true, .save_mode = true, .dir = dir, .filename = pymol ? "pathlines.py" : "pathlines.json",
                 .save_title = pymol ? "Export pathlines as a PyMOL script" : "Export pathlines as JSON",
                 .save_extension = pymol ? ".py" : ".json", .save_action = std::move(action)};
}

}  // namespace

void update_pathlines(Workbench& wb) {
  const double dt = double(ImGui::GetIO().DeltaTime);
  for (auto& d : wb.workspace(WorkspaceKind::mol).documents) {
    auto* m = dynamic_cast<MoleculeDocument*>(d.get());
    if (!m) continue;
    for (auto* l : m->layers().all_of<PathlinesLayer>()) {
      if (l->poll_extraction()) {
        const PathlinesStats& s = l->stats();
        char b[200];
        std::snprintf(b, sizeof b, "pathlines: %zu paths of %zu molecules over %zu frames (%.0f ms)", s.path_count, s.molecule_count,
                      s.frames, s.extract_ms);
        wb.log.info(b);
        if (!s.status.ok()) wb.log.warning("pathlines: " + s.status.message);
        for (const auto& w : s.warnings) wb.log.warning("pathlines: " + w);
      }
      if (l->extraction_requested()) {
        if (l->extracting()) {
          l->cancel_extraction();  // the new request starts once that one has stopped
        } else {
          try {
            auto job = l->take_extraction_work();
            std::string name = "pathlines ";
            name.append(l->representation().roi);
            l->set_job(&wb.jobs, wb.jobs.submit(std::move(name), std::move(job.work), std::move(job.done)));
          } catch (const Error& e) {
            wb.log.error(e.what());
          }
        }
      }
      l->advance_animation(dt);
    }
  }
}

void draw_pathlines_settings(GuiState& gui, MoleculeDocument& doc, PathlinesLayer& layer, const std::string& key) {
  auto& rep = layer.representation();
  auto& ex = layer.extraction_params();
  auto& cp = layer.cluster_params();
  bool changed = false;
  // The tree is narrow and these labels long: fields take a bit under half of the row.
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.42f);
  bool visible = layer.visible();
  if (ImGui::Checkbox("Visible", &visible)) layer.set_visible(visible);
  if (!doc.has_trajectory()) {
    ImGui::TextWrapped("Attach a trajectory to the structure: pathlines follow solvent molecules through its frames.");
    ImGui::PopItemWidth();
    return;
  }
  if (validated_input(gui, key + ".roi", "ROI", rep.roi, [&](const std::string& text) { layer.set_roi(text); }))
    layer.request_extraction();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("sphere x y z r | box x0 y0 z0 x1 y1 z1 | cylinder x0 y0 z0 x1 y1 z1 r | points FILE r | a selection (\xc3\x85)");
  draw_field(mol::pathline_fields, "persist", ex);
  draw_field(mol::pathline_fields, "extend_angstrom", ex);
  draw_field(mol::pathline_fields, "extend_frames", ex);
  ImGui::BeginDisabled(layer.extracting() || rep.roi.empty());
  if (ImGui::Button("Extract")) layer.request_extraction();
  note_item(gui, key + ".extract");
  ImGui::EndDisabled();
  if (!layer.extracting() && layer.extraction_stale() && !rep.roi.empty()) {
    ImGui::SameLine();
    ImGui::TextDisabled("(settings changed)");
  }
  if (layer.extracting()) {
    const auto info = layer.job_info();
    char b[64];
    std::snprintf(b, sizeof b, "%s %.0f%%", info && info->running ? "extracting" : "queued", info ? 100.0 * info->fraction : 0.0);
    ImGui::ProgressBar(info ? float(info->fraction) : 0.0f, ImVec2(-1, 0), b);
    note_item(gui, key + ".progress");
    if (ImGui::SmallButton("Cancel")) layer.cancel_extraction();
    note_item(gui, key + ".cancel");
  }

  int mode = int(rep.mode);
  changed |= ImGui::RadioButton("Direct", &mode, int(PathlineMode::direct));
  note_item(gui, key + ".direct");
  ImGui::SameLine();
  changed |= ImGui::RadioButton("Clustered", &mode, int(PathlineMode::clustered));
  note_item(gui, key + ".clustered");
  rep.mode = PathlineMode(mode);
  changed |= ImGui::SliderInt("Smoothing", &cp.smooth_half_width, 0, 20, "%d points");
  note_item(gui, key + ".smoothing");
  if (rep.mode == PathlineMode::direct) {
    changed |= draw_field(pathlines_representation_fields, "tube_radius", rep);
    changed |= draw_field(pathlines_representation_fields, "color_time", rep);
    changed |= draw_field(pathlines_representation_fields, "color_speed", rep);
    if (rep.color_speed) changed |= draw_field(pathlines_representation_fields, "fast_speed", rep);
    changed |= draw_field(pathlines_representation_fields, "color_direction", rep);
    if (rep.color_direction) {
      changed |= draw_field(pathlines_representation_fields, "ramp_frames", rep);
      changed |= draw_field(pathlines_representation_fields, "ramp_fps", rep);
    }
  } else {
    float slow = float(cp.slow_speed), merge = float(cp.helper_merge_distance), cover = float(cp.coverage), sep = float(cp.separation);
    if (ImGui::SliderFloat("Slow speed [\xc3\x85/ps]", &slow, 0.1f, 20.0f, "%.2f")) cp.slow_speed = slow, changed = true;
    note_item(gui, key + ".slow_speed");
    int run = int(cp.min_run);
    if (ImGui::SliderInt("Min run", &run, 1, 50)) cp.min_run = std::size_t(run), changed = true;
    note_item(gui, key + ".min_run");
    if (ImGui::SliderFloat("Coverage", &cover, 0.1f, 1.0f, "%.2f")) cp.coverage = cover, changed = true;
    if (ImGui::SliderFloat("Helper merge [\xc3\x85]", &merge, 0.0f, 20.0f, "%.1f")) cp.helper_merge_distance = merge, changed = true;
    note_item(gui, key + ".helper_merge");
    if (ImGui::SliderFloat("Separation [\xc3\x85]", &sep, 0.0f, 10.0f, "%.1f")) cp.separation = sep, changed = true;
    changed |= draw_field(mol::pathline_cluster_fields, "drop_single_edges", cp);
    changed |= draw_field(pathlines_representation_fields, "edge_radius", rep);
    changed |= draw_field(pathlines_representation_fields, "show_paths", rep);
    if (rep.show_paths) changed |= draw_field(pathlines_representation_fields, "color_time", rep);
  }
  ImGui::PopItemWidth();

  const PathlinesStats& s = layer.stats();
  if (!s.status.ok() && s.status.code != StatusCode::cancelled) ImGui::TextColored(ImVec4(1, 0.35f, 0.3f, 1), "%s", s.status.message.c_str());
  if (s.status.code == StatusCode::cancelled) ImGui::TextDisabled("extraction cancelled");
  for (const auto& w : s.warnings) ImGui::TextColored(ImVec4(1, 0.75f, 0.3f, 1), "%s", w.c_str());
  if (layer.pathlines()) {
    ImGui::TextWrapped("%zu paths of %zu molecules; %zu entries, %zu exits; mean residence %.2f ps", s.path_count, s.molecule_count,
                       s.entries, s.exits, s.mean_residence_ps);
    note_item(gui, key + ".counts");
    ImGui::TextWrapped("extracted from %zu frames in %.0f ms", s.frames, s.extract_ms);
    if (rep.mode == PathlineMode::clustered)
      ImGui::TextWrapped("%zu slow clusters, %zu helpers, %zu edges (%zu of weight 1 dropped); re-clustered in %.1f ms", s.slow_clusters,
                         s.helper_clusters, s.edges, s.dropped_edges, s.cluster_ms);
    else
      ImGui::TextWrapped("smoothed in %.1f ms", s.smooth_ms);
    if (rep.mode == PathlineMode::clustered && s.straightened_edges)
      ImGui::TextColored(ImVec4(1, 0.75f, 0.3f, 1), "%zu edges drawn straight: their fitted curve diverged", s.straightened_edges);
    note_item(gui, key + ".timing");
    if (ImGui::SmallButton("Export PyMOL...")) ask_export(gui, doc, layer, true);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("a Python script for PyMOL (pymol -cq FILE.py) with what is drawn here");
    note_item(gui, key + ".export_pymol");
    ImGui::SameLine();
    if (ImGui::SmallButton("Export JSON...")) ask_export(gui, doc, layer, false);
    note_item(gui, key + ".export_json");
  } else if (!layer.extracting()) {
    ImGui::TextWrapped("Type a region and press Enter (or Extract): e.g. sphere x y z r around an active site.");
  }
  if (changed) layer.touch();
}

}  // namespace tessera::app
