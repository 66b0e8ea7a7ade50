#pragma once
// OpenMesh halfedge patches built on demand from the node-indexed model (thesis §2.4.2 works on a
// halfedge mesh). Each patch is manifold; vertices map back to model nodes, faces to shells, so an
// algorithm can run on OpenMesh and write its node moves back with FeModel::apply_node_moves.
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <cstdint>
#include <span>
#include <vector>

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

/// Splits the shells into manifold, consistently oriented OpenMesh patches: shells are grouped by
/// edges used exactly twice, then added face by face; a face OpenMesh refuses (T-joint, complex
/// vertex, duplicate) is tried reversed, else left for a further patch. Every shell lands in
/// exactly one patch.
std::vector<ManifoldPatch> build_manifold_patches(const FeModel& model, const PatchParams& params = {});

/// Moves the model's nodes to the patch's vertex positions (only those that differ); returns the
/// node indices and old positions, for undo.
std::pair<std::vector<std::int32_t>, std::vector<glm::dvec3>> write_back_positions(const ManifoldPatch& patch, FeModel& model);

}  // namespace tessera::fe
