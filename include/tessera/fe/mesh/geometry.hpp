#pragma once
// What a viewer draws of an FE model, as plain arrays (no GL): the shown shells triangulated,
// per-node normals, and every element edge once. Picking, box selection and the render layers
// share it, so what is drawn, picked and overlaid is the same set of shells.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/fe/model/model.hpp"

namespace tessera::fe {

struct MeshGeometryParams {
  std::span<const std::uint8_t> shown_shells;  // one byte per shell, 1 = included; empty: all shells
  glm::dvec3 origin{0.0};                      // positions are written relative to it (float precision far from 0)
};

struct MeshGeometry {
  std::vector<glm::vec3> positions;            // per node, relative to params.origin (every node, shown or not)
  std::vector<glm::vec3> normals;              // per node: area-weighted over the shown triangles, unit; +z where none
  std::vector<std::uint32_t> triangles;        // 3 node indices per triangle; quads split along corners 0-2
  std::vector<std::int32_t> triangle_shells;   // shell of each triangle
  std::vector<std::array<std::uint32_t, 2>> edges;  // element edges of the shown shells, each once, lower node first, sorted
  double mean_edge_length = 0;                 // over `edges`, model units (0 when there are none)
  Status status;

  /// True when u-v is an edge of a shown shell (binary search in `edges`).
  bool has_edge(std::uint32_t u, std::uint32_t v) const;
};

/// Triangulates the shown shells of `model`. Never fails on a valid model; cancel is honoured.
MeshGeometry extract_geometry(const FeModel& model, const MeshGeometryParams& params = {}, Progress& progress = Progress::none());

/// One byte per shell: 1 when its part id is not in `hidden` and, with `isolated` non-empty, is in
/// `isolated`.
std::vector<std::uint8_t> shown_shells(const FeModel& model, std::span<const std::int64_t> hidden, std::span<const std::int64_t> isolated);

}  // namespace tessera::fe
