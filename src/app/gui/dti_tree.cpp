#include "dti_tree.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

#include "param_widgets.hpp"
#include "tessera/app/dti_document.hpp"
#include "tessera/app/dti_loading.hpp"
#include "tessera/app/layers/fa_slice_layer.hpp"
#include "tessera/app/layers/fibres_layer.hpp"
#include "tessera/app/workbench.hpp"
#include "tessera/dti/tracking_fields.hpp"

namespace tessera::app {

namespace {

const JobInfo* find_job(const std::vector<JobInfo>& jobs, int id) {
  for (const JobInfo& j : jobs)
    if (j.id == id) return &j;
  return nullptr;
}

void tracking_section(Workbench& wb, GuiState& gui, DtiDocument& d, const std::string& key) {
  if (!ImGui::TreeNodeEx("tracking", ImGuiTreeNodeFlags_DefaultOpen, "tracking")) return;
  note_item(gui, key + ".tracking");
  validated_input(gui, key + ".seeds", "Seeds", d.seeds, [&](const std::string& text) {
    dti::ScalarVolume probe;
    (void)parse_seed_spec(text, probe);  // throws with what was expected
    d.seeds = text;
  });
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("fa T | sphere x y z r | box x0 y0 z0 x1 y1 z1 | mask FILE (world mm)");
  push_label_width("Min length [mm]");
  for (const char* k : {"fa_threshold", "max_angle", "step", "integrator", "min_length", "max_length"}) {
    draw_field(dti::tracking_fields, k, d.tracking);
    note_item(gui, key + "." + k);
  }
  if (ImGui::TreeNode("more")) {
    for (const char* k : {"interpolation", "direction", "fa_stop", "rkf45_tolerance", "max_tracks", "max_seeds", "seeds_per_voxel",
                          "both_directions", "keep_stopping_point", "threads"})
      draw_field(dti::tracking_fields, k, d.tracking);
    ImGui::TreePop();
  }
  ImGui::PopItemWidth();
  int& job = gui.dti_jobs[&d];
  const auto jobs = wb.jobs.jobs();
  const JobInfo* info = job > 0 ? find_job(jobs, job) : nullptr;
  if (!info) job = 0;
  ImGui::BeginDisabled(info != nullptr);
  if (ImGui::Button("Track")) {
    auto result = std::make_shared<dti::TrackingResult>();
    DtiDocument* doc = &d;
    job = wb.jobs.submit(
        "tracking " + d.path.filename().string(), [doc, result](Progress& p) { *result = doc->run_tracking(p); },
        [&wb, doc, result](const Status& s) {
          if (!s.ok() || !result->status.ok()) {
            wb.log.warning("tracking: " + (s.ok() ? result->status.message : s.message));
            return;
          }
          wb.log.info("tracking: " + std::to_string(result->tracks.track_count()) + " tracks in " + std::to_string(result->seconds) + " s");
          doc->set_tracks(std::move(*result));
        });
  }
  note_item(gui, key + ".track");
  ImGui::EndDisabled();
  if (info) {
    char b[64];
    std::snprintf(b, sizeof b, "%s %.0f%%", info->running ? "tracking" : "queued", 100.0 * info->fraction);
    ImGui::ProgressBar(float(info->fraction), ImVec2(-1, 0), b);
    if (ImGui::SmallButton("Cancel")) wb.jobs.cancel(job);
    note_item(gui, key + ".cancel");
  }
  if (const dti::Tracks* t = d.tracks()) {
    if (const dti::TrackingStats* s = d.tracking_stats()) {
      ImGui::TextWrapped("%zu tracks, %zu points from %zu seeds (%zu outside)", t->track_count(), t->points.size(), s->seeds_tried,
                         s->seeds_outside);
      ImGui::TextWrapped("ends: FA %zu, angle %zu, mask %zu, outside %zu, length %zu; %zu too short", s->stopped_by_fa, s->stopped_by_angle,
                         s->stopped_by_mask, s->stopped_by_outside, s->stopped_by_length, s->rejected_short);
    } else {
      ImGui::TextWrapped("%zu tracks from %s", t->track_count(), d.tracks_source().c_str());
    }
    note_item(gui, key + ".stats");
  }
  ImGui::TreePop();
}

void layer_node(GuiState& gui, const DtiDocument& d, Layer& layer, const std::string& key) {
  ImGui::PushID(key.c_str());
  bool visible = layer.visible();
  if (ImGui::Checkbox("##visible", &visible)) layer.set_visible(visible);
  note_item(gui, "layers." + key + ".visible");
  ImGui::SameLine();
  const bool open = ImGui::TreeNodeEx("layer", ImGuiTreeNodeFlags_None, "%s", layer.label().c_str());
  note_item(gui, key);
  if (open) {
    if (auto* s = dynamic_cast<FaSliceLayer*>(&layer)) {
      FaSliceSettings next = s->get();
      push_label_width("Coloring");
      const char* axes[] = {"i (sagittal)", "j (coronal)", "k (axial)"};
      bool changed = ImGui::Combo("Axis", &next.axis, axes, 3);
      int index = s->slice_index();
      changed |= ImGui::SliderInt("Index", &index, 0, std::max(0, d.volume().grid.dims[std::clamp(next.axis, 0, 2)] - 1));
      note_item(gui, key + ".index");
      if (index != s->slice_index()) next.index = index;
      changed |= draw_field(fa_slice_fields, "coloring", next);
      changed |= draw_field(fa_slice_fields, "fa_floor", next);
      ImGui::PopItemWidth();
      if (changed) s->edit() = next;
    }
    if (auto* f = dynamic_cast<FibresLayer*>(&layer)) {
      FibresSettings next = f->get();
      push_label_width("Line width [px]");
      bool changed = draw_field(fibres_fields, "mode", next);
      note_item(gui, key + ".mode");
      changed |= draw_field(fibres_fields, "coloring", next);
      note_item(gui, key + ".coloring");
      changed |= draw_field(fibres_fields, "line_width", next);
      ImGui::PopItemWidth();
      if (changed) f->edit() = next;
    }
    ImGui::TreePop();
  }
  ImGui::PopID();
}

}  // namespace

void draw_dti_tree(Workbench& wb, GuiState& gui, DtiDocument& d, std::size_t doc_index) {
  const std::string prefix = doc_index ? "doc" + std::to_string(doc_index) + "." : std::string();
  tracking_section(wb, gui, d, prefix + "dti");
  for (std::size_t i = 0; i < d.layers().size(); ++i) layer_node(gui, d, d.layers()[i], prefix + d.layers()[i].type());
}

}  // namespace tessera::app
