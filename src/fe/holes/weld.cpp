#include "tessera/fe/holes/weld.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include <glm/gtc/type_precision.hpp>

namespace tessera::fe {

WeldResult find_welds(const FeModel& model, const WeldParams& params) {
  WeldResult r;
  const std::size_t n = model.node_count();
  if (!(params.tolerance > 0) || n == 0) return r;
  // Candidates from a hashed grid of cells one tolerance wide (sparse: a dense grid of cells that
  // small over a car body would not fit), the decision in double.
  const double cell = params.tolerance;
  auto cell_of = [&](const glm::dvec3& p) { return glm::i64vec3(glm::floor(p / cell)); };
  auto key = [](const glm::i64vec3& q) {
    return std::uint64_t(q.x) * 0x9e3779b97f4a7c15ull ^ std::uint64_t(q.y) * 0xc2b2ae3d27d4eb4full ^ std::uint64_t(q.z) * 0x165667b19e3779f9ull;
  };
  std::unordered_map<std::uint64_t, std::vector<std::int32_t>> cells;
  cells.reserve(n);
  auto finite = [](const glm::dvec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); };
  for (std::size_t i = 0; i < n; ++i)
    if (finite(model.node_position(i))) cells[key(cell_of(model.node_position(i)))].push_back(std::int32_t(i));
  std::vector<std::int32_t> root(n);
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](std::int32_t x) {
    while (root[std::size_t(x)] != x) x = root[std::size_t(x)] = root[std::size_t(root[std::size_t(x)])];
    return x;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3 p = model.node_position(i);
    if (!finite(p)) continue;
    const glm::i64vec3 q = cell_of(p);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          auto it = cells.find(key(q + glm::i64vec3(dx, dy, dz)));
          if (it == cells.end()) continue;
          for (std::int32_t j : it->second) {
            if (std::size_t(j) <= i || glm::length(model.node_position(std::size_t(j)) - p) >= params.tolerance) continue;
            const std::int32_t a = find(std::int32_t(i)), b = find(j);
            if (a != b) root[std::size_t(std::max(a, b))] = std::min(a, b);
          }
        }
  }
  for (std::size_t i = 0; i < n; ++i)
    if (const std::int32_t k = find(std::int32_t(i)); k != std::int32_t(i)) r.merged.push_back({std::int32_t(i), k});
  r.status = Status::success();
  return r;
}

void apply_weld(FeModel& model, WeldResult& welds) {
  std::vector<std::int32_t> to(model.node_count(), -1);
  for (const auto& [node, kept] : welds.merged) to[std::size_t(node)] = kept;
  welds.shells_changed = welds.shells_kept = 0;
  for (std::size_t s = 0; s < model.shell_count(); ++s) {
    std::array<std::int32_t, 4> c = model.shell_corners(s);
    const int nc = model.shell_corner_count(s);
    bool changed = false;
    for (int k = 0; k < nc; ++k)
      if (to[std::size_t(c[std::size_t(k)])] >= 0) c[std::size_t(k)] = to[std::size_t(c[std::size_t(k)])], changed = true;
    if (!changed) continue;
    std::array<std::int32_t, 4> sorted = c;
    std::sort(sorted.begin(), sorted.begin() + nc);
    if (std::adjacent_find(sorted.begin(), sorted.begin() + nc) != sorted.begin() + nc) {
      ++welds.shells_kept;  // an element shorter than the tolerance: welding would collapse it
      continue;
    }
    model.set_shell_corners(s, c);
    ++welds.shells_changed;
  }
}

WeldResult weld_nodes(FeModel& model, const WeldParams& params) {
  WeldResult w = find_welds(model, params);
  apply_weld(model, w);
  return w;
}

}  // namespace tessera::fe
