#include "tessera/fe/remesh/shape_repair.hpp"

#include <algorithm>

#include "shape_mender.hpp"
#include "tessera/fe/remesh/quad_adjust.hpp"

namespace tessera::fe {

namespace {

// Corners of one element at one spot (the rim trim can land two nodes on one rim point) become
// one node: the element loses the corner, a triangle so collapsed goes. Returns the nodes merged.
int merge_coincident_corners(QuadMesh& mesh, double tolerance) {
  std::vector<std::int32_t> to(mesh.nodes.size());
  for (std::size_t v = 0; v < to.size(); ++v) to[v] = std::int32_t(v);
  const auto root = [&](std::int32_t v) {
    while (to[std::size_t(v)] != v) v = to[std::size_t(v)] = to[std::size_t(to[std::size_t(v)])];
    return v;
  };
  int merged = 0;
  for (const auto& f : mesh.faces) {
    const int n = f[3] < 0 ? 3 : 4;
    for (int k = 0; k < n; ++k) {
      const std::int32_t a = root(f[std::size_t(k)]), b = root(f[std::size_t((k + 1) % n)]);
      if (a != b && glm::length(mesh.nodes[std::size_t(a)] - mesh.nodes[std::size_t(b)]) <= tolerance) to[std::size_t(std::max(a, b))] = std::min(a, b), ++merged;
    }
  }
  if (merged == 0) return 0;
  std::vector<std::array<std::int32_t, 4>> faces;
  for (const auto& f : mesh.faces) {
    std::array<std::int32_t, 4> g{-1, -1, -1, -1};
    int m = 0;
    for (std::int32_t v : f)
      if (v >= 0 && std::find(g.begin(), g.begin() + m, root(v)) == g.begin() + m) g[std::size_t(m++)] = root(v);
    if (m >= 3) faces.push_back(g);
  }
  mesh.faces = std::move(faces);
  return merged;
}

}  // namespace

ShapeRepairResult repair_shapes(QuadMesh& mesh, const FeModel& model, std::span<const std::int32_t> shells, double size,
                                const ShapeRepairParams& params) {
  std::vector<std::int32_t> all;
  if (shells.empty())
    for (std::size_t s = 0; s < model.shell_count(); ++s) all.push_back(std::int32_t(s));
  const mend::PartGeometry part(model, shells.empty() ? std::span<const std::int32_t>(all) : shells, params.feature_angle);
  return mend::repair_shapes(mesh, part, size, params);
}

namespace mend {

ShapeRepairResult repair_shapes(QuadMesh& mesh, const PartGeometry& part, double size, const ShapeRepairParams& params) {
  ShapeRepairResult r;
  if (mesh.faces.empty() || !(size > 0) || !part.has_surface()) return r;
  r.coincident_merged = merge_coincident_corners(mesh, 1e-6 * size);
  Mender mender(mesh, part, params, size);
  r.out_of_range_before = mender.out_of_range();
  r.overhangs_removed = mender.trim_overhangs(params.rim_reach * size);
  r.rim_nodes_added = mender.refine_rim(params.rim_reach * size);
  for (int round = 0; round < params.rounds && mender.out_of_range() > 0; ++round) {
    r.nodes_moved += mender.move_nodes();
    if (round + 1 == params.rounds) break;
    const int split = mender.resplit();
    r.pairs_resplit += split;
    if (split == 0) break;
  }
  // Only on a mesh within the limits: merged quads change what the later pairings and splits meet.
  if (params.merge_triangles && mender.out_of_range() == 0) r.triangles_merged = mender.merge_triangles();
  r.out_of_range_after = mender.out_of_range();
  r.evaluations = mender.evaluations();
  // The nodes merged and rim corners dropped (renumbering only then, so a mesh mended by moves keeps its numbers).
  std::vector<char> used(mesh.nodes.size(), 0);
  for (const auto& f : mesh.faces)
    for (std::int32_t v : f)
      if (v >= 0) used[std::size_t(v)] = 1;
  if (std::find(used.begin(), used.end(), 0) != used.end()) drop_unused_nodes(mesh);
  return r;
}

}  // namespace mend

}  // namespace tessera::fe
