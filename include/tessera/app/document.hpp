#pragma once
// A loaded file in a workspace: its model plus an ordered list of layers (layer.hpp) that turn it
// into plain render batches. Settings round-trip through the session, and keys this version does
// not know are kept in `extra` and written back.
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "tessera/app/layer.hpp"
#include "tessera/core/bounds.hpp"
#include "tessera/render/renderer.hpp"

namespace tessera::app {

class Document {
 public:
  virtual ~Document() = default;
  virtual const char* kind() const = 0;  // "mesh" or "molecule": the session's document kind
  virtual Bounds bounds() const = 0;
  /// The layers, drawn in order.
  virtual LayerStack& layers() = 0;
  /// Draws the visible layers with the current GL context (each rebuilds what went stale);
  /// nothing when the document is hidden.
  void draw(const render::Renderer& renderer, const render::FrameView& frame);
  /// Forgets the layers' GPU objects (the context is about to go away).
  void release_gpu();
  /// Representation settings as session JSON, and back (unknown keys preserved by the caller).
  virtual nlohmann::json settings() const = 0;
  virtual void apply_settings(const nlohmann::json& settings) = 0;
  /// One line for the tree and `tessera info`: counts and sizes.
  virtual std::string summary() const = 0;

  std::filesystem::path path;  // absolute
  bool visible = true;
  nlohmann::json extra = nlohmann::json::object();  // the session entry as loaded
};

/// Opens a file as a document of the right kind (mesh formats and FE decks, or structures).
/// Throws tessera::Error naming the file when it cannot be read.
std::unique_ptr<Document> open_document(const std::filesystem::path& path);
bool is_structure_file(const std::filesystem::path& path);
bool is_mesh_file(const std::filesystem::path& path);
/// Trajectories attach to a structure rather than open as documents (.xtc .dcd .trr).
bool is_trajectory_file(const std::filesystem::path& path);

}  // namespace tessera::app
