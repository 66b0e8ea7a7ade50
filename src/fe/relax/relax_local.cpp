// Hierarchical relaxation (thesis §2.3.2): a ring sweep from the picked node, then sweeps over the
// nodes that moved and whose neighbours moved. Sequential (each placement reads the latest
// positions of its neighbours), so the result is deterministic.
#include "tessera/fe/relax/relax_local.hpp"

#include <algorithm>
#include <cmath>

#include "relax_scope.hpp"

namespace tessera::fe {

RelaxLocalResult relax_local(const FeModel& model, const FeatureResult& features, const RelaxLocalParams& params,
                             Progress& progress) {
  RelaxLocalResult result;
  result.status = capture_status([&]() -> Status {
    if (params.start_node < 0 || std::size_t(params.start_node) >= model.node_count())
      return Status::error(StatusCode::invalid_input, "relax-local: start node index " + std::to_string(params.start_node) +
                                                          " is not a node of the model");
    if (!(params.threshold > 0) || params.max_iterations < 0 || params.max_rings < 0)
      return Status::error(StatusCode::invalid_input, "relax-local: need threshold > 0, max_iterations >= 0, max_rings >= 0");
    relax_detail::Scope scope;
    std::future<relax_detail::QualityBefore> quality_before;
    std::unique_ptr<SurfaceConstraint> constraint;
    Status s = relax_detail::build_scope(model, features, params.only_nodes, params.only_shells, scope, constraint);
    if (s.ok()) quality_before = relax_detail::measure_quality_before(model, params.profile);
    result.input = scope.input;
    if (!s.ok()) return s;
    const relax_detail::Neighbours nb = relax_detail::build_neighbours(model, scope);
    const auto pos = model.node_positions();
    const std::size_t m = scope.movable.size();
    std::vector<glm::dvec3> cur(m);
    for (std::size_t i = 0; i < m; ++i) cur[i] = pos[scope.movable[i]];
    const double thr = params.threshold * scope.mean_edge_length;
    auto at = [&](std::int32_t v) { return scope.index_of[v] >= 0 ? cur[scope.index_of[v]] : pos[v]; };
    // Moves movable node i to the constrained middle of its edge neighbours; returns how far.
    auto place = [&](std::size_t i) {
      glm::dvec3 sum(0);
      int count = 0;
      for (std::int32_t k = nb.offsets[i]; k < nb.offsets[i + 1]; ++k)
        if (!nb.diagonal[k]) sum += at(nb.nodes[k]), ++count;
      if (count == 0) return 0.0;
      const glm::dvec3 p = constraint->project(std::size_t(scope.slot[i]), sum / double(count));
      const double d = glm::length(p - cur[i]);
      cur[i] = p;
      ++result.node_update_count;
      return d;
    };

    // Rings around the start node over the model's edges (the start may itself be fixed).
    std::vector<std::vector<std::int32_t>> node_nb(model.node_count());
    for (std::int32_t sh : scope.shells) {
      const auto c = model.shell_corners(std::size_t(sh));
      const int k = model.shell_corner_count(std::size_t(sh));
      for (int j = 0; j < k; ++j) node_nb[c[j]].push_back(c[(j + 1) % k]), node_nb[c[(j + 1) % k]].push_back(c[j]);
    }
    std::vector<std::uint8_t> seen(model.node_count(), 0);
    std::vector<double> moved_by(m, 0.0);
    std::vector<std::int32_t> order;  // movable indices in ring order
    std::vector<std::int32_t> ring{params.start_node};
    seen[params.start_node] = 1;
    bool previous_quiet = false;
    while (!ring.empty()) {
      progress.check();
      double ring_max = 0;
      for (std::int32_t v : ring) {
        const std::int32_t i = scope.index_of[v];
        if (i < 0) continue;
        moved_by[i] = place(std::size_t(i));
        ring_max = std::max(ring_max, moved_by[i]);
        order.push_back(i);
      }
      ++result.ring_count;
      const bool quiet = ring_max <= thr;
      if ((quiet && previous_quiet && result.ring_count > 1) || (params.max_rings && result.ring_count >= params.max_rings)) break;
      previous_quiet = quiet;
      std::vector<std::int32_t> next;
      for (std::int32_t v : ring)
        for (std::int32_t w : node_nb[v])
          if (!seen[w]) seen[w] = 1, next.push_back(w);
      std::sort(next.begin(), next.end());
      ring = std::move(next);
    }
    result.iteration_count = 1;

    // Later sweeps: nodes that moved themselves and have a neighbour that moved.
    for (int it = 0; it < params.max_iterations; ++it) {
      progress.check();
      std::vector<std::int32_t> visit;
      for (std::int32_t i : order) {
        if (moved_by[i] <= thr) continue;
        bool neighbour_moved = false;
        for (std::int32_t k = nb.offsets[i]; k < nb.offsets[i + 1] && !neighbour_moved; ++k) {
          const std::int32_t j = scope.index_of[nb.nodes[k]];
          neighbour_moved = j >= 0 && moved_by[j] > thr;
        }
        if (neighbour_moved) visit.push_back(i);
      }
      if (visit.empty()) break;
      std::vector<double> now(m, 0.0);
      double sweep_max = 0;
      for (std::int32_t i : visit) sweep_max = std::max(sweep_max, now[i] = place(std::size_t(i)));
      moved_by = std::move(now);
      ++result.iteration_count;
      if (sweep_max <= thr) break;
    }
    progress.set_stage("relax-local: quality");
    relax_detail::finish(model, scope, *constraint, std::move(cur), relax_detail::guard_of(params, scope), std::move(quality_before), result);
    return Status::success();
  });
  relax_detail::drop_positions_unless_ok(result);
  return result;
}

}  // namespace tessera::fe
