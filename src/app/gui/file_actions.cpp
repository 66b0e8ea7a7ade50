// What the GUI does with files: which ones the browser lists, opening them off the UI thread
// (documents, sessions, trajectories attached to a structure) and saving a mesh document.
#include "file_actions.hpp"

#include "tessera/app/mesh_document.hpp"
#include "tessera/app/molecule_document.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "tessera/io/input_file.hpp"
#include "tessera/app/dti_document.hpp"
#include "tessera/app/dti_loading.hpp"
#include "tessera/io/dti/dti_formats.hpp"
#include "tessera/io/traj/open_trajectory.hpp"

namespace tessera::app {

namespace fs = std::filesystem;

bool is_openable(const fs::path& p) {
  if (p.extension() == ".json" || is_structure_file(p) || is_mesh_file(p) || is_trajectory_file(p) || is_tensor_or_dwi_file(p) ||
      io::dti::is_track_file(p))
    return true;
  // Unknown extensions (.dat, .txt, none): the deck reader's own content sniffing decides.
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) return false;
  try {
    return io::detect_fe_format(p) != io::FeFormat::unknown;
  } catch (const std::exception&) {
    return false;
  }
}

namespace {

// The reader (its frame index is the slow part) opens on the job thread; attaching is UI work.
void attach_async(Workbench& wb, GuiState& gui, const fs::path& path, std::optional<std::size_t> molecule) {
  auto reader = std::make_shared<std::unique_ptr<mol::TrajectoryReader>>();
  MoleculeDocument* target = nullptr;
  if (molecule && *molecule < wb.workspace(WorkspaceKind::mol).documents.size())
    target = dynamic_cast<MoleculeDocument*>(wb.workspace(WorkspaceKind::mol).documents[*molecule].get());
  wb.jobs.submit("Attach " + path.filename().string(),
                 [reader, path](Progress& p) {
                   p.set_stage("indexing frames");
                   *reader = io::open_trajectory(path);
                 },
                 [&wb, &gui, reader, path, target](const Status& s) {
                   if (!s.ok()) {
                     if (s.code != StatusCode::cancelled) wb.log.error(s.message);
                     return;
                   }
                   try {
                     auto& d = wb.attach_trajectory(path, std::move(*reader), target);
                     gui.status = "attached " + path.filename().string() + " to " + d.path.filename().string();
                   } catch (const Error& e) {
                     wb.log.error(e.what());
                   }
                 });
}

}  // namespace

void open_async(Workbench& wb, GuiState& gui, const fs::path& path, std::optional<std::size_t> molecule) {
  if (path.extension() == ".json") {
    try {
      wb.load_session(path);
      gui.status = "loaded session " + path.filename().string();
    } catch (...) {  // library exceptions too, as one sentence naming the file (io/input_file.hpp)
      wb.log.error(io::user_message(std::current_exception(), path.string()));
    }
    return;
  }
  if (is_trajectory_file(path)) {
    attach_async(wb, gui, path, molecule);
    return;
  }
  if (io::dti::is_track_file(path)) {
    // Read on the job thread; attached after a volume opened just before it (one job runner, in order).
    auto tracks = std::make_shared<dti::Tracks>();
    wb.jobs.submit("Attach " + path.filename().string(), [tracks, path](Progress&) { *tracks = read_tracks(path); },
                   [&wb, &gui, tracks, path](const Status& s) {
                     if (!s.ok()) {
                       if (s.code != StatusCode::cancelled) wb.log.error(s.message);
                       return;
                     }
                     try {
                       auto& d = wb.attach_tracks(path, std::move(*tracks));
                       gui.status = "attached " + path.filename().string() + " to " + d.path.filename().string();
                     } catch (const Error& e) {
                       wb.log.error(e.what());
                     }
                   });
    return;
  }  auto doc = std::make_shared<std::unique_ptr<Document>>();
  wb.jobs.submit("Open " + path.filename().string(),
                 [doc, path](Progress& p) {
                   p.set_stage("reading");
                   try {
                     *doc = open_document(path);
                   } catch (const Error&) {
                     throw;
                   } catch (...) {
                     throw Error(StatusCode::io_error, io::user_message(std::current_exception(), path.string()));
                   }
                 },
                 [&wb, &gui, doc, path](const Status& s) {
                   if (!s.ok()) {
                     wb.log.error(s.message);
                     return;
                   }
                   wb.add_document(std::move(*doc));
                   gui.status = "opened " + path.filename().string();
                 });
}

void save_mesh(Workbench& wb, GuiState& gui, MeshDocument& d, const fs::path& target) {
  try {
    const auto r = d.save(target);
    wb.log.info("saved " + d.path.string() + (r.written.size() > 1 ? " and " + std::to_string(r.written.size() - 1) + " included file(s)" : ""));
    for (const auto& f : r.inlined) wb.log.warning(f.string() + " is included by absolute path; its text was inlined instead of overwritten");
    gui.status = "saved " + d.path.filename().string();
  } catch (const Error& e) {
    wb.log.error(e.what());
  }
}

}  // namespace tessera::app
