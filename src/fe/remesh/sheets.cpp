#include "tessera/fe/remesh/sheets.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>


namespace tessera::fe {

namespace {

int find_root(std::vector<int>& parent, int i) {
  while (parent[std::size_t(i)] != i) i = parent[std::size_t(i)] = parent[std::size_t(parent[std::size_t(i)])];
  return i;
}

// The unit direction from edge a-b into the element with centroid c, across the edge.
glm::dvec3 direction_into(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 e = b - a;
  const double l2 = glm::dot(e, e);
  glm::dvec3 d = c - a;
  if (l2 > 0) d -= glm::dot(d, e) / l2 * e;
  const double l = glm::length(d);
  return l > 0 ? d / l : glm::dvec3(0.0);
}

}  // namespace

double part_voxel_size(const FeModel& model, std::span<const std::int32_t> shells, const VolumeParams& params) {
  if (params.voxel_size) return *params.voxel_size;
  std::vector<double> lengths;  // of distinct edges, as the volume counts them
  std::set<std::pair<std::int32_t, std::int32_t>> seen;
  glm::dvec3 lo(1e300), hi(-1e300);
  for (std::int32_t sh : shells) {
    const auto c = model.shell_corners(std::size_t(sh));
    const int n = model.shell_corner_count(std::size_t(sh));
    for (int k = 0; k < n; ++k) {
      const glm::dvec3 p = model.node_position(std::size_t(c[k]));
      lo = glm::min(lo, p), hi = glm::max(hi, p);
      if (!seen.insert({std::min(c[k], c[(k + 1) % n]), std::max(c[k], c[(k + 1) % n])}).second) continue;
      const double l = glm::length(p - model.node_position(std::size_t(c[(k + 1) % n])));
      if (l > 0 && std::isfinite(l)) lengths.push_back(l);
    }
  }
  if (lengths.empty()) return 0;
  if (params.size_from == VoxelSizeFrom::shortest_edge) {
    const glm::dvec3 size = hi - lo;
    return std::max(*std::min_element(lengths.begin(), lengths.end()), std::max({size.x, size.y, size.z}) / 2048);
  }
  const auto mid = lengths.begin() + std::ptrdiff_t(lengths.size() / 2);
  std::nth_element(lengths.begin(), mid, lengths.end());
  return *mid;
}

SheetSplit split_sheets(const FeModel& model, std::span<const std::int32_t> shells) {
  SheetSplit out;
  std::map<std::pair<std::int32_t, std::int32_t>, std::vector<int>> at_edge;  // edge -> positions in shells
  std::vector<glm::dvec3> centroid(shells.size(), glm::dvec3(0.0));
  for (std::size_t i = 0; i < shells.size(); ++i) {
    const auto c = model.shell_corners(std::size_t(shells[i]));
    const int n = model.shell_corner_count(std::size_t(shells[i]));
    for (int k = 0; k < n; ++k) {
      centroid[i] += model.node_position(std::size_t(c[k])) / double(n);
      const std::int32_t a = c[k], b = c[(k + 1) % n];
      auto& list = at_edge[{std::min(a, b), std::max(a, b)}];
      if (std::find(list.begin(), list.end(), int(i)) == list.end()) list.push_back(int(i));
    }
  }
  std::vector<int> parent(shells.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto unite = [&](int a, int b) { parent[std::size_t(find_root(parent, a))] = find_root(parent, b); };
  constexpr double kStraight = -0.5;  // cos 120 deg: within 60 degrees of straight on
  for (const auto& [e, list] : at_edge) {
    if (list.size() == 2) unite(list[0], list[1]);
    if (list.size() < 3) continue;
    const glm::dvec3 a = model.node_position(std::size_t(e.first)), b = model.node_position(std::size_t(e.second));
    out.t_joint_lines.push_back({a, b});
    std::vector<glm::dvec3> dir;
    for (int i : list) dir.push_back(direction_into(a, b, centroid[std::size_t(i)]));
    std::vector<std::tuple<double, int, int>> pairs;
    for (std::size_t i = 0; i < list.size(); ++i)
      for (std::size_t j = i + 1; j < list.size(); ++j)
        if (const double d = glm::dot(dir[i], dir[j]); d < kStraight) pairs.emplace_back(d, int(i), int(j));
    std::sort(pairs.begin(), pairs.end());
    std::vector<char> taken(list.size(), 0);
    for (const auto& [d, i, j] : pairs)
      if (!taken[std::size_t(i)] && !taken[std::size_t(j)]) taken[std::size_t(i)] = taken[std::size_t(j)] = 1, unite(list[std::size_t(i)], list[std::size_t(j)]);
  }
  std::map<int, std::size_t> sheet_of_root;
  for (std::size_t i = 0; i < shells.size(); ++i) {
    const int root = find_root(parent, int(i));
    const auto [it, fresh] = sheet_of_root.emplace(root, out.sheets.size());
    if (fresh) out.sheets.emplace_back();
    out.sheets[it->second].push_back(shells[i]);
  }
  return out;
}

}  // namespace tessera::fe
