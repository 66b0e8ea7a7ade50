// The end of every relaxation: the guard, the moved nodes, the figures and the quality report
// before and after.
#include <algorithm>
#include <array>
#include <cmath>

#include "relax_scope.hpp"
#include "tessera/fe/quality/quality.hpp"
#include "tessera/fe/quality/quality_metrics.hpp"

namespace tessera::fe::relax_detail {

namespace {

// The largest deviation of a moved element of the scope from the original surface.
double measure_deviation(const FeModel& model, const Scope& scope, const SurfaceConstraint& constraint,
                         const std::vector<glm::dvec3>& positions) {
  const auto pos = model.node_positions();
  auto at = [&](std::int32_t v) { return scope.index_of[v] >= 0 ? positions[scope.index_of[v]] : pos[v]; };
  double worst = 0;
  for (std::int32_t s : scope.shells) {
    const auto c = model.shell_corners(std::size_t(s));
    const int n = model.shell_corner_count(std::size_t(s));
    std::array<glm::dvec3, 4> p{};
    bool any = false;
    for (int k = 0; k < n; ++k) p[k] = at(c[k]), any = any || p[k] != pos[c[k]];
    if (any) worst = std::max(worst, element_deviation({p.data(), std::size_t(n)}, constraint));
  }
  return worst;
}

}  // namespace

std::future<QualityBefore> measure_quality_before(const FeModel& model, const QualityProfile& profile) {
  return std::async(std::launch::async, [&model, profile] {
    QualityParams qp;
    qp.profile = profile;
    QualityBefore b;
    b.result = compute_quality(model, qp);
    b.report = build_quality_report(model, b.result);
    return b;
  });
}

void finish(const FeModel& model, const Scope& scope, SurfaceConstraint& constraint, std::vector<glm::dvec3> positions,
            const Guard& guard, std::future<QualityBefore> before_future, RelaxResult& result) {
  const auto pos = model.node_positions();
  QualityBefore qb = before_future.get();
  const QualityResult& before = qb.result;
  const GuardResult g = pull_back(model, scope, constraint, guard, positions, &before.field);
  result.reverted_node_count = g.pulled_back_count;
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
  result.max_element_deviation = g.max_element_deviation;
  if (std::isnan(result.max_element_deviation)) result.max_element_deviation = measure_deviation(model, scope, constraint, positions);
  // After = before with the moved elements re-measured: no copy of the model, no second pass.
  QualityResult after = before;
  auto at = [&](std::int32_t v) { return scope.index_of[v] >= 0 ? positions[scope.index_of[v]] : pos[v]; };
  for (std::size_t s = 0; s < model.shell_count(); ++s) {
    const auto c = model.shell_corners(s);
    const int n = model.shell_corner_count(s);
    bool any = false;
    for (int k = 0; k < n; ++k) any = any || (c[k] >= 0 && at(c[k]) != pos[c[k]]);
    if (!any) continue;
    const ElementQuality q = n == 4 ? quad_quality({at(c[0]), at(c[1]), at(c[2]), at(c[3])}) : tria_quality({at(c[0]), at(c[1]), at(c[2])});
    for (Metric m : all_metrics) after.field.values[int(m)][s] = q.value(m);
  }
  apply_profile(after, guard.profile);
  result.quality_before = std::move(qb.report);
  result.quality_after = build_quality_report(model, after);
}

}  // namespace tessera::fe::relax_detail
