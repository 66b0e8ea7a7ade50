#pragma once
// Mesh edits as undoable commands. A command holds the model weakly: closing the document makes
// its undo entries no-ops rather than dangling. The document notices the edit through the model's
// revision and rebuilds what it draws, picks and measures.
#include <glm/glm.hpp>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "tessera/app/mesh_document.hpp"
#include "tessera/app/undo.hpp"

namespace tessera::app {

/// Moves nodes[i] to positions[i] (global coordinates) as one command named `name`. Undo puts
/// every node back exactly, including its "unmodified" state, so an undone edit writes the
/// original cards again. Throws std::out_of_range on a bad index (nothing is pushed).
void move_nodes(UndoStack& undo, MeshDocument& doc, std::vector<std::int32_t> nodes, std::vector<glm::dvec3> positions,
                std::string name);

/// Replaces the document's model by `after` (the model with shells and nodes added, e.g. filled
/// holes) as one command; undo restores the model as it was, exactly. `also` runs after each
/// change of the model (true: applied, false: undone), for what has to follow it besides the
/// document's own views (which follow the revision).
void replace_model(UndoStack& undo, MeshDocument& doc, std::shared_ptr<const fe::FeModel> after, std::string name,
                   std::function<void(bool applied)> also = {});

class RemeshBeforeLayer;

/// replace_model for a remesh: `after` is the model with part `part`'s `old_shells` (indices into
/// the document's model as it is now) replaced. The document's remesh_before layer (added, hidden,
/// when it has none) shows the part as it was; undo gives the layer back what it showed before
/// (nothing, or the part of an earlier remesh), saying which remesh was undone, and redo shows the
/// part again. Returns the layer.
RemeshBeforeLayer& replace_part_by_remesh(UndoStack& undo, MeshDocument& doc, std::shared_ptr<const fe::FeModel> after,
                                          std::span<const std::int32_t> old_shells, std::int32_t part, std::string name);

/// Translates the selected nodes and the corners of the selected elements by `offset` (model
/// units); returns how many nodes moved (0: nothing pushed).
std::size_t translate_selection(UndoStack& undo, MeshDocument& doc, const glm::dvec3& offset);

}  // namespace tessera::app
