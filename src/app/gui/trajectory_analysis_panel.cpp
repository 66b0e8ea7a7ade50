// RMSD over time and RMSF per residue: each runs as a job over its own reader, so playback and
// the UI go on while the whole trajectory streams past.
#include <imgui.h>

#include <cstdio>

#include "tessera/app/molecule_document.hpp"
#include "tessera/app/panels.hpp"
#include "tessera/mol/analysis/rmsd.hpp"
#include "tessera/mol/selection/selection.hpp"

namespace tessera::app {

namespace {

MoleculeDocument* trajectory_document(Workbench& wb) {
  auto* m = wb.active_document_as<MoleculeDocument>();
  return m && m->has_trajectory() ? m : nullptr;
}

bool input(const char* label, std::string& value) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s", value.c_str());
  if (!ImGui::InputText(label, buf, sizeof buf)) return false;
  value = buf;
  return true;
}

}  // namespace

void draw_trajectory_analysis_panel(Workbench& wb, GuiState& gui) {
  MoleculeDocument* doc = wb.active_kind() == WorkspaceKind::mol ? trajectory_document(wb) : nullptr;
  if (!doc) return;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + vp->Size.x - 380, vp->Pos.y + 30), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(370, 420), ImGuiCond_FirstUseEver);
  ImGui::Begin("Trajectory analysis");
  const bool busy = wb.jobs.busy();
  input("RMSD selection", gui.rmsd_selection);
  ImGui::BeginDisabled(busy);
  if (ImGui::Button("RMSD over time")) {
    try {
      auto atoms = mol::Selection(gui.rmsd_selection).evaluate(doc->molecule());
      auto path = doc->player()->path();
      auto n = doc->molecule().atom_count();
      auto out = std::make_shared<std::vector<float>>();
      wb.jobs.submit("RMSD " + gui.rmsd_selection,
                     [atoms, path, n, out](Progress& p) {
                       auto reader = open_trajectory_reader(path, n);
                       auto r = mol::rmsd_over_time(*reader, {.selection = atoms}, p);
                       out->assign(r.rmsd_angstrom.begin(), r.rmsd_angstrom.end());
                     },
                     [&gui, &wb, out](const Status& s) {
                       if (s.ok()) gui.rmsd = out;
                       else if (s.code != StatusCode::cancelled) wb.log.error(s.message);
                     });
    } catch (const Error& e) {
      wb.log.error(e.what());
    }
  }
  ImGui::EndDisabled();
  if (gui.rmsd && !gui.rmsd->empty()) {
    float hi = 0;
    for (float v : *gui.rmsd) hi = std::max(hi, v);
    char label[64];
    std::snprintf(label, sizeof label, "RMSD, max %.2f A", hi);
    ImGui::PlotLines("##rmsd", gui.rmsd->data(), int(gui.rmsd->size()), 0, label, 0.0f, hi * 1.1f, ImVec2(-1, 110));
  }
  ImGui::Separator();
  input("RMSF fit on", gui.rmsf_fit);
  ImGui::BeginDisabled(busy);
  if (ImGui::Button("RMSF per atom")) {
    std::string fit = gui.rmsf_fit;
    auto values = std::make_shared<std::vector<float>>();
    wb.jobs.submit("RMSF", [doc, fit, values](Progress& p) { *values = doc->rmsf_values(fit, p); },
                   [&gui, &wb, doc, values, fit](const Status& s) {
                     if (!s.ok()) { if (s.code != StatusCode::cancelled) wb.log.error(s.message); return; }
                     doc->apply_rmsf(std::move(*values), fit);
                     const auto& m = doc->molecule();
                     gui.rmsf_per_residue.assign(m.residue_count(), 0.0f);
                     for (std::size_t r = 0; r < m.residue_count(); ++r) {
                       const auto& res = m.residues[r];
                       float sum = 0;
                       for (std::uint32_t a = 0; a < res.atom_count; ++a) sum += doc->per_atom_values()[res.first_atom + a];
                       gui.rmsf_per_residue[r] = res.atom_count ? sum / float(res.atom_count) : 0.0f;
                     }
                     for (auto* layer : doc->atom_layers()) {
                       layer->representation().color = mol::ColorScheme::per_atom;
                       layer->touch();
                     }
                   });
  }
  ImGui::EndDisabled();
  if (!gui.rmsf_per_residue.empty())
    ImGui::PlotHistogram("##rmsf", gui.rmsf_per_residue.data(), int(gui.rmsf_per_residue.size()), 0, "RMSF per residue [A]",
                         0.0f, FLT_MAX, ImVec2(-1, 110));
  ImGui::End();
}

}  // namespace tessera::app
