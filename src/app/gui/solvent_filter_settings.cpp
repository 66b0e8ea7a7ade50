// The solvent filter layer's settings in the workspace tree (thesis §3.6.1): the criteria with
// their intervals, and/or, the selection, the colouring; what the last evaluation found, a
// histogram of the colour value over the passing molecules in the layer's own colours, and the
// passing count over the frames played. Thin: it edits the layer's settings and touches it.
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "molecule_tree.hpp"
#include "param_widgets.hpp"
#include "tessera/app/layers/solvent_filter_layer.hpp"
#include "tessera/app/molecule_document.hpp"
#include "tessera/core/palette.hpp"

namespace tessera::app {
namespace {

const char* unit_of(mol::FilterCriterion c) {
  switch (c) {
    case mol::FilterCriterion::radius: return "radius [\xc3\x85]";
    case mol::FilterCriterion::charge: return "charge [e]";
    case mol::FilterCriterion::distance: return "distance [\xc3\x85]";
    case mol::FilterCriterion::speed: return "speed [\xc3\x85/ps]";
    default: return "value";
  }
}

// 24 bins over the passing molecules' values, each bar in the colour its molecules are drawn in.
void value_histogram(GuiState& gui, const SolventFilterLayer& layer, const std::string& key) {
  const auto& r = layer.result();
  const auto& s = layer.stats();
  const auto& rep = layer.representation();
  if (r.value.empty() || s.passed == 0 || !(s.value_hi > s.value_lo)) return;
  constexpr int bins = 24;
  std::vector<float> x(bins), y(bins, 0.0f);
  const double w = (s.value_hi - s.value_lo) / bins;
  for (int b = 0; b < bins; ++b) x[std::size_t(b)] = float(s.value_lo + (b + 0.5) * w);
  for (std::size_t k = 0; k < r.value.size(); ++k) {
    if (!r.passed[k] || !std::isfinite(r.value[k])) continue;
    y[std::size_t(std::clamp(int((r.value[k] - s.value_lo) / w), 0, bins - 1))] += 1.0f;
  }
  double lo = rep.gradient_lo, hi = rep.gradient_hi;
  if (lo == 0.0 && hi == 0.0) lo = s.value_lo, hi = s.value_hi;
  PlotOptions o;
  o.x_label = unit_of(s.value_criterion);
  o.y_label = "molecules";
  o.height = 110;
  o.bars = true;
  o.bar_color = [&](std::size_t b) {
    const double v = x[b];
    Rgba c = rep.low_color;
    if (rep.coloring == FilterColoring::gradient) c = ramp_color(Ramp::blue_white_red, hi > lo ? (v - lo) / (hi - lo) : 0.5);
    if (rep.coloring == FilterColoring::two_colour) c = v < rep.split ? rep.low_color : rep.high_color;
    return IM_COL32(red(c), green(c), blue(c), 255);
  };
  o.readout = [&](std::size_t b) {
    char t[96];
    std::snprintf(t, sizeof t, "%.2f to %.2f: %.0f molecules", x[b] - w / 2, x[b] + w / 2, y[b]);
    return std::string(t);
  };
  plot_series(gui, key + ".histogram", x, y, o);
}

bool criterion(const char* label, bool& on, const std::function<bool()>& fields) {
  bool changed = ImGui::Checkbox(label, &on);
  if (on) {
    ImGui::Indent();
    changed |= fields();
    ImGui::Unindent();
  }
  return changed;
}

}  // namespace

void draw_solvent_filter_settings(GuiState& gui, MoleculeDocument& doc, SolventFilterLayer& layer, const std::string& key) {
  auto& rep = layer.representation();
  const auto& F = solvent_filter_representation_fields;
  bool changed = false;
  push_label_width("Gradient hi");
  bool visible = layer.visible();
  if (ImGui::Checkbox("Visible", &visible)) layer.set_visible(visible);
  changed |= criterion("Radius", rep.use_radius, [&] { return draw_field(F, "radius_lo", rep) | draw_field(F, "radius_hi", rep); });
  note_item(gui, key + ".radius");
  changed |= criterion("Charge", rep.use_charge, [&] { return draw_field(F, "charge_lo", rep) | draw_field(F, "charge_hi", rep); });
  note_item(gui, key + ".charge");
  changed |= criterion("Distance to protein", rep.use_distance, [&] { return draw_field(F, "distance", rep); });
  note_item(gui, key + ".distance");
  changed |= criterion("Speed", rep.use_speed, [&] { return draw_field(F, "speed_lo", rep) | draw_field(F, "speed_hi", rep); });
  note_item(gui, key + ".speed");
  changed |= draw_field(F, "combine", rep);
  note_item(gui, key + ".combine");
  changed |= validated_input(gui, key + ".selection", "And selection", rep.selection, [&](const std::string& text) {
    if (!text.empty()) (void)doc.require_selection(text);  // throws ParseError with the column
    rep.selection = text;
  });
  changed |= draw_field(F, "include_ions", rep);
  changed |= draw_field(F, "coloring", rep);
  note_item(gui, key + ".coloring");
  if (rep.coloring == FilterColoring::gradient || rep.coloring == FilterColoring::two_colour) {
    changed |= draw_field(F, "colour_by", rep);
    if (rep.coloring == FilterColoring::gradient) changed |= draw_field(F, "gradient_lo", rep) | draw_field(F, "gradient_hi", rep);
    else changed |= draw_field(F, "split", rep);
  }
  if (rep.coloring == FilterColoring::two_colour || rep.coloring == FilterColoring::uniform) changed |= draw_field(F, "low_color", rep);
  if (rep.coloring == FilterColoring::two_colour) changed |= draw_field(F, "high_color", rep);
  changed |= draw_field(F, "radius_scale", rep);
  changed |= draw_field(F, "beside_protein", rep);
  ImGui::PopItemWidth();

  const SolventFilterStats& s = layer.stats();
  if (!s.status.ok()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.35f, 0.3f, 1));
    ImGui::TextWrapped("%s", s.status.message.c_str());
    ImGui::PopStyleColor();
  } else {
    ImGui::TextWrapped("%zu of %zu solvent molecules pass (frame %zu), %.1f ms", s.passed, s.solvent_molecules, s.frame, s.evaluate_ms);
    if (s.value_criterion != mol::FilterCriterion::none && s.passed)
      ImGui::TextWrapped("%s %.2f to %.2f", unit_of(s.value_criterion), s.value_lo, s.value_hi);
  }
  note_item(gui, key + ".counts");
  value_histogram(gui, layer, key);
  if (changed) layer.touch();
}

}  // namespace tessera::app
