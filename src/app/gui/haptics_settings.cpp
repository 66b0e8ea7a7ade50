// The haptics layer in the workspace tree (thesis §3.5, docs/haptics.md): device (virtual or a
// detected HID device, hot-plugged), Start / Stop, mode, the tracking and coupling parameters,
// what the servo measures and a live plot of force and tracking error. Thin: it edits the
// layer's settings and calls start/stop; the layer and its servo thread do the rest.
#include <imgui.h>

#include <array>
#include <chrono>
#include <cstdio>

#include "molecule_tree.hpp"
#include "param_widgets.hpp"
#include "tessera/app/layers/haptics_layer.hpp"
#include "tessera/app/molecule_document.hpp"
#include "tessera/app/workbench.hpp"
#include "tessera/haptics/device_watcher.hpp"

namespace tessera::app {

namespace {

// The devices hidapi sees, re-enumerated about once a second (hot-plug), shared by every panel.
const std::vector<haptics::HidDeviceInfo>& detected_devices() {
  static haptics::DeviceWatcher watcher;
  static auto last = std::chrono::steady_clock::time_point{};
  const auto now = std::chrono::steady_clock::now();
  if (now - last > std::chrono::seconds(1)) {
    last = now;
    watcher.poll();
  }
  return watcher.devices();
}

std::string atom_label(const MoleculeDocument& doc, std::uint32_t atom) {
  const auto& m = doc.molecule();
  if (atom >= m.atom_count()) return "-";
  const auto& r = m.residues[m.residue[atom]];
  char b[96];
  std::snprintf(b, sizeof b, "%s %d %s", r.name.c_str(), r.resid, m.name[atom].c_str());
  return b;
}

}  // namespace

void update_haptics(Workbench& wb) {
  const double now = haptics::steady_seconds();
  for (auto& d : wb.workspace(WorkspaceKind::mol).documents)
    if (auto* m = dynamic_cast<MoleculeDocument*>(d.get()))
      for (auto* h : m->layers().all_of<HapticsLayer>()) {
        h->frame(now);
        for (auto& line : h->take_log()) wb.log.info(line);
      }
}

void draw_haptics_settings(GuiState& gui, MoleculeDocument& doc, HapticsLayer& layer, const std::string& key) {
  auto& rep = layer.representation();
  bool changed = false;
  push_label_width("Stiffness [N/mm]");
  bool visible = layer.visible();
  if (ImGui::Checkbox("Visible", &visible)) layer.set_visible(visible);

  // Device: the virtual hand or what hidapi sees; only the families a backend drives.
  const auto& devices = detected_devices();
  std::string current = rep.device == "virtual" || rep.device.empty() ? "virtual (mouse)" : rep.device;
  for (const auto& d : devices)
    if (d.path == rep.device) current = d.product + " (" + haptics::to_string(*d.family) + ")";
  ImGui::BeginDisabled(layer.running());
  if (ImGui::BeginCombo("Device", current.c_str())) {
    if (ImGui::Selectable("virtual (mouse)", rep.device == "virtual")) rep.device = "virtual", changed = true;
    for (const auto& d : devices) {
      if (!d.family) continue;
      const std::string label = d.product + " (" + haptics::to_string(*d.family) + ")##" + d.path;
      if (ImGui::Selectable(label.c_str(), d.path == rep.device)) rep.device = d.path, changed = true;
    }
    ImGui::EndCombo();
  }
  ImGui::EndDisabled();
  note_item(gui, key + ".device");
  if (!layer.running()) {
    if (ImGui::Button("Start")) {
      try {
        layer.start();
      } catch (const Error& e) {
        gui.status = e.what();
      }
    }
  } else if (ImGui::Button("Stop")) {
    layer.stop();  // its log line goes out with the next update_haptics
  }
  note_item(gui, key + ".start");

  changed |= draw_field(haptics::haptic_coupling_fields, "mode", layer.coupling());
  note_item(gui, key + ".mode");
  changed |= draw_field(mol::haptic_tracking_fields, "motion_scale", layer.tracking());
  note_item(gui, key + ".scale");
  changed |= draw_field(mol::haptic_tracking_fields, "interpolation", layer.tracking());
  changed |= draw_field(mol::haptic_tracking_fields, "smoothing_frames", layer.tracking());
  changed |= draw_field(haptics::haptic_coupling_fields, "stiffness", layer.coupling());
  note_item(gui, key + ".stiffness");
  changed |= draw_field(haptics::haptic_coupling_fields, "damping", layer.coupling());
  if (layer.coupling().mode == haptics::HapticMode::feel) {
    changed |= draw_field(haptics_representation_fields, "surface", rep);
    note_item(gui, key + ".surface");
    changed |= draw_field(mol::haptics::haptic_contact_fields, "friction", layer.contact());
    changed |= draw_field(mol::haptics::haptic_charge_fields, "cursor_charge", layer.charge());
    changed |= draw_field(haptics_representation_fields, "property", rep);
    if (rep.property != HapticProperty::none) {
      changed |= draw_field(haptics_representation_fields, "channel", rep);
      changed |= draw_field(haptics_representation_fields, "property_lo", rep);
      changed |= draw_field(haptics_representation_fields, "property_hi", rep);
      changed |= draw_field(haptics_representation_fields, "property_gain", rep);
    }
  }
  if (ImGui::TreeNode("More")) {
    changed |= draw_fields(haptics::haptic_coupling_fields, layer.coupling(), std::array<std::string_view, 3>{"mode", "stiffness", "damping"});
    changed |= draw_field(haptics_representation_fields, "selection", rep);
    changed |= draw_field(haptics_representation_fields, "stylus_radius", rep);
    changed |= draw_field(haptics_representation_fields, "mouse_drives_stylus", rep);
    ImGui::TreePop();
  }
  ImGui::PopItemWidth();

  const HapticsStatus& s = layer.status();
  if (layer.running()) {
    ImGui::TextWrapped("%s: %.0f Hz, jitter p99 %.0f \xc2\xb5s%s", s.device.c_str(), s.servo.rate_hz, s.servo.jitter_p99_us,
                       s.servo.realtime ? " (real-time)" : "");
    note_item(gui, key + ".servo");
    ImGui::TextWrapped("force %.2f N, tracking error %.3f \xc3\x85%s", s.force_n, s.tracking_error_a, s.path_loading ? " (reading path)" : "");
    if (s.in_contact) ImGui::TextWrapped("touching %s", atom_label(doc, s.contact_atom).c_str());
    if (!s.message.empty()) ImGui::TextWrapped("%s", s.message.c_str());
    note_item(gui, key + ".message");
    if (!s.fault.empty()) ImGui::TextColored(ImVec4(1, 0.35f, 0.3f, 1), "%s", s.fault.c_str());
    const HapticsPlot& p = layer.plot();
    if (p.t_s.size() > 1) {
      std::vector<float> t(p.t_s.size());
      for (std::size_t i = 0; i < t.size(); ++i) t[i] = p.t_s[i] - p.t_s.back();  // seconds before now
      plot_series(gui, key + ".force_plot", t, p.force_n, {.x_label = "t [s]", .y_label = "force [N]", .height = 110});
      plot_series(gui, key + ".error_plot", t, p.error_a, {.x_label = "t [s]", .y_label = "tracking error [\xc3\x85]", .height = 110});
    }
    if (layer.virtual_device() && rep.mouse_drives_stylus)
      ImGui::TextWrapped("The mouse over the view moves the stylus (wheel: depth); hold G to press its button.");
  } else {
    ImGui::TextWrapped("Start drives the stylus from the device; a press grabs the %s atom.",
                       layer.coupling().mode == haptics::HapticMode::feel ? "touched" : "nearest");
  }
  if (changed) layer.touch();
}

}  // namespace tessera::app
