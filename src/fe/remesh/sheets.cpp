#include "tessera/fe/remesh/sheets.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <queue>
#include <functional>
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

SheetSplit split_at_folds(const FeModel& model, const SheetSplit& split, double fold_angle) {
  SheetSplit out;
  out.t_joint_lines = split.t_joint_lines;
  const double cos_fold = std::cos(glm::radians(fold_angle));
  for (const std::vector<std::int32_t>& sheet : split.sheets) {
    // Edges of two elements of the sheet, and which element runs along each the way it is stored.
    std::map<std::pair<std::int32_t, std::int32_t>, std::vector<std::pair<int, bool>>> at_edge;
    std::vector<glm::dvec3> centroid(sheet.size(), glm::dvec3(0.0)), normal(sheet.size(), glm::dvec3(0.0));
    for (std::size_t i = 0; i < sheet.size(); ++i) {
      const auto c = model.shell_corners(std::size_t(sheet[i]));
      const int n = model.shell_corner_count(std::size_t(sheet[i]));
      for (int k = 0; k < n; ++k) {
        const glm::dvec3 p = model.node_position(std::size_t(c[k])), q = model.node_position(std::size_t(c[(k + 1) % n]));
        centroid[i] += p / double(n);
        normal[i] += glm::cross(p, q);
        at_edge[{std::min(c[k], c[(k + 1) % n]), std::max(c[k], c[(k + 1) % n])}].push_back({int(i), c[k] < c[(k + 1) % n]});
      }
      if (const double l = glm::length(normal[i]); l > 0) normal[i] /= l;
    }
    // Folds: the two elements at an edge turned back onto each other (a wedge).
    struct Fold {
      std::pair<std::int32_t, std::int32_t> e;
      int forward, backward;  // the element running along it lo -> hi, and the other
    };
    std::vector<Fold> fold_edges;
    std::map<std::pair<std::int32_t, std::int32_t>, char> is_fold;
    std::vector<std::array<glm::dvec3, 2>> folds;
    for (const auto& [e, users] : at_edge) {
      if (users.size() != 2 || users[0].second == users[1].second) continue;  // rim, T-joint, or flipped neighbour
      if (glm::dot(normal[std::size_t(users[0].first)], normal[std::size_t(users[1].first)]) > cos_fold) continue;
      is_fold[e] = 1;
      fold_edges.push_back({e, users[0].second ? users[0].first : users[1].first, users[0].second ? users[1].first : users[0].first});
      folds.push_back({model.node_position(std::size_t(e.first)), model.node_position(std::size_t(e.second))});
    }
    // Side 0 along a fold line: the elements that run along it one way. The mesh is oriented, so
    // one side's elements all run along the line one way and the other side's the other way; the
    // node numbers (lo -> hi) say nothing of which, so the line is walked from edge to edge.
    std::vector<int> side(sheet.size(), -1);
    {
      std::map<std::int32_t, std::vector<int>> at_node;
      for (std::size_t f = 0; f < fold_edges.size(); ++f) at_node[fold_edges[f].e.first].push_back(int(f)), at_node[fold_edges[f].e.second].push_back(int(f));
      std::vector<int> flip(fold_edges.size(), -1);  // 1: the backward element is side 0
      for (std::size_t f0 = 0; f0 < fold_edges.size(); ++f0) {
        if (flip[f0] >= 0) continue;
        flip[f0] = 0;
        std::vector<int> stack{int(f0)};
        while (!stack.empty()) {
          const Fold& f = fold_edges[std::size_t(stack.back())];
          const int fl = flip[std::size_t(stack.back())];
          stack.pop_back();
          const std::int32_t start = fl ? f.e.second : f.e.first, end = fl ? f.e.first : f.e.second;  // side 0 runs start -> end
          for (const std::int32_t v : {start, end})
            for (int g : at_node[v]) {
              if (flip[std::size_t(g)] >= 0) continue;
              const auto& ge = fold_edges[std::size_t(g)].e;
              // Side 0 of g starts where f's ends, and ends where f's starts.
              flip[std::size_t(g)] = v == end ? (ge.first != v) : (ge.second != v);
              stack.push_back(g);
            }
        }
      }
      for (std::size_t f = 0; f < fold_edges.size(); ++f) {
        side[std::size_t(fold_edges[f].forward)] = flip[f] ? 1 : 0;
        side[std::size_t(fold_edges[f].backward)] = flip[f] ? 0 : 1;
      }
    }
    if (folds.empty()) {
      out.sheets.push_back(sheet);
      continue;
    }
    // Each element to the side of the fold it is nearer to, over the element middles (Dijkstra
    // from both sides at once): the sides meet half way round, where the sheet is cut as well.
    std::vector<std::vector<std::pair<int, double>>> next(sheet.size());
    for (const auto& [e, users] : at_edge)
      if (users.size() == 2 && !is_fold.count(e)) {
        const int a = users[0].first, b = users[1].first;
        const double d = glm::length(centroid[std::size_t(a)] - centroid[std::size_t(b)]);
        next[std::size_t(a)].push_back({b, d}), next[std::size_t(b)].push_back({a, d});
      }
    std::vector<double> dist(sheet.size(), 1e300);
    std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>, std::greater<>> queue;
    for (std::size_t i = 0; i < sheet.size(); ++i)
      if (side[i] >= 0) dist[i] = 0, queue.push({0.0, int(i)});
    while (!queue.empty()) {
      const auto [d, i] = queue.top();
      queue.pop();
      if (d > dist[std::size_t(i)]) continue;
      for (const auto& [j, w] : next[std::size_t(i)])
        if (d + w < dist[std::size_t(j)]) dist[std::size_t(j)] = d + w, side[std::size_t(j)] = side[std::size_t(i)], queue.push({d + w, j});
    }
    std::vector<std::int32_t> parts[3];
    for (std::size_t i = 0; i < sheet.size(); ++i) parts[side[i] < 0 ? 2 : side[i]].push_back(sheet[i]);
    for (auto& p : parts)
      if (!p.empty()) out.sheets.push_back(std::move(p));
    out.t_joint_lines.insert(out.t_joint_lines.end(), folds.begin(), folds.end());
    for (const auto& [e, users] : at_edge)
      if (users.size() == 2 && !is_fold.count(e) && side[std::size_t(users[0].first)] != side[std::size_t(users[1].first)])
        out.t_joint_lines.push_back({model.node_position(std::size_t(e.first)), model.node_position(std::size_t(e.second))});
    out.folds += int(folds.size());
  }
  return out;
}

}  // namespace tessera::fe
