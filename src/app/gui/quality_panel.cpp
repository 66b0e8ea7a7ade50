// [SECTION] quality inspector  [SECTION] picking and selection
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tessera/app/layers/quality_layer.hpp"
#include "tessera/app/layers/registry.hpp"
#include "tessera/app/mesh_document.hpp"
#include "tessera/app/mesh_edits.hpp"
#include "tessera/app/picking/mesh_picking.hpp"
#include "tessera/app/panels.hpp"
#include "tessera/fe/quality/quality_report.hpp"

namespace tessera::app {

namespace {

MeshDocument* active_mesh(Workbench& wb) {
  return wb.active_kind() == WorkspaceKind::fe ? wb.active_document_as<MeshDocument>() : nullptr;
}

ImU32 im_color(Rgba c) { return IM_COL32(red(c), green(c), blue(c), alpha(c)); }

void legend(const QualityLayer& q) {
  auto p = q.color_params();
  auto lg = fe::make_legend(p, fe::metric_name(q.params().metric));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  ImVec2 o = ImGui::GetCursorScreenPos();
  const float w = ImGui::GetContentRegionAvail().x, h = 14;
  for (int i = 0; i < 64; ++i) {
    float t0 = float(i) / 64, t1 = float(i + 1) / 64;
    dl->AddRectFilled(ImVec2(o.x + t0 * w, o.y), ImVec2(o.x + t1 * w, o.y + h), im_color(fe::ramp_color(p.ramp, t0)));
  }
  for (const auto& t : lg.ticks) {
    float x = o.x + float(t.position) * w;
    dl->AddLine(ImVec2(x, o.y + h), ImVec2(x, o.y + h + 4), IM_COL32(220, 220, 220, 255));
    dl->AddText(ImVec2(x - 8, o.y + h + 4), IM_COL32(220, 220, 220, 255), t.label.c_str());
  }
  ImGui::Dummy(ImVec2(w, h + 20));
}

/// Bars coloured as the elements in the viewport, dashed lines at the hard limit (red) and the
/// target (yellow), a log scale because the best bin usually dwarfs the rest, and a tooltip per
/// bin. ImGui's PlotHistogram has neither colours nor limits.
void histogram(const fe::Histogram& h, const fe::QualityColorParams& p, const fe::MetricLimits& lim, bool log_scale) {
  const int n = int(h.counts.size());
  if (n == 0) return;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 o = ImGui::GetCursorScreenPos();
  const float w = std::max(60.0f, ImGui::GetContentRegionAvail().x), ht = 90, axis = 16;
  dl->AddRectFilled(o, ImVec2(o.x + w, o.y + ht), IM_COL32(30, 30, 36, 255));
  int peak = 1;
  for (int c : h.counts) peak = std::max(peak, c);
  auto bar_height = [&](int c) {
    if (c <= 0) return 0.0f;
    const double f = log_scale ? std::log10(1.0 + c) / std::log10(1.0 + peak) : double(c) / peak;
    return float(f) * (ht - 4);
  };
  auto x_of = [&](double v) { return o.x + float((v - h.lo) / (h.hi - h.lo)) * w; };
  const double span = p.hi - p.lo;
  for (int i = 0; i < n; ++i) {
    const double v = h.lo + (i + 0.5) * h.bin_width();
    const double t = span != 0 ? std::clamp((v - p.lo) / span, 0.0, 1.0) : 0.0;
    const float x0 = o.x + w * float(i) / float(n), x1 = o.x + w * float(i + 1) / float(n);
    dl->AddRectFilled(ImVec2(x0 + 1, o.y + ht - bar_height(h.counts[std::size_t(i)])), ImVec2(x1 - 1, o.y + ht),
                      im_color(fe::ramp_color(p.ramp, t)));
  }
  auto limit_line = [&](std::optional<double> v, ImU32 col) {
    if (!v || *v < h.lo || *v > h.hi) return;
    const float x = x_of(*v);
    for (float y = o.y; y < o.y + ht; y += 6) dl->AddLine(ImVec2(x, y), ImVec2(x, std::min(y + 3, o.y + ht)), col, 2.0f);
  };
  limit_line(lim.target_min, IM_COL32(240, 200, 40, 255));
  limit_line(lim.target_max, IM_COL32(240, 200, 40, 255));
  limit_line(lim.hard_min, IM_COL32(228, 26, 28, 255));
  limit_line(lim.hard_max, IM_COL32(228, 26, 28, 255));
  char b[64];
  std::snprintf(b, sizeof b, "%.3g", h.lo);
  dl->AddText(ImVec2(o.x, o.y + ht + 1), IM_COL32(200, 200, 200, 255), b);
  std::snprintf(b, sizeof b, "%.3g", h.hi);
  dl->AddText(ImVec2(o.x + w - ImGui::CalcTextSize(b).x, o.y + ht + 1), IM_COL32(200, 200, 200, 255), b);
  ImGui::InvisibleButton("##hist", ImVec2(w, ht + axis));
  if (ImGui::IsItemHovered()) {
    const int i = std::clamp(int((ImGui::GetIO().MousePos.x - o.x) / w * float(n)), 0, n - 1);
    ImGui::SetTooltip("%.4g .. %.4g: %d elements\n(%d below, %d above the plotted range)", h.lo + i * h.bin_width(),
                      h.lo + (i + 1) * h.bin_width(), h.counts[std::size_t(i)], h.below, h.above);
  }
}

}  // namespace

void draw_quality_panel(Workbench& wb, GuiState& gui) {
  MeshDocument* d = active_mesh(wb);
  if (!d) return;
  QualityLayer& ql = d->quality_colors();
  auto& rep = ql.params();
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + vp->Size.x - 380, vp->Pos.y + 30), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(370, 560), ImGuiCond_FirstUseEver);
  ImGui::Begin("Quality");
  bool colors = false;
  bool by_metric = ql.visible();
  if (ImGui::Checkbox("Colour by metric", &by_metric)) ql.set_visible(by_metric);
  int mi = int(rep.metric);
  const char* names[fe::metric_count];
  for (int i = 0; i < fe::metric_count; ++i) names[i] = fe::metric_name(fe::all_metrics[std::size_t(i)]);
  if (ImGui::Combo("Metric", &mi, names, fe::metric_count)) {
    rep.metric = fe::Metric(mi);
    rep.range_lo.reset();
    rep.range_hi.reset();
    colors = true;
  }
  auto p = ql.color_params();
  float range[2] = {float(p.lo), float(p.hi)};
  if (ImGui::InputFloat2("Range", range)) {
    rep.range_lo = range[0];
    rep.range_hi = range[1];
    colors = true;
  }
  colors |= ImGui::Checkbox("Failing in red", &rep.highlight_failing);
  auto overlay = [&](const char* label, const char* type) {  // shows the overlay layer, adding it if removed
    Layer* l = d->layers().find(type);
    bool on = l && l->visible();
    if (!ImGui::Checkbox(label, &on)) return;
    if (!l) l = &d->layers().add(make_mesh_layer(type, *d));
    l->set_visible(on);
  };
  overlay("Warped quad diagonals (Fig. 2.11)", "warp_diagonals");
  overlay("Boundary edges", "boundary_edges");
  ImGui::SameLine();
  overlay("T-joints", "nonmanifold_edges");
  if (ql.visible()) legend(ql);

  const auto& q = d->require_quality();
  const auto& crit = q.report.criteria[std::size_t(rep.metric)];
  ImGui::Separator();
  ImGui::TextWrapped("%d shells (%d quads, %d trias), %d violate a hard limit", q.report.shells, q.report.quads, q.report.trias,
                     q.report.hard_failing_elements);
  ImGui::TextWrapped("%s: %d beyond hard limit, %d outside target, worst %.4g", fe::metric_name(rep.metric), crit.hard_failing,
                     crit.target_failing, crit.worst);
  histogram(crit.histogram, p, d->quality_profile()[rep.metric], gui.histogram_log);
  ImGui::Checkbox("Log scale", &gui.histogram_log);
  if (ImGui::BeginTable("parts", 4, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY, ImVec2(0, 150))) {
    ImGui::TableSetupColumn("PID");
    ImGui::TableSetupColumn("shells");
    ImGui::TableSetupColumn("failing");
    ImGui::TableSetupColumn("worst");
    ImGui::TableHeadersRow();
    for (const auto& part : q.report.parts) {
      const auto& c = part.criteria[std::size_t(rep.metric)];
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Text("%lld %s", static_cast<long long>(part.part_id), part.name.c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%d", part.shells);
      ImGui::TableNextColumn();
      ImGui::Text("%d", c.hard_failing);
      ImGui::TableNextColumn();
      ImGui::Text("%.4g", c.worst);
    }
    ImGui::EndTable();
  }
  ImGui::Separator();
  ImGui::Checkbox("Box/lasso select elements (off: nodes)", &gui.select_elements);
  ImGui::TextDisabled("click: pick   Ctrl+drag: box   Alt+drag: lasso");
  const auto& sel = d->selection();
  ImGui::Checkbox("Visible only", &gui.select_visible_only);
  ImGui::Text("selected: %zu elements, %zu nodes", sel.shells.size(), sel.nodes.size());
  ImGui::SameLine();
  if (ImGui::SmallButton("Clear")) d->clear_selection();
  if (!sel.nodes.empty() || !sel.shells.empty()) {
    ImGui::InputScalarN("Offset", ImGuiDataType_Double, gui.move_offset, 3);
    ImGui::SameLine();
    if (ImGui::Button("Move")) {
      const auto n = translate_selection(wb.undo, *d, {gui.move_offset[0], gui.move_offset[1], gui.move_offset[2]});
      gui.status = "moved " + std::to_string(n) + " nodes (Ctrl+Z undoes)";
    }
  }
  if (gui.pick && gui.pick->shell >= 0) {
    const auto& m = d->model();
    auto s = std::size_t(gui.pick->shell);
    auto e = q.quality.field.element(s);
    ImGui::Text("element %lld (%s), part %lld", static_cast<long long>(m.shell_id(s)), m.shell_type(s).c_str(),
                static_cast<long long>(m.part(std::size_t(m.shell_part(s))).id));
    for (fe::Metric metric : fe::all_metrics) ImGui::BulletText("%s = %.4g", fe::metric_name(metric), e.value(metric));
    auto n = std::size_t(gui.pick->node);
    auto pos = m.node_position(n);
    ImGui::Text("node %lld at (%.4g, %.4g, %.4g)", static_cast<long long>(m.node_id(n)), pos.x, pos.y, pos.z);
  }
  ImGui::End();
  if (colors) ql.touch();
}

// [SECTION] picking and selection

void viewport_pick(Workbench& wb, GuiState& gui, double x, double y, double aspect) {
  MeshDocument* d = active_mesh(wb);
  if (!d) return;
  glm::dvec3 o, dir;
  wb.camera().ray(x, y, aspect, o, dir);
  if (auto p = pick(*d, o, dir)) gui.pick = GuiState::Pick{wb.active().current, p->shell, p->node, p->point};
  else gui.pick.reset();
}

void viewport_select(Workbench& wb, GuiState& gui, std::span<const glm::dvec2> polygon, double aspect, bool add) {
  MeshDocument* d = active_mesh(wb);
  if (!d) return;
  glm::dmat4 vp = wb.camera().proj(aspect) * wb.camera().view();
  std::size_t n = select_in_polygon(*d, polygon, vp, gui.select_elements, add, gui.select_visible_only);
  gui.status = "selected " + std::to_string(n) + (gui.select_elements ? " elements" : " nodes");
}

}  // namespace tessera::app
