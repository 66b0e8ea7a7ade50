// Line and bar plots for the panels: ImGui's PlotLines has no axes, units or x values, and its
// frame collapses to a strip when the label takes the width.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tessera/app/panels.hpp"

namespace tessera::app {

namespace {

constexpr ImU32 kBack = IM_COL32(24, 24, 30, 255);
constexpr ImU32 kAxis = IM_COL32(170, 170, 180, 255);
constexpr ImU32 kGrid = IM_COL32(60, 60, 70, 255);
constexpr ImU32 kText = IM_COL32(210, 210, 215, 255);
constexpr ImU32 kLine = IM_COL32(90, 190, 255, 255);
constexpr ImU32 kMarker = IM_COL32(255, 190, 0, 255);

/// About `target` round steps (1, 2, 5 x 10^k) covering [lo, hi].
double nice_step(double lo, double hi, int target) {
  const double raw = (hi - lo) / std::max(1, target);
  if (raw <= 0) return 1;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * mag) return m * mag;
  return 10 * mag;
}

std::string tick_label(double v, double step) {
  char b[32];
  const int decimals = step >= 1 ? 0 : int(std::ceil(-std::log10(step)));
  std::snprintf(b, sizeof b, "%.*f", std::min(decimals, 6), v);
  return b;
}

}  // namespace

PlotHit plot_series(GuiState& gui, const std::string& id, std::span<const float> x, std::span<const float> y, const PlotOptions& o) {
  PlotHit hit;
  const std::size_t n = y.size();
  const float w = std::max(80.0f, ImGui::GetContentRegionAvail().x);
  const ImVec2 p0 = ImGui::GetCursorScreenPos(), p1(p0.x + w, p0.y + o.height);
  ImGui::InvisibleButton(id.c_str(), ImVec2(w, o.height));
  note_item(gui, id);
  if (n == 0) return hit;
  auto xv = [&](std::size_t i) { return x.size() == n ? double(x[i]) : double(i); };
  double xlo = xv(0), xhi = xv(n - 1), ylo = 0, yhi = 0;
  for (float v : y) yhi = std::max(yhi, double(v)), ylo = std::min(ylo, double(v));
  if (xhi <= xlo) xhi = xlo + 1;
  if (yhi <= ylo) yhi = ylo + 1;
  const double ystep = nice_step(ylo, yhi, 4);
  yhi = std::ceil(yhi / ystep) * ystep;
  // Margins: y tick labels on the left, x tick labels and the x label below, the y label on top.
  const float fs = ImGui::GetFontSize();
  const float ml = ImGui::CalcTextSize(tick_label(yhi, ystep).c_str()).x + 8, mt = fs + 4, mb = 2 * fs + 6, mr = 8;
  const ImVec2 a(p0.x + ml, p0.y + mt), b(p1.x - mr, p1.y - mb);
  gui.items[id + ".data"] = {a.x, a.y, b.x, b.y};
  auto sx = [&](double v) { return a.x + float((v - xlo) / (xhi - xlo)) * (b.x - a.x); };
  auto sy = [&](double v) { return b.y - float((v - ylo) / (yhi - ylo)) * (b.y - a.y); };
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p0, p1, kBack);
  for (double v = ylo; v <= yhi + 1e-9 * ystep; v += ystep) {
    dl->AddLine(ImVec2(a.x, sy(v)), ImVec2(b.x, sy(v)), kGrid);
    const std::string t = tick_label(v, ystep);
    dl->AddText(ImVec2(a.x - 4 - ImGui::CalcTextSize(t.c_str()).x, sy(v) - fs / 2), kText, t.c_str());
  }
  const double xstep = nice_step(xlo, xhi, std::max(2, int((b.x - a.x) / 70)));
  for (double v = std::ceil(xlo / xstep) * xstep; v <= xhi + 1e-9 * xstep; v += xstep) {
    dl->AddLine(ImVec2(sx(v), b.y), ImVec2(sx(v), b.y + 3), kAxis);
    const std::string t = tick_label(v, xstep);
    const float tw = ImGui::CalcTextSize(t.c_str()).x;
    dl->AddText(ImVec2(std::clamp(sx(v) - tw / 2, p0.x, p1.x - tw), b.y + 3), kText, t.c_str());
  }
  dl->AddLine(ImVec2(a.x, a.y), ImVec2(a.x, b.y), kAxis);
  dl->AddLine(ImVec2(a.x, b.y), ImVec2(b.x, b.y), kAxis);
  dl->AddText(ImVec2(p0.x + 4, p0.y + 2), kText, o.y_label);
  dl->AddText(ImVec2(b.x - ImGui::CalcTextSize(o.x_label).x, p1.y - fs - 2), kText, o.x_label);
  dl->PushClipRect(a, ImVec2(b.x + 1, b.y + 1), true);
  if (o.bars) {
    const float bw = (b.x - a.x) / float(n);
    for (std::size_t i = 0; i < n; ++i) {
      const float x0 = a.x + bw * float(i);
      dl->AddRectFilled(ImVec2(x0 + (bw > 3 ? 0.5f : 0), sy(y[i])), ImVec2(x0 + bw - (bw > 3 ? 0.5f : 0), b.y),
                        o.bar_color ? o.bar_color(i) : kLine);
    }
  } else {
    std::vector<ImVec2> pts(n);
    for (std::size_t i = 0; i < n; ++i) pts[i] = ImVec2(sx(xv(i)), sy(y[i]));
    dl->AddPolyline(pts.data(), int(n), kLine, 0, 2.0f);
  }
  auto index_at = [&](float mx) {
    if (o.bars) return std::clamp(int((mx - a.x) / (b.x - a.x) * float(n)), 0, int(n) - 1);
    const double v = xlo + double(mx - a.x) / double(b.x - a.x) * (xhi - xlo);
    std::size_t best = 0;
    for (std::size_t i = 1; i < n; ++i)
      if (std::abs(xv(i) - v) < std::abs(xv(best) - v)) best = i;
    return int(best);
  };
  auto index_x = [&](int i) { return o.bars ? a.x + (b.x - a.x) * (float(i) + 0.5f) / float(n) : sx(xv(std::size_t(i))); };
  if (o.marker >= 0 && std::size_t(o.marker) < n) dl->AddLine(ImVec2(index_x(o.marker), a.y), ImVec2(index_x(o.marker), b.y), kMarker, 1.5f);
  if (ImGui::IsItemHovered()) {
    const ImVec2 m = ImGui::GetIO().MousePos;
    hit.hovered = index_at(m.x);
    dl->AddLine(ImVec2(index_x(hit.hovered), a.y), ImVec2(index_x(hit.hovered), b.y), IM_COL32(255, 255, 255, 140));
    if (!o.bars) dl->AddCircleFilled(ImVec2(index_x(hit.hovered), sy(y[std::size_t(hit.hovered)])), 3.5f, IM_COL32(255, 255, 255, 255));
    if (o.readout) ImGui::SetTooltip("%s", o.readout(std::size_t(hit.hovered)).c_str());
    if (ImGui::IsItemClicked(ImGuiMouseButton_Left)) hit.clicked = hit.hovered;
  }
  dl->PopClipRect();
  return hit;
}

}  // namespace tessera::app
