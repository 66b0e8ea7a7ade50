#pragma once
// OpenMesh halfedge patches built on demand from the node-indexed model (thesis §2.4.2 works on a
// halfedge mesh). Each patch is manifold; vertices map back to model nodes, faces to shells, so an
// algorithm can run on OpenMesh and write its node moves back with FeModel::apply_node_moves.
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <cstdint>
#include <span>
#include <vector>

#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/fe/model/model.hpp"

namespace tessera::fe {

struct PatchTraits : OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
};
using PatchMesh = OpenMesh::PolyMesh_ArrayKernelT<PatchTraits>;

struct ManifoldPatch {
  PatchMesh mesh;
  std::vector<std::int32_t> vertex_node;  // model node of each OpenMesh vertex (a node may be in several patches)
  std::vector<std::int32_t> face_shell;   // model shell of each OpenMesh face
  std::vector<std::uint8_t> face_flipped; // 1 where the face was added reversed to keep the patch oriented
};

struct PatchParams {
  std::span<const std::int32_t> shells;  // shells to cover (empty = all)
};

struct PatchResult {
  std::vector<ManifoldPatch> patches;
  Status status;  // ok or cancelled
};

/// Splits the shells into manifold, consistently oriented OpenMesh patches: shells are grouped by
/// edges used exactly twice, then added face by face; a face OpenMesh refuses (T-joint, complex
/// vertex, duplicate) is tried reversed, else left for a further patch. Every shell that can form
/// a face lands in exactly one patch.
PatchResult build_manifold_patches(const FeModel& model, const PatchParams& params = {}, Progress& progress = Progress::none());

struct PatchMovesParams {
  double min_move = 0;  // model units; vertices moved by no more than this are left out
};

struct PatchMovesResult {
  std::vector<std::int32_t> nodes;      // model nodes whose patch vertex moved
  std::vector<glm::dvec3> positions;    // their new positions, global
  Status status;                        // invalid_input when the patch does not belong to the model
};

/// The node moves an algorithm made on a patch, as new positions; the model is not touched:
/// apply them as one undoable step (app::move_nodes) or with FeModel::apply_node_moves.
PatchMovesResult patch_node_moves(const ManifoldPatch& patch, const FeModel& model, const PatchMovesParams& params = {},
                                  Progress& progress = Progress::none());

}  // namespace tessera::fe
