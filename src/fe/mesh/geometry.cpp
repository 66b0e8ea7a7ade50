#include "tessera/fe/mesh/geometry.hpp"

#include <algorithm>
#include <unordered_set>

namespace tessera::fe {

namespace {

std::uint64_t edge_key(std::uint32_t u, std::uint32_t v) { return (std::uint64_t(std::min(u, v)) << 32) | std::max(u, v); }

}  // namespace

bool MeshGeometry::has_edge(std::uint32_t u, std::uint32_t v) const {
  const std::array<std::uint32_t, 2> e{std::min(u, v), std::max(u, v)};
  return std::binary_search(edges.begin(), edges.end(), e);
}

std::vector<std::uint8_t> shown_shells(const FeModel& m, std::span<const std::int64_t> hidden, std::span<const std::int64_t> isolated) {
  const std::unordered_set<std::int64_t> h(hidden.begin(), hidden.end()), iso(isolated.begin(), isolated.end());
  std::vector<std::uint8_t> part_shown(m.part_count());
  for (std::size_t p = 0; p < m.part_count(); ++p) {
    const auto pid = m.part(p).id;
    part_shown[p] = !h.count(pid) && (iso.empty() || iso.count(pid));
  }
  std::vector<std::uint8_t> out(m.shell_count());
  for (std::size_t s = 0; s < out.size(); ++s) out[s] = part_shown[std::size_t(m.shell_part(s))];
  return out;
}

MeshGeometry extract_geometry(const FeModel& m, const MeshGeometryParams& params, Progress& progress) {
  MeshGeometry g;
  try {
    const bool all = params.shown_shells.empty();
    g.positions.resize(m.node_count());
    for (std::size_t i = 0; i < g.positions.size(); ++i) g.positions[i] = glm::vec3(m.node_position(i) - params.origin);
    g.triangles.reserve(m.shell_count() * 6);
    std::vector<std::uint64_t> keys;
    keys.reserve(m.shell_count() * 4);
    for (std::size_t s = 0; s < m.shell_count(); ++s) {
      if ((s & 0xffff) == 0) { progress.check(); progress.report(double(s), double(m.shell_count())); }
      if (!all && !params.shown_shells[s]) continue;
      const auto c = m.shell_corners(s);
      const int n = m.shell_corner_count(s);
      for (int t = 0; t + 2 < n; ++t) {
        g.triangles.insert(g.triangles.end(), {std::uint32_t(c[0]), std::uint32_t(c[t + 1]), std::uint32_t(c[t + 2])});
        g.triangle_shells.push_back(std::int32_t(s));
      }
      for (int k = 0; k < n; ++k) keys.push_back(edge_key(std::uint32_t(c[k]), std::uint32_t(c[(k + 1) % n])));
    }
    g.normals.assign(g.positions.size(), glm::vec3(0));
    const auto& p = g.positions;
    for (std::size_t t = 0; t < g.triangles.size(); t += 3) {
      const glm::vec3 fn = glm::cross(p[g.triangles[t + 1]] - p[g.triangles[t]], p[g.triangles[t + 2]] - p[g.triangles[t]]);
      for (int k = 0; k < 3; ++k) g.normals[g.triangles[t + std::size_t(k)]] += fn;
    }
    for (auto& nrm : g.normals) {
      const float l = glm::length(nrm);
      nrm = l > 0 ? nrm / l : glm::vec3(0, 0, 1);
    }
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    g.edges.reserve(keys.size());
    double sum = 0;
    for (auto k : keys) {
      const std::uint32_t u = std::uint32_t(k >> 32), v = std::uint32_t(k & 0xffffffffu);
      g.edges.push_back({u, v});
      sum += glm::length(p[v] - p[u]);
    }
    g.mean_edge_length = g.edges.empty() ? 0.0 : sum / double(g.edges.size());
  } catch (const Cancelled&) {
    g.status = Status::cancelled();
  }
  return g;
}

}  // namespace tessera::fe
