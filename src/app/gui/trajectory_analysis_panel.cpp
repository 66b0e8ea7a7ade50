// RMSD over time and RMSF per residue: each runs as a job over its own reader, so playback and
// the UI go on while the whole trajectory streams past; the panel shows the job's progress with
// Cancel, and plots that span the panel, with axes in ps and Å, a read-out and click-to-frame.
#include <imgui.h>

#include <cstdio>

#include "tessera/app/molecule_document.hpp"
#include "tessera/app/panels.hpp"
#include "tessera/core/palette.hpp"
#include "tessera/io/traj/open_trajectory.hpp"
#include "tessera/mol/analysis/rmsd.hpp"
#include "tessera/mol/selection/selection.hpp"

namespace tessera::app {

namespace {

MoleculeDocument* trajectory_document(Workbench& wb) {
  auto* m = wb.active_document_as<MoleculeDocument>();
  return m && m->has_trajectory() ? m : nullptr;
}

ImU32 im_color(Rgba c) { return IM_COL32(red(c), green(c), blue(c), 255); }


void ramp_legend(GuiState& gui, float lo, float hi, const char* title) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 o = ImGui::GetCursorScreenPos();
  const float w = ImGui::GetContentRegionAvail().x, h = 12, fs = ImGui::GetFontSize();
  for (int i = 0; i < 64; ++i)
    dl->AddRectFilled(ImVec2(o.x + w * float(i) / 64, o.y), ImVec2(o.x + w * float(i + 1) / 64, o.y + h),
                      im_color(ramp_color(Ramp::viridis, (i + 0.5) / 64.0)));
  char a[32], b[32];
  std::snprintf(a, sizeof a, "%.2f", lo);
  std::snprintf(b, sizeof b, "%.2f", hi);
  const ImU32 text = ImGui::GetColorU32(ImGuiCol_Text);
  dl->AddText(ImVec2(o.x, o.y + h + 2), text, a);
  dl->AddText(ImVec2(o.x + (w - ImGui::CalcTextSize(title).x) / 2, o.y + h + 2), text, title);
  dl->AddText(ImVec2(o.x + w - ImGui::CalcTextSize(b).x, o.y + h + 2), text, b);
  ImGui::Dummy(ImVec2(w, h + fs + 4));
  note_item(gui, "analysis.rmsf_legend");
}

void start_rmsd(Workbench& wb, GuiState& gui, MoleculeDocument& doc) {
  try {
    auto atoms = mol::Selection(gui.rmsd_selection).evaluate(doc.molecule());
    auto path = doc.player()->path();
    auto n = doc.molecule().atom_count();
    auto out = std::make_shared<mol::RmsdResult>();
    gui.rmsd_job = wb.jobs.submit("RMSD " + gui.rmsd_selection,
                                  [atoms, path, n, out](Progress& p) {
                                    p.set_stage("RMSD");
                                    auto reader = open_trajectory_reader(path, n);
                                    *out = mol::rmsd_over_time(*reader, {.selection = atoms}, p);
                                    if (out->status.code == StatusCode::cancelled) throw Cancelled();
                                  },
                                  [&gui, &wb, out, sel = gui.rmsd_selection](const Status& s) {
                                    if (!s.ok()) {
                                      if (s.code != StatusCode::cancelled) wb.log.error(s.message);
                                      return;
                                    }
                                    if (!out->status.ok()) wb.log.warning(out->status.message);
                                    gui.rmsd = std::make_shared<std::vector<float>>(out->rmsd_angstrom.begin(), out->rmsd_angstrom.end());
                                    gui.rmsd_time_ps.assign(out->time_ps.begin(), out->time_ps.end());
                                    wb.log.info("RMSD (" + sel + ") over " + std::to_string(gui.rmsd->size()) + " frame" +
                                                (gui.rmsd->size() == 1 ? "" : "s"));
                                  });
  } catch (const Error& e) {
    wb.log.error(e.what());
  }
}

void start_rmsf(Workbench& wb, GuiState& gui, MoleculeDocument* doc) {
  std::string fit = gui.rmsf_fit;
  auto values = std::make_shared<std::vector<float>>();
  gui.rmsf_job = wb.jobs.submit(
      "RMSF", [doc, fit, values](Progress& p) { p.set_stage("RMSF"); *values = doc->rmsf_values(fit, p); },
      [&gui, &wb, doc, values, fit](const Status& s) {
        if (!s.ok()) { if (s.code != StatusCode::cancelled) wb.log.error(s.message); return; }
        doc->apply_rmsf(std::move(*values), fit);
        const auto& m = doc->molecule();
        const auto& v = doc->per_atom_values();
        gui.rmsf_per_residue.assign(m.residue_count(), 0.0f);
        for (std::size_t r = 0; r < m.residue_count(); ++r) {
          const auto& res = m.residues[r];
          float sum = 0;
          for (std::uint32_t a = 0; a < res.atom_count; ++a) sum += v[res.first_atom + a];
          gui.rmsf_per_residue[r] = res.atom_count ? sum / float(res.atom_count) : 0.0f;
        }
        for (auto* layer : doc->atom_layers()) {
          layer->representation().color = mol::ColorScheme::per_atom;
          layer->touch();
        }
        // The colour range the document uses: over the atoms the first representation shows.
        gui.rmsf_lo = gui.rmsf_hi = 0;
        try {
          const auto layers = doc->atom_layers();
          const auto& atoms = layers.empty() ? doc->require_selection("all") : layers.front()->atoms();
          if (!atoms.empty()) {
            gui.rmsf_lo = gui.rmsf_hi = v[atoms[0]];
            for (auto a : atoms) gui.rmsf_lo = std::min(gui.rmsf_lo, v[a]), gui.rmsf_hi = std::max(gui.rmsf_hi, v[a]);
          }
        } catch (const Error&) {
        }
        if (gui.rmsf_hi <= gui.rmsf_lo) gui.rmsf_hi = gui.rmsf_lo + 1.0f;
      });
}

}  // namespace

void draw_trajectory_analysis_panel(Workbench& wb, GuiState& gui) {
  MoleculeDocument* doc = wb.active_kind() == WorkspaceKind::mol ? trajectory_document(wb) : nullptr;
  if (!doc) return;
  begin_tiled(gui, "Trajectory analysis", gui.tiles.inspector);
  ImGui::PushItemWidth(-ImGui::CalcTextSize("Selection").x - ImGui::GetStyle().ItemInnerSpacing.x);
  ImGui::TextUnformatted("RMSD over time");
  auto valid = [&](std::string& target) {
    return [&, doc](const std::string& s) { (void)mol::Selection(s).evaluate(doc->molecule()); target = s; };
  };
  validated_input(gui, "analysis.rmsd_selection", "Selection##rmsd", gui.rmsd_selection, valid(gui.rmsd_selection));
  ImGui::BeginDisabled(gui.rmsd_job != 0);  // other jobs only queue it
  const bool rmsd_clicked = ImGui::Button("Compute RMSD");
  note_item(gui, "analysis.rmsd");
  ImGui::EndDisabled();
  if (rmsd_clicked) start_rmsd(wb, gui, *doc);
  job_progress(wb, gui, gui.rmsd_job, "analysis");
  if (gui.rmsd && !gui.rmsd->empty()) {
    const auto& r = *gui.rmsd;
    const bool timed = gui.rmsd_time_ps.size() == r.size() && r.size() > 1 && gui.rmsd_time_ps.back() > gui.rmsd_time_ps.front();
    PlotOptions o;
    o.x_label = timed ? "time [ps]" : "frame";
    o.y_label = "RMSD [\xc3\x85]";
    o.marker = int(doc->player()->frame());
    o.readout = [&](std::size_t i) {
      char b[128];
      std::snprintf(b, sizeof b, "frame %zu, t = %.2f ps\nRMSD %.3f \xc3\x85\nclick: show this frame", i,
                    i < gui.rmsd_time_ps.size() ? gui.rmsd_time_ps[i] : 0.0f, r[i]);
      return std::string(b);
    };
    auto hit = plot_series(gui, "analysis.rmsd_plot", timed ? std::span<const float>(gui.rmsd_time_ps) : std::span<const float>{}, r, o);
    if (hit.clicked >= 0) doc->player()->set_frame(std::size_t(hit.clicked), std::size_t(hit.clicked) < doc->player()->frame() ? -1 : +1);
  }
  ImGui::Separator();
  ImGui::TextUnformatted("RMSF per residue (colours the atoms)");
  validated_input(gui, "analysis.rmsf_fit", "Fit on##rmsf", gui.rmsf_fit, valid(gui.rmsf_fit));
  ImGui::BeginDisabled(gui.rmsf_job != 0);
  const bool rmsf_clicked = ImGui::Button("Compute RMSF");
  note_item(gui, "analysis.rmsf");
  ImGui::EndDisabled();
  if (rmsf_clicked) start_rmsf(wb, gui, doc);
  job_progress(wb, gui, gui.rmsf_job, "analysis.rmsf");
  if (!gui.rmsf_per_residue.empty()) {
    const auto& m = doc->molecule();
    PlotOptions o;
    o.bars = true;
    o.x_label = "residue";
    o.y_label = "RMSF [\xc3\x85]";
    o.bar_color = [&](std::size_t i) {
      const double t = (gui.rmsf_per_residue[i] - gui.rmsf_lo) / double(gui.rmsf_hi - gui.rmsf_lo);
      return im_color(ramp_color(Ramp::viridis, std::clamp(t, 0.0, 1.0)));
    };
    o.readout = [&](std::size_t i) {
      char b[128];
      const auto& res = m.residues[i];
      std::snprintf(b, sizeof b, "%s %d: %.3f \xc3\x85 (mean over %u atoms)", res.name.c_str(), res.resid, gui.rmsf_per_residue[i],
                    unsigned(res.atom_count));
      return std::string(b);
    };
    plot_series(gui, "analysis.rmsf_plot", {}, gui.rmsf_per_residue, o);
    ramp_legend(gui, gui.rmsf_lo, gui.rmsf_hi, "atom colour: RMSF [\xc3\x85]");
  }
  ImGui::PopItemWidth();
  ImGui::End();
}

}  // namespace tessera::app
