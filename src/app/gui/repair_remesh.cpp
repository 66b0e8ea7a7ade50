// The Remeshing section of the Repair panel (thesis §2.2): the volume's and the remesher's
// parameters, and *Remesh the part of the selected element*: fe::remesh_part on a copy of the
// model off the UI thread (progress, Cancel), the part's shells replaced by the new quads in the
// copy, swapped in as one undo entry (with the remesh_before layer: the part as it was); the
// report gives the figures of `tessera fe remesh`.
// *Show volume* builds the same part's distance volume as a job and shows it as the document's
// remesh_volume layer (what is drawn: its settings, here), for looking at the voxels near a rim.
#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <glm/gtc/quaternion.hpp>
#include <string>
#include <vector>

#include "param_widgets.hpp"
#include "repair_sections.hpp"
#include "repair_state.hpp"
#include "tessera/app/layers/remesh_before_layer.hpp"
#include "tessera/app/layers/remesh_volume_layer.hpp"
#include "tessera/app/mesh_edits.hpp"
#include "tessera/app/workbench.hpp"

namespace tessera::app {

namespace {

RemeshVolumeLayer& volume_layer(MeshDocument& doc) {
  if (auto* l = doc.layers().find_as<RemeshVolumeLayer>()) return *l;
  return static_cast<RemeshVolumeLayer&>(doc.layers().add(std::make_unique<RemeshVolumeLayer>(doc)));
}

std::string volume_figures(const RemeshVolume& v) {
  char line[240];
  const VolumeDiagnosis& g = v.diagnosis;
  std::snprintf(line, sizeof line, "Volume of part %lld: %zu valid voxels, %zu beyond the rim, %zu invalid at the edge; %.2f MiB, voxel %.3g, %.2f s",
                static_cast<long long>(v.part_id), g.valid, g.beyond_rim_total, g.invalid_edge.size(), double(g.memory_bytes) / (1024.0 * 1024.0),
                v.result.volume.voxel_size(), v.result.seconds);
  return line;
}

// "Show volume": the part's volume with the section's parameters, off the UI thread.
void draw_volume_row(GuiState& gui, Workbench& wb, MeshDocument& doc, RemeshSectionState& st, std::int32_t part) {
  const bool busy = job_progress(wb, gui, st.volume_job, "repair.remesh.volume");
  ImGui::BeginDisabled(busy || part < 0);
  const bool show = ImGui::Button("Show volume");
  note_item(gui, "repair.remesh.volume");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("the distance volume of the part that would be remeshed, as a layer: its voxels near the surface, beyond the rim, and the invalid ones where the mesh stops");
  ImGui::EndDisabled();
  if (show) {
    const fe::FeModel& m = doc.model();
    // After a remesh of this part (undone, say), the grid it used: its voxel, halved or moved.
    fe::VolumeParams vp = st.volume;
    if (st.last && st.last_part_id == m.part(std::size_t(part)).id && !vp.voxel_size)
      vp.voxel_size = st.last->voxel_size, vp.grid_shift = st.last->grid_shift;
    auto work = prepare_remesh_volume(m, part, vp);
    auto out = std::make_shared<std::shared_ptr<const RemeshVolume>>();
    const std::uint64_t revision = m.revision();
    std::weak_ptr<fe::FeModel> target = doc.model_ptr();
    const std::string what = "Volume of part " + std::to_string(m.part(std::size_t(part)).id);
    st.volume_job = wb.jobs.submit(
        what, [work, out](Progress& p) { *out = work(p); },
        [&wb, target, out, revision, what](const Status& s) {
          MeshDocument* d = finished_on(wb, s, target, revision, what);
          if (!d) return;
          RemeshVolumeLayer& layer = volume_layer(*d);
          layer.set_volume(*out);
          layer.set_visible(true);
          wb.log.info(volume_figures(**out));
        });
  }
  RemeshVolumeLayer* layer = doc.layers().find_as<RemeshVolumeLayer>();
  if (!layer) return;
  if (layer->volume()) {
    ImGui::TextWrapped("%s", volume_figures(*layer->volume()).c_str());
    note_item(gui, "repair.remesh.volume.figures");
    if (layer->stale()) ImGui::TextColored(ImVec4(1, 0.8f, 0.2f, 1), "the mesh changed since: show it again");
  }
  if (draw_fields(remesh_volume_layer_fields, layer->params())) layer->touch();
}

// The unit normal of the model's element nearest to `p` (by its middle); zero when none.
glm::dvec3 normal_near(const fe::FeModel& m, const glm::dvec3& p) {
  double best = 1e300;
  glm::dvec3 n(0.0);
  for (std::size_t s = 0; s < m.shell_count(); ++s) {
    const auto c = m.shell_corners(s);
    const int k = m.shell_corner_count(s);
    glm::dvec3 mid(0.0);
    for (int i = 0; i < k; ++i) mid += m.node_position(std::size_t(c[i])) / double(k);
    if (const double d = glm::length(mid - p); d < best) {
      best = d;
      const auto P = [&](int i) { return m.node_position(std::size_t(c[i % k])); };
      n = k == 4 ? glm::cross(P(2) - P(0), P(3) - P(1)) : glm::cross(P(1) - P(0), P(2) - P(0));
    }
  }
  return glm::length(n) > 0 ? glm::normalize(n) : n;
}

// Where a distance bar is missed, a button frames the spot (four voxels round it, seen along the
// surface's normal there) and logs it: the figure alone does not say where to look on a large part.
void show_miss_buttons(GuiState& gui, Workbench& wb, MeshDocument& doc, const fe::RemeshResult& r) {
  const fe::RemeshBars bars;
  const double h = r.voxel_size;
  bool any = false;
  const auto button = [&](const char* label, const char* id, const char* what, const glm::dvec3& at, double distance) {
    if (any) ImGui::SameLine();
    any = true;
    if (ImGui::SmallButton(label)) {
      const glm::dvec3 half(4 * h), n = normal_near(doc.model(), at);
      if (glm::length(n) > 0.5) wb.camera().rotation = glm::quatLookAt(-n, std::abs(n.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0));
      wb.camera().fit(Bounds{at - half, at + half});
      char line[200];
      std::snprintf(line, sizeof line, "framed the %s miss at (%.6g, %.6g, %.6g): %.2f voxel", what, at.x, at.y, at.z, distance / h);
      wb.log.info(line);
    }
    note_item(gui, id);
  };
  if (!(h > 0)) return;
  if (r.boundary_distance > bars.boundary * h) button("Show the boundary miss", "repair.remesh.show_boundary", "boundary", r.boundary_distance_at, r.boundary_distance);
  if (r.feature_edges > 0 && r.feature_distance > bars.feature * h)
    button("Show the crease miss", "repair.remesh.show_crease", "crease", r.feature_distance_at, r.feature_distance);
}

}  // namespace

void draw_remesh_section(GuiState& gui, Workbench& wb, MeshDocument& doc) {
  repair_state(gui);
  std::shared_ptr<RepairState> rs = gui.repair;
  RemeshSectionState& st = rs->remesh;
  draw_fields(fe::volume_fields, st.volume);
  draw_fields(fe::remesh_fields, st.params);
  const fe::FeModel& m = doc.model();
  const fe::EntitySet& sel = doc.selection();
  std::int32_t part = !sel.parts.empty() ? sel.parts.front() : !sel.shells.empty() ? m.shell_part(std::size_t(sel.shells.front())) : -1;
  const bool busy = job_progress(wb, gui, st.job, "repair.remesh");
  std::string label = "Remesh the part of the selected element";
  if (part >= 0) {
    const fe::Part& p = m.part(std::size_t(part));
    label = "Remesh part " + std::to_string(p.id) + (p.name.empty() ? "" : " (" + p.name + ")");
  }
  ImGui::BeginDisabled(busy || part < 0);
  const bool run = ImGui::Button(label.c_str());
  note_item(gui, "repair.remesh.run");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("select an element of the part to remesh (click it in the view)");
  ImGui::EndDisabled();
  if (run) {
    auto model = std::make_shared<fe::FeModel>(m);
    auto out = std::make_shared<fe::RemeshResult>();
    const auto shells_span = m.part_shells(part);
    auto shells = std::make_shared<const std::vector<std::int32_t>>(shells_span.begin(), shells_span.end());
    const fe::VolumeParams volume = st.volume;
    const fe::RemeshParams params = st.params;
    const std::uint64_t revision = m.revision();
    std::weak_ptr<fe::FeModel> target = doc.model_ptr();
    const std::string what = "Remesh part " + std::to_string(m.part(std::size_t(part)).id);
    st.job = wb.jobs.submit(
        what,
        [model, out, shells, volume, params, part](Progress& p) {
          *out = fe::remesh_part(*model, *shells, volume, params, p);
          throw_if_failed(out->status);
          fe::apply_remesh(*model, *shells, part, *out);
        },
        [&wb, target, rs, model, out, shells, part, part_id = m.part(std::size_t(part)).id, revision, what](const Status& s) {
          MeshDocument* d = finished_on(wb, s, target, revision, what);
          if (!d) return;
          // The old part as a wireframe layer, hidden; it follows the undo entry.
          RemeshBeforeLayer& before = replace_part_by_remesh(wb.undo, *d, model, *shells, part, what);
          char line[240];
          std::snprintf(line, sizeof line, "%s: %d quads, %d triangles; angles %.1f .. %.1f deg; Hausdorff %.3g / %.3g; boundary within %.3g",
                        what.c_str(), out->quads, out->trias, out->min_angle_deg, out->max_angle_deg, out->hausdorff_to_original,
                        out->hausdorff_from_original, out->boundary_distance);
          wb.log.info(line);
          if (out->t_joint_edges > 0) {
            std::snprintf(line, sizeof line, "%s: %d sheets at %d T-joint edges, remeshed one by one and joined (%d nodes merged, %d put into edges)",
                          what.c_str(), out->sheets, out->t_joint_edges, out->stitched_nodes, out->stitch_insertions);
            wb.log.info(line);
          }
          if (out->sliver_creases > 0) {
            std::snprintf(line, sizeof line, "%s: %d edges at slivers of the part are no creases (their normals are noise; Sliver width)",
                          what.c_str(), out->sliver_creases);
            wb.log.info(line);
          }
          for (const auto& w : out->warnings) wb.log.warning(what + ": " + w);
          wb.log.info("the old mesh is the layer '" + before.label() + "' (hidden: tick it in the layer tree to compare)");
          if (out->bars_missed.empty()) wb.log.info(what + ": meets every quality bar");
          else {
            std::string m = what + ": misses";
            for (std::size_t i = 0; i < out->bars_missed.size(); ++i) m += (i ? ", " : " ") + out->bars_missed[i];
            wb.log.info(m);
          }
          rs->remesh.last = out;
          rs->remesh.last_part_id = part_id;
        });
  }
  if (st.last) {
    const fe::RemeshResult& r = *st.last;
    ImGui::TextWrapped("last remesh: %d quads, %d triangles (voxel %.3g, %.1f MiB, %.2f s); angles %.1f .. %.1f deg, warping %.1f deg; "
                       "%d rhombi removed; Hausdorff %.3g / %.3g, boundary within %.3g",
                       r.quads, r.trias, r.voxel_size, double(r.memory_bytes) / (1024.0 * 1024.0), r.seconds, r.min_angle_deg, r.max_angle_deg,
                       r.max_warping_deg, r.rhombi_removed, r.hausdorff_to_original, r.hausdorff_from_original, r.boundary_distance);
    note_item(gui, "repair.remesh.report");
    if (r.refined_from > 0)
      ImGui::TextWrapped("voxel halved from %.4g: at the median edge's voxel %s (%s; a voxel size given is kept)", r.refined_from,
                         r.refined_because == "strips lost"        ? "strips were lost"
                         : r.refined_because == "a crease missed" ? "a crease was missed on every grid"
                                                                   : "every grid left the quads under 98%",
                         r.refined_because == "strips lost" ? "Refine lost" : r.refined_because == "a crease missed" ? "Refine creases" : "Refine quads");
    if (r.grid_shift != glm::dvec3(0.0))
      ImGui::TextWrapped("voxel grid moved by (%g, %g, %g) voxels: it misses fewer quality bars (%d grids tried; Grid tries)", r.grid_shift.x,
                         r.grid_shift.y, r.grid_shift.z, r.grids_tried);
    if (r.bars_missed.empty()) {
      ImGui::TextColored(ImVec4(0.45f, 0.85f, 0.45f, 1), "meets every quality bar");
    } else {
      std::string m = "misses:";
      for (std::size_t i = 0; i < r.bars_missed.size(); ++i) m += (i ? ", " : " ") + r.bars_missed[i];
      ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.8f, 0.2f, 1));
      ImGui::TextWrapped("%s", m.c_str());
      ImGui::PopStyleColor();
      show_miss_buttons(gui, wb, doc, r);
    }
    // A new report scrolls into view once: the panel's parameters above it can fill the window.
    if (st.scrolled_to != st.last.get()) ImGui::SetScrollHereY(1.0f), st.scrolled_to = st.last.get();
    note_item(gui, "repair.remesh.bars");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("the bars: at least 98%% quads; angles within 30..150 deg but on the part's own sharper corners; Hausdorff within a voxel "
                        "both ways; boundary and creases within half a voxel of the original's");
    if (r.sliver_creases > 0)
      ImGui::TextWrapped("%d edge%s at slivers of the part (angle under 10 deg, narrower than Sliver width) not taken as creases: their normals are noise",
                         r.sliver_creases, r.sliver_creases == 1 ? "" : "s");
    if (r.sheets > 1)
      ImGui::TextWrapped("%d %s, remeshed one by one%s%s", r.sheets,
                         r.fold_edges > 0 ? "sheets: the sides of a fold (Split folds)" : r.t_joint_edges > 0 ? "sheets at T-joints" : "separate pieces",
                         r.t_joint_edges > 0 || r.fold_edges > 0 ? " and joined" : "",
                         r.sheets_kept > 0 ? (", " + std::to_string(r.sheets_kept) + " too thin for the voxel kept as they were").c_str() : "");
    if (r.out_of_range > 0)
      ImGui::TextWrapped("%d element%s with an angle outside 30..150 deg%s%s", r.out_of_range, r.out_of_range == 1 ? "" : "s",
                         r.out_of_range_at_sharp_corners > 0
                             ? (" (" + std::to_string(r.out_of_range_at_sharp_corners) + " on corners of the part sharper than 30 deg)").c_str()
                             : "",
                         r.warnings.empty() ? "" : "; see the log");
    else if (!r.warnings.empty())
      ImGui::TextWrapped("%zu warning%s: see the log", r.warnings.size(), r.warnings.size() == 1 ? "" : "s");
    // The corner angles in 10-degree bins, red outside 30..150 (the thesis's targets).
    std::vector<float> x(r.angle_histogram.size()), y(r.angle_histogram.size());
    for (std::size_t b = 0; b < y.size(); ++b) x[b] = float(10 * b + 5), y[b] = float(r.angle_histogram[b]);
    PlotOptions o;
    o.x_label = "corner angle [deg]";
    o.y_label = "corners";
    o.height = 110;
    o.bars = true;
    o.bar_color = [](std::size_t b) { return b < 3 || b >= 15 ? IM_COL32(230, 80, 70, 255) : IM_COL32(90, 190, 255, 255); };
    o.readout = [&r](std::size_t b) { return std::to_string(10 * b) + ".." + std::to_string(10 * b + 10) + " deg: " + std::to_string(r.angle_histogram[b]); };
    plot_series(gui, "repair.remesh.angles", x, y, o);
  }
  draw_volume_row(gui, wb, doc, st, part);
}

}  // namespace tessera::app
