// The in-app file browser: open (files tessera reads, a trajectory offered to the structures it
// fits) and save (a session, or a mesh document as a deck); the folder is kept in imgui.ini.
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cstdio>

#include "file_actions.hpp"
#include "tessera/app/mesh_document.hpp"
#include "tessera/io/traj/open_trajectory.hpp"

namespace tessera::app {

namespace fs = std::filesystem;

namespace {

// A trajectory chosen in the browser is offered for each open structure it fits.
void trajectory_offer(Workbench& wb, GuiState& gui, const fs::path& p) {
  auto& b = gui.browser;
  if (b.probed != p) {
    b.probed = p;
    b.probe = {};
    try {
      b.probe = wb.trajectory_fit(io::open_trajectory(p)->atom_count());
    } catch (const Error& e) {
      b.probe.message = e.what();
    }
  }
  const auto& docs = wb.workspace(WorkspaceKind::mol).documents;
  for (auto i : b.probe.molecules) {
    if (i >= docs.size()) continue;
    if (ImGui::SmallButton(("Attach to " + docs[i]->path.filename().string()).c_str())) {
      gui.pending_attaches.push_back({p, i});
      b.open = false;
    }
    ImGui::SameLine();
  }
  if (!b.probe.message.empty()) ImGui::TextColored(ImVec4(1, 0.45f, 0.35f, 1), "%s", b.probe.message.c_str());
  else ImGui::NewLine();
}

// One listing per folder visit: sniffing unknown extensions reads each file's head.
void list_folder(FileBrowser& b) {
  b.listing.clear();
  b.listed_dir = b.dir;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(b.dir, fs::directory_options::skip_permission_denied, ec)) {
    const auto name = e.path().filename().string();
    if (name.starts_with(".")) continue;
    std::error_code ec2;
    const bool dir = e.is_directory(ec2);
    const bool listed = b.save_action ? e.path().extension() == b.save_extension
                        : b.save_mode && !b.save_document ? e.path().extension() == ".json" : is_openable(e.path());
    if (dir || listed)
      b.listing.push_back({e.path(), dir});
  }
  std::sort(b.listing.begin(), b.listing.end(), [](auto& x, auto& y) {
    return x.directory != y.directory ? x.directory : x.path.filename() < y.path.filename();
  });
}

void set_folder(FileBrowser& b, const fs::path& dir) {
  b.dir = dir;
  ImGui::MarkIniSettingsDirty();  // the folder is remembered for the next run
}

}  // namespace

void draw_file_browser(Workbench& wb, GuiState& gui) {
  auto& b = gui.browser;
  if (!b.open) { b.listed_dir.clear(); return; }
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + vp->Size.x / 2, vp->Pos.y + vp->Size.y / 2), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(std::min(620.0f, vp->Size.x - 40), std::min(460.0f, vp->Size.y - 80)), ImGuiCond_Appearing);
  if (b.listed_dir.empty()) ImGui::SetNextWindowFocus();  // just opened
  const char* title = !b.save_mode ? "Open" : b.save_action ? b.save_title.c_str() : b.save_document ? "Save deck as" : "Save session";
  if (!ImGui::Begin(title, &b.open, ImGuiWindowFlags_NoCollapse)) {
    ImGui::End();
    return;
  }
  if (b.listed_dir != b.dir) list_folder(b);
  if (ImGui::Button("..")) set_folder(b, b.dir.parent_path());
  ImGui::SameLine();
  if (ImGui::Button("Refresh")) list_folder(b);
  ImGui::SameLine();
  ImGui::TextWrapped("%s", b.dir.string().c_str());
  const bool offer = !b.save_mode && is_trajectory_file(b.filename);  // room for the attach offer below the list
  ImGui::BeginChild("files", ImVec2(0, -ImGui::GetFrameHeightWithSpacing() * (offer ? 3.7f : 2.2f)), true);
  std::optional<fs::path> enter;
  for (const auto& e : b.listing) {
    const auto name = e.path.filename().string();
    if (e.directory) {
      if (ImGui::Selectable((name + "/").c_str())) enter = e.path;
      continue;
    }
    const bool chosen = ImGui::Selectable(name.c_str(), b.filename == name, ImGuiSelectableFlags_AllowDoubleClick);
    note_item(gui, "browser." + name);
    if (chosen) {
      b.filename = name;
      if (!b.save_mode && ImGui::IsMouseDoubleClicked(0)) { gui.pending_opens.push_back(e.path); b.open = false; }
    }
  }
  if (b.listing.empty()) ImGui::TextDisabled("no file tessera reads in this folder");
  ImGui::EndChild();
  if (offer) trajectory_offer(wb, gui, b.dir / b.filename);
  if (enter) set_folder(b, *enter);
  ImGui::TextDisabled("decks (.bdf .dat .nas .k .key .inp), meshes, structures, trajectories, sessions");
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s", b.filename.c_str());
  ImGui::SetNextItemWidth(-ImGui::CalcTextSize("Cancel Open").x - 4 * ImGui::GetStyle().FramePadding.x - 2 * ImGui::GetStyle().ItemSpacing.x);
  if (ImGui::InputText("##name", buf, sizeof buf)) b.filename = buf;
  ImGui::SameLine();
  const bool pressed = ImGui::Button(b.save_mode ? "Save" : "Open");
  note_item(gui, "browser.confirm");
  if (pressed && !b.filename.empty()) {
    fs::path p = b.dir / b.filename;
    if (b.save_mode && b.save_action) {
      b.save_action(wb, p);
    } else if (b.save_mode && b.save_document) {
      auto& docs = wb.workspace(WorkspaceKind::fe).documents;
      auto* d = *b.save_document < docs.size() ? dynamic_cast<MeshDocument*>(docs[*b.save_document].get()) : nullptr;
      if (d) save_mesh(wb, gui, *d, p);
      else wb.log.error("the document to save was closed");
    } else if (b.save_mode) {
      try { wb.save_session(p); gui.status = "saved " + p.filename().string(); } catch (const Error& e) { wb.log.error(e.what()); }
    } else {
      gui.pending_opens.push_back(p);
    }
    b.open = false;
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) b.open = false;
  ImGui::End();
}

}  // namespace tessera::app
