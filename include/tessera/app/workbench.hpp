#pragma once
// The state both the GUI and `tessera render` drive: two workspaces of documents, each with its
// own camera, the viewport, jobs, undo and the log. render() is the one frame code path for
// window and headless alike.
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "tessera/app/document.hpp"
#include "tessera/dti/tensor_volume.hpp"
#include "tessera/app/log.hpp"
#include "tessera/app/undo.hpp"
#include "tessera/core/camera.hpp"
#include "tessera/core/job_runner.hpp"
#include "tessera/mol/traj/trajectory.hpp"

namespace tessera::app {

class DtiDocument;

enum class WorkspaceKind { fe, mol };
const char* to_string(WorkspaceKind w);

class MeshDocument;
class MoleculeDocument;

struct Workspace {
  WorkspaceKind kind;
  std::vector<std::unique_ptr<Document>> documents;
  Camera camera;               // each workspace keeps its own view
  bool camera_fitted = false;  // framed once (first shown with documents, or set by a session)
  std::size_t current = 0;     // the document panels act on (selected in the tree)
};

/// Which open structures a trajectory fits (same atom count), and what to tell the user.
struct TrajectoryFit {
  std::size_t atom_count = 0;             // of the trajectory
  std::vector<std::size_t> molecules;     // indices into the molecular workspace that fit
  std::string message;                    // empty when one fits; else why none does
};

class Workbench {
 public:
  Workbench();
  ~Workbench();

  /// Opens a file into the workspace that owns its kind (structures: molecular; meshes and decks:
  /// FE unless `into` says otherwise) and makes that workspace active. Throws on failure.
  /// A trajectory (.xtc .dcd .trr) is attached to the current structure instead (see
  /// attach_trajectory). Fits the workspace's camera to what it shows.
  Document& open(const std::filesystem::path& path, std::optional<WorkspaceKind> into = std::nullopt);
  /// Adds an opened document (GUI jobs open off the UI thread), makes it current and its
  /// workspace active, frames the workspace, logs and records it in recent files.
  Document& add_document(std::unique_ptr<Document> doc, std::optional<WorkspaceKind> into = std::nullopt);
  void close(WorkspaceKind ws, std::size_t index);

  /// Attaches a trajectory to `target`, or (null) to the current structure when its atom count
  /// fits, else to the first open structure that fits. Logs "<file>: N frames". Throws
  /// tessera::Error with a message naming the atom counts when none fits.
  MoleculeDocument& attach_trajectory(const std::filesystem::path& path, MoleculeDocument* target = nullptr);
  /// The same with a reader opened elsewhere (a job).
  MoleculeDocument& attach_trajectory(const std::filesystem::path& path, std::unique_ptr<mol::TrajectoryReader> reader,
                                      MoleculeDocument* target = nullptr);
  /// Attaches a track file (.trk .trx) to the current DTI volume of the molecular workspace, else
  /// to the first one open; throws tessera::Error when none is open or the file cannot be read.
  DtiDocument& attach_tracks(const std::filesystem::path& path);
  /// The same with tracks read elsewhere (a job).
  DtiDocument& attach_tracks(const std::filesystem::path& path, dti::Tracks tracks);
  /// Which open structures a trajectory of `atom_count` atoms fits.
  TrajectoryFit trajectory_fit(std::size_t atom_count);

  /// The document the panels act on in the active workspace (null when it is empty), and typed.
  Document* active_document();
  template <class D>
  D* active_document_as() { return dynamic_cast<D*>(active_document()); }
  void set_current(WorkspaceKind ws, std::size_t index);

  /// Session I/O (paths in the file are relative to it). load replaces everything.
  void load_session(const std::filesystem::path& path);
  void save_session(const std::filesystem::path& path);
  nlohmann::json session_json(const std::filesystem::path& session_dir) const;
  void apply_session_json(const nlohmann::json& session, const std::filesystem::path& session_dir);

  /// Draws the active workspace into `target` with the current context.
  void render(const render::Renderer& renderer, const render::Framebuffer& target);
  void release_gpu();
  Bounds bounds() const;  // of the active workspace's visible documents
  Bounds bounds(WorkspaceKind k) const;
  void fit_view();  // the active workspace's camera to what it shows, keeping the direction

  Workspace& workspace(WorkspaceKind k) { return k == WorkspaceKind::fe ? fe_ : mol_; }
  const Workspace& workspace(WorkspaceKind k) const { return k == WorkspaceKind::fe ? fe_ : mol_; }
  Workspace& active() { return workspace(active_); }
  WorkspaceKind active_kind() const { return active_; }
  /// Switches workspace; its camera is framed the first time it is shown with documents.
  void set_active(WorkspaceKind k);

  /// The active workspace's camera.
  Camera& camera() { return active().camera; }
  const Camera& camera() const { return workspace(active_).camera; }

  int viewport_width = 1280, viewport_height = 800;
  Rgba background = pack_rgba(255, 255, 255);
  JobRunner jobs{1};
  UndoStack undo;
  Log log;
  std::filesystem::path session_path;  // last loaded or saved
  std::vector<std::filesystem::path> recent_files;

 private:
  Workspace fe_{WorkspaceKind::fe, {}}, mol_{WorkspaceKind::mol, {}};
  WorkspaceKind active_ = WorkspaceKind::fe;
  nlohmann::json loaded_ = nlohmann::json::object();  // the session as loaded: unknown keys survive
};

}  // namespace tessera::app
