#pragma once
// The state both the GUI and `tessera render` drive: two workspaces of documents, the camera,
// the viewport, jobs, undo and the log. render() is the one frame code path for window and
// headless alike.
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "tessera/app/document.hpp"
#include "tessera/app/log.hpp"
#include "tessera/app/undo.hpp"
#include "tessera/core/camera.hpp"
#include "tessera/core/job_runner.hpp"

namespace tessera::app {

enum class WorkspaceKind { fe, mol };
const char* to_string(WorkspaceKind w);

struct Workspace {
  WorkspaceKind kind;
  std::vector<std::unique_ptr<Document>> documents;
};

class Workbench {
 public:
  Workbench();
  ~Workbench();

  /// Opens a file into the workspace that owns its kind (structures: molecular; meshes and decks:
  /// FE unless `into` says otherwise) and makes that workspace active. Throws on failure.
  Document& open(const std::filesystem::path& path, std::optional<WorkspaceKind> into = std::nullopt);
  void close(WorkspaceKind ws, std::size_t index);

  /// Session I/O (paths in the file are relative to it). load replaces everything.
  void load_session(const std::filesystem::path& path);
  void save_session(const std::filesystem::path& path);
  nlohmann::json session_json(const std::filesystem::path& session_dir) const;
  void apply_session_json(const nlohmann::json& session, const std::filesystem::path& session_dir);

  /// Draws the active workspace into `target` with the current context.
  void render(const render::Renderer& renderer, const render::Framebuffer& target);
  void release_gpu();
  Bounds bounds() const;  // of the active workspace's visible documents
  void fit_view();

  Workspace& workspace(WorkspaceKind k) { return k == WorkspaceKind::fe ? fe_ : mol_; }
  Workspace& active() { return workspace(active_); }
  WorkspaceKind active_kind() const { return active_; }
  void set_active(WorkspaceKind k) { active_ = k; }

  Camera camera;
  bool fit_on_load = true;          // fit the view when the session has no camera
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
