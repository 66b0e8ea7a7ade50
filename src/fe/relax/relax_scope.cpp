#include "relax_scope.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <tuple>

#include "tessera/fe/quality/quality_metrics.hpp"

namespace tessera::fe::relax_detail {

namespace {

bool finite(const glm::dvec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

std::array<std::int32_t, 4> sorted_corners(const FeModel& model, std::size_t s) {
  auto c = model.shell_corners(s);
  std::sort(c.begin(), c.begin() + model.shell_corner_count(s));
  return c;
}

void warn(RelaxInputReport& in, int count, const char* what) {
  if (count > 0) in.warnings.push_back(std::to_string(count) + " " + what);
}

}  // namespace

Status build_scope(const FeModel& model, const FeatureResult& features, std::span<const std::int32_t> only_nodes,
                   std::span<const std::int32_t> only_shells, Scope& scope, std::unique_ptr<SurfaceConstraint>& constraint) {
  const std::size_t n = model.node_count();
  const auto pos = model.node_positions();
  RelaxInputReport& in = scope.input;
  if (features.node_roles.size() != n)
    return Status::error(StatusCode::invalid_input, "relax: feature roles were computed for another model");
  for (std::int32_t s : only_shells)
    if (s < 0 || std::size_t(s) >= model.shell_count())
      return Status::error(StatusCode::invalid_input, "relax: shell index " + std::to_string(s) + " out of range");
  for (std::int32_t v : only_nodes)
    if (v < 0 || std::size_t(v) >= n)
      return Status::error(StatusCode::invalid_input, "relax: node index " + std::to_string(v) + " out of range");

  std::vector<std::int32_t> candidates;
  if (only_shells.empty()) {
    candidates.resize(model.shell_count());
    for (std::size_t s = 0; s < candidates.size(); ++s) candidates[s] = std::int32_t(s);
  } else {
    candidates.assign(only_shells.begin(), only_shells.end());
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  }

  // Bad nodes stay where they are: non-finite ones and the corners of unusable shells.
  std::vector<std::uint8_t> bad(n, 0), used(n, 0), nonfinite(n, 0);
  for (std::size_t v = 0; v < n; ++v)
    if (!finite(pos[v])) bad[v] = nonfinite[v] = 1, ++in.nonfinite_node_count;
  std::vector<std::pair<std::array<std::int32_t, 4>, std::int32_t>> keys;
  for (std::int32_t s : candidates) {
    const auto c = model.shell_corners(std::size_t(s));
    const int k = model.shell_corner_count(std::size_t(s));
    bool ok = true;
    for (int i = 0; i < k; ++i) ok = ok && !nonfinite[c[i]];
    const auto sc = sorted_corners(model, std::size_t(s));
    for (int i = 0; i + 1 < k; ++i) ok = ok && sc[i] != sc[i + 1];  // collapsed: a repeated corner
    if (ok) {
      // Zero area: every corner triangle degenerate.
      double area2 = 0;
      for (int i = 0; i < k; ++i) {
        const glm::dvec3 a = pos[c[i]], b = pos[c[(i + 1) % k]], p = pos[c[(i + k - 1) % k]];
        area2 = std::max(area2, glm::length(glm::cross(b - a, p - a)));
      }
      double e2 = 0;
      for (int i = 0; i < k; ++i) e2 = std::max(e2, glm::dot(pos[c[(i + 1) % k]] - pos[c[i]], pos[c[(i + 1) % k]] - pos[c[i]]));
      ok = area2 > 1e-12 * e2 && e2 > 0;
    }
    if (!ok) {
      ++in.skipped_shell_count;
      for (int i = 0; i < k; ++i) bad[c[i]] = 1;
      continue;
    }
    keys.push_back({sc, s});
  }
  std::sort(keys.begin(), keys.end());
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (i > 0 && keys[i].first == keys[i - 1].first) {
      ++in.duplicate_shell_count;
      continue;
    }
    scope.shells.push_back(keys[i].second);
  }
  std::sort(scope.shells.begin(), scope.shells.end());
  for (std::int32_t s : scope.shells) {
    const auto c = model.shell_corners(std::size_t(s));
    for (int i = 0; i < model.shell_corner_count(std::size_t(s)); ++i) used[c[i]] = 1;
  }

  // Unmerged coincident nodes (equal to rounding: coordinate systems resolved differently) would
  // slide apart along their twin boundaries: keep them.
  std::vector<std::int32_t> order;
  Bounds box;
  for (std::size_t v = 0; v < n; ++v)
    if (used[v]) order.push_back(std::int32_t(v)), box.add(pos[v]);
  const double tol = 1e-9 * 2 * box.radius();
  std::sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) { return std::tie(pos[a].x, a) < std::tie(pos[b].x, b); });
  std::vector<std::uint8_t> twin(n, 0);
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size() && pos[order[j]].x - pos[order[i]].x <= tol; ++j)
      if (glm::length(pos[order[j]] - pos[order[i]]) <= tol) twin[order[i]] = twin[order[j]] = 1;
  for (std::size_t v = 0; v < n; ++v)
    if (twin[v]) bad[v] = 1, ++in.coincident_node_count;

  std::vector<std::uint8_t> selected(n, only_nodes.empty() ? 1 : 0);
  for (std::int32_t v : only_nodes) selected[v] = 1;
  std::vector<std::int32_t> cand_nodes;
  for (std::size_t v = 0; v < n; ++v) {
    if (!used[v] || bad[v]) continue;
    if (!selected[v]) {
      ++in.unselected_node_count;
      continue;
    }
    if (features.node_roles[v] == NodeRole::corner || features.node_roles[v] == NodeRole::unused) {
      ++in.corner_node_count;
      continue;
    }
    cand_nodes.push_back(std::int32_t(v));
  }

  // Mean edge length of the relaxed shells before relaxation.
  std::vector<std::pair<std::int32_t, std::int32_t>> edges;
  for (std::int32_t s : scope.shells) {
    const auto c = model.shell_corners(std::size_t(s));
    const int k = model.shell_corner_count(std::size_t(s));
    for (int i = 0; i < k; ++i) edges.push_back(std::minmax(c[i], c[(i + 1) % k]));
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  double sum = 0;
  for (auto [a, b] : edges) sum += glm::length(pos[a] - pos[b]);
  scope.mean_edge_length = edges.empty() ? 0.0 : sum / double(edges.size());

  warn(in, in.nonfinite_node_count, "nodes with non-finite coordinates kept in place");
  warn(in, in.skipped_shell_count, "zero-area, collapsed or non-finite shells skipped (their nodes kept in place)");
  warn(in, in.duplicate_shell_count, "duplicate shells counted once");
  warn(in, in.coincident_node_count, "coincident unmerged nodes kept in place");

  constraint = std::make_unique<SurfaceConstraint>(model, features, cand_nodes, scope.shells);
  scope.index_of.assign(n, -1);
  for (std::size_t i = 0; i < constraint->size(); ++i) {
    const ConstraintKind k = constraint->kind(i);
    if (k == ConstraintKind::fixed) {
      ++in.corner_node_count;
      continue;
    }
    scope.index_of[constraint->node(i)] = std::int32_t(scope.movable.size());
    scope.movable.push_back(constraint->node(i));
    scope.slot.push_back(std::int32_t(i));
    ++(k == ConstraintKind::surface ? in.free_node_count : in.line_node_count);
  }
  in.movable_node_count = int(scope.movable.size());
  if (scope.movable.empty()) {
    std::string msg = "relax: no node can move (" + std::to_string(in.corner_node_count) + " corners or fixed feature nodes, " +
                      std::to_string(in.unselected_node_count) + " unselected, " + std::to_string(scope.shells.size()) +
                      " usable shells";
    for (const auto& w : in.warnings) msg += "; " + w;
    return Status::error(StatusCode::invalid_input, msg + ")");
  }
  return Status::success();
}

Neighbours build_neighbours(const FeModel& model, const Scope& scope) {
  // (movable index, node, diagonal) packed in one word, so sorting is a plain integer sort; an
  // edge (0) sorts before the same pair as a diagonal (1).
  std::vector<std::uint64_t> pairs;
  auto add = [&](std::int32_t a, std::int32_t b, std::uint64_t diag) {
    if (scope.index_of[a] >= 0) pairs.push_back(std::uint64_t(scope.index_of[a]) << 33 | std::uint64_t(b) << 1 | diag);
  };
  for (std::int32_t s : scope.shells) {
    const auto c = model.shell_corners(std::size_t(s));
    const int k = model.shell_corner_count(std::size_t(s));
    for (int i = 0; i < k; ++i) {
      add(c[i], c[(i + 1) % k], 0);
      add(c[(i + 1) % k], c[i], 0);
    }
    if (k == 4)
      for (int i = 0; i < 4; ++i) add(c[i], c[(i + 2) % 4], 1);
  }
  std::sort(pairs.begin(), pairs.end());
  Neighbours nb;
  nb.offsets.assign(scope.movable.size() + 1, 0);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (i > 0 && pairs[i - 1] >> 1 == pairs[i] >> 1) continue;  // the same pair again
    nb.nodes.push_back(std::int32_t(pairs[i] >> 1 & 0xffffffffu));
    nb.diagonal.push_back(std::uint8_t(pairs[i] & 1));
    ++nb.offsets[std::size_t(pairs[i] >> 33) + 1];
  }
  for (std::size_t i = 1; i < nb.offsets.size(); ++i) nb.offsets[i] += nb.offsets[i - 1];
  return nb;
}

}  // namespace tessera::fe::relax_detail
