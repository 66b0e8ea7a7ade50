// The end of every relaxation: the quality guard, the moved nodes, the figures and the quality
// report before and after.
#include <algorithm>
#include <cmath>

#include "relax_scope.hpp"
#include "tessera/fe/quality/quality.hpp"
#include "tessera/fe/quality/quality_metrics.hpp"

namespace tessera::fe::relax_detail {

namespace {

template <class Pos>
std::uint16_t hard_fail_bits(const FeModel& model, std::size_t s, const QualityProfile& profile, Pos&& at) {
  const auto c = model.shell_corners(s);
  const ElementQuality q = model.shell_corner_count(s) == 4 ? quad_quality({at(c[0]), at(c[1]), at(c[2]), at(c[3])})
                                                            : tria_quality({at(c[0]), at(c[1]), at(c[2])});
  std::uint16_t bits = 0;
  for (Metric m : all_metrics)
    if (check_limits(profile[m], q.value(m)) == LimitCheck::beyond_hard) bits |= metric_bit(m);
  return bits;
}

// Pulls the nodes of every element that would fail a hard limit it passed before back towards
// their original positions (half the move, a quarter, an eighth, then none), re-projected onto
// their constraints, until no element newly fails. Each round lowers some node's share and a
// share of 0 is the original position, so this ends.
int keep_quality(const FeModel& model, const Scope& scope, SurfaceConstraint& constraint, const QualityProfile& profile,
                 std::vector<glm::dvec3>& positions) {
  const auto pos = model.node_positions();
  const std::vector<glm::dvec3> relaxed = positions;
  std::vector<std::int32_t> affected;  // shells (whole model) with a movable corner
  std::vector<std::vector<std::int32_t>> node_shells(scope.movable.size());
  for (std::size_t s = 0; s < model.shell_count(); ++s) {
    const auto c = model.shell_corners(s);
    bool any = false;
    for (int k = 0; k < model.shell_corner_count(s); ++k)
      if (c[k] >= 0 && scope.index_of[c[k]] >= 0) {
        any = true;
        node_shells[scope.index_of[c[k]]].push_back(std::int32_t(affected.size()));
      }
    if (any) affected.push_back(std::int32_t(s));
  }
  auto original = [&](std::int32_t v) { return pos[v]; };
  auto moved = [&](std::int32_t v) { return scope.index_of[v] >= 0 ? positions[scope.index_of[v]] : pos[v]; };
  std::vector<std::uint16_t> before(affected.size());
  for (std::size_t a = 0; a < affected.size(); ++a) before[a] = hard_fail_bits(model, std::size_t(affected[a]), profile, original);
  std::vector<std::int32_t> queue(affected.size());
  for (std::size_t a = 0; a < queue.size(); ++a) queue[a] = std::int32_t(a);
  std::vector<std::uint8_t> level(scope.movable.size(), 0);  // share of the move = 2^-level, 4 = none
  while (!queue.empty()) {
    std::vector<std::int32_t> lower;
    for (std::int32_t a : queue) {
      const std::size_t s = std::size_t(affected[a]);
      if (!(hard_fail_bits(model, s, profile, moved) & ~before[a])) continue;
      const auto c = model.shell_corners(s);
      for (int k = 0; k < model.shell_corner_count(s); ++k) {
        const std::int32_t i = scope.index_of[c[k]];
        if (i >= 0 && level[i] < 4) lower.push_back(i);
      }
    }
    std::sort(lower.begin(), lower.end());
    lower.erase(std::unique(lower.begin(), lower.end()), lower.end());
    std::vector<std::int32_t> next;
    for (std::int32_t i : lower) {
      const std::int32_t v = scope.movable[i];
      ++level[i];
      positions[i] = level[i] >= 4 ? pos[v]
                                   : constraint.project(std::size_t(scope.slot[i]), pos[v] + (relaxed[i] - pos[v]) / double(1 << level[i]));
      next.insert(next.end(), node_shells[i].begin(), node_shells[i].end());
    }
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    queue = std::move(next);
  }
  int reduced = 0;
  for (auto l : level) reduced += l > 0;
  return reduced;
}

}  // namespace

void finish(const FeModel& model, const Scope& scope, SurfaceConstraint& constraint, std::vector<glm::dvec3> positions,
            bool keep, const QualityProfile& profile, RelaxResult& result) {
  const auto pos = model.node_positions();
  if (keep) result.reverted_node_count = keep_quality(model, scope, constraint, profile, positions);
  result.mean_edge_length = scope.mean_edge_length;
  for (std::size_t i = 0; i < scope.movable.size(); ++i) {
    const std::int32_t v = scope.movable[i];
    const glm::dvec3 p = positions[i];
    if (p == pos[v] || !std::isfinite(p.x + p.y + p.z)) continue;
    result.nodes.push_back(v);
    result.positions.push_back(p);
    result.max_displacement = std::max(result.max_displacement, glm::length(p - pos[v]));
    result.max_surface_distance = std::max(result.max_surface_distance, constraint.surface_distance(p));
    result.max_line_distance = std::max(result.max_line_distance, constraint.line_distance(std::size_t(scope.slot[i]), p));
  }
  result.nodes_moved_count = int(result.nodes.size());
  QualityParams qp;
  qp.profile = profile;
  result.quality_before = build_quality_report(model, compute_quality(model, qp));
  FeModel after = model;
  after.apply_node_moves(result.nodes, result.positions);
  result.quality_after = build_quality_report(after, compute_quality(after, qp));
}

}  // namespace tessera::fe::relax_detail
