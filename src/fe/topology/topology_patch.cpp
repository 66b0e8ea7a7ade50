#include "tessera/fe/topology/topology_patch.hpp"

#include <algorithm>
#include <numeric>
#include <unordered_map>

namespace tessera::fe {
namespace {

std::uint64_t key(std::int32_t a, std::int32_t b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

struct Dsu {
  std::vector<std::int32_t> p;
  explicit Dsu(std::size_t n) : p(n) { std::iota(p.begin(), p.end(), 0); }
  std::int32_t find(std::int32_t x) { while (p[x] != x) x = p[x] = p[p[x]]; return x; }
  void unite(std::int32_t a, std::int32_t b) { a = find(a); b = find(b); if (a != b) p[std::max(a, b)] = std::min(a, b); }
};

/// Adds the shells (in an order growing from a seed, so neighbours meet an existing border) to
/// one patch; returns those OpenMesh refused.
std::vector<std::int32_t> fill_patch(const FeModel& m, const std::vector<std::int32_t>& group, ManifoldPatch& patch) {
  std::unordered_map<std::int32_t, PatchMesh::VertexHandle> vh;
  std::vector<std::int32_t> refused;
  std::vector<PatchMesh::VertexHandle> face;
  for (auto s : group) {
    const auto c = m.shell_corners(s);
    const int nc = m.shell_corner_count(s);
    face.clear();
    bool degenerate = false;
    for (int k = 0; k < nc; ++k) {
      auto it = vh.find(c[k]);
      if (it == vh.end()) {
        const auto p = m.node_position(c[k]);
        it = vh.emplace(c[k], patch.mesh.add_vertex(PatchMesh::Point(p.x, p.y, p.z))).first;
        patch.vertex_node.push_back(c[k]);
      }
      for (const auto& f : face) degenerate = degenerate || f == it->second;
      face.push_back(it->second);
    }
    if (degenerate) { refused.push_back(s); continue; }
    auto fh = patch.mesh.add_face(face);
    bool flipped = false;
    if (!fh.is_valid()) {
      std::reverse(face.begin(), face.end());
      fh = patch.mesh.add_face(face);
      flipped = true;
    }
    if (!fh.is_valid()) { refused.push_back(s); continue; }
    patch.face_shell.push_back(s);
    patch.face_flipped.push_back(flipped ? 1 : 0);
  }
  return refused;
}

std::vector<ManifoldPatch> build_patches(const FeModel& m, const PatchParams& params, Progress& progress) {
  std::vector<std::int32_t> todo;
  if (params.shells.empty()) { todo.resize(m.shell_count()); std::iota(todo.begin(), todo.end(), 0); }
  else todo.assign(params.shells.begin(), params.shells.end());

  std::vector<ManifoldPatch> out;
  while (!todo.empty()) {
    progress.check();
    // Group by manifold edges (used exactly twice within `todo`).
    std::vector<std::pair<std::uint64_t, std::int32_t>> uses;
    for (std::size_t i = 0; i < todo.size(); ++i) {
      const auto c = m.shell_corners(todo[i]);
      const int nc = m.shell_corner_count(todo[i]);
      for (int k = 0; k < nc; ++k)
        if (c[k] != c[(k + 1) % nc]) uses.push_back({key(c[k], c[(k + 1) % nc]), std::int32_t(i)});
    }
    std::sort(uses.begin(), uses.end());
    Dsu dsu(todo.size());
    for (std::size_t i = 0; i < uses.size();) {
      std::size_t j = i + 1;
      while (j < uses.size() && uses[j].first == uses[i].first) ++j;
      if (j - i == 2) dsu.unite(uses[i].second, uses[i + 1].second);
      i = j;
    }
    // Breadth-first order inside each group so each new face touches the patch built so far.
    std::vector<std::vector<std::int32_t>> adj(todo.size());
    for (std::size_t i = 0; i < uses.size();) {
      std::size_t j = i + 1;
      while (j < uses.size() && uses[j].first == uses[i].first) ++j;
      if (j - i == 2) { adj[uses[i].second].push_back(uses[i + 1].second); adj[uses[i + 1].second].push_back(uses[i].second); }
      i = j;
    }
    std::vector<std::int32_t> next;
    std::vector<bool> seen(todo.size(), false);
    for (std::size_t seed = 0; seed < todo.size(); ++seed) {
      if (seen[seed]) continue;
      std::vector<std::int32_t> order{std::int32_t(seed)};
      seen[seed] = true;
      for (std::size_t h = 0; h < order.size(); ++h)
        for (auto n : adj[order[h]])
          if (!seen[n]) { seen[n] = true; order.push_back(n); }
      std::vector<std::int32_t> group;
      for (auto i : order) group.push_back(todo[i]);
      ManifoldPatch patch;
      auto refused = fill_patch(m, group, patch);
      if (!patch.face_shell.empty()) out.push_back(std::move(patch));
      if (refused.size() == group.size()) {
        // Nothing fits (degenerate shells): they cannot form a face; keep them as one-off patches
        // is impossible, so drop them from patching (they stay in the model untouched).
        continue;
      }
      next.insert(next.end(), refused.begin(), refused.end());
    }
    todo.swap(next);
  }
  return out;
}

}  // namespace

PatchResult build_manifold_patches(const FeModel& m, const PatchParams& params, Progress& progress) {
  PatchResult result;
  result.status = capture_status([&] { result.patches = build_patches(m, params, progress); });
  return result;
}

PatchMovesResult patch_node_moves(const ManifoldPatch& patch, const FeModel& model, const PatchMovesParams& params,
                                  Progress&) {
  PatchMovesResult result;
  for (auto v : patch.mesh.vertices()) {
    const auto n = patch.vertex_node[v.idx()];
    if (n < 0 || std::size_t(n) >= model.node_count()) {
      result.status = Status::error(StatusCode::invalid_input, "patch vertex " + std::to_string(v.idx()) + " maps to node " +
                                                                   std::to_string(n) + ", beyond the model's nodes");
      result.nodes.clear();
      result.positions.clear();
      return result;
    }
    const auto& p = patch.mesh.point(v);
    const glm::dvec3 g(p[0], p[1], p[2]);
    if (g != model.node_position(n) && glm::length(g - model.node_position(n)) > params.min_move) {
      result.nodes.push_back(n);
      result.positions.push_back(g);
    }
  }
  return result;
}

}  // namespace tessera::fe
