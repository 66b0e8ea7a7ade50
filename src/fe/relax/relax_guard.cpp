// The guard every relaxation ends with. Springs only see edge lengths, so left alone they make
// some elements worse while most get better, and a node sliding across a kink below the crease
// angle (or along a bent line) keeps its own distance to the surface at zero while the element
// between it and its neighbours cuts the corner. The guard pulls such nodes back.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "relax_scope.hpp"
#include "tessera/core/parallel.hpp"
#include "tessera/fe/deviation/deviation.hpp"
#include "tessera/fe/quality/quality.hpp"
#include "tessera/fe/quality/quality_metrics.hpp"
#include "tessera/fe/quality/quality_report.hpp"

namespace tessera::fe::relax_detail {

namespace {

// Shells per thread below which the checks stay on the calling thread.
constexpr std::size_t kMinChunk = 64;
// Pull-back levels: the share of the move kept is 2^-level; kLevels is the original position.
constexpr std::uint8_t kLevels = 4;
// Line vertices either side searched for the relaxed line near an original vertex: a line node
// stays on the two segments at its own vertex (SurfaceConstraint), so two suffice.
constexpr int kLineWindow = 2;

struct Check {
  std::uint16_t hard_bits = 0;               // hard limits violated
  std::array<double, metric_count> values{};  // NaN where a metric does not apply
};

template <class At>
Check check(const FeModel& model, std::size_t s, const QualityProfile& profile, At&& at) {
  const auto c = model.shell_corners(s);
  const ElementQuality q = model.shell_corner_count(s) == 4 ? quad_quality({at(c[0]), at(c[1]), at(c[2]), at(c[3])})
                                                            : tria_quality({at(c[0]), at(c[1]), at(c[2])});
  Check out;
  for (Metric m : all_metrics) {
    out.values[int(m)] = q.value(m);
    if (check_limits(profile[m], q.value(m)) == LimitCheck::beyond_hard) out.hard_bits |= metric_bit(m);
  }
  return out;
}

// Metrics whose worst value the guard keeps: the angles and the Jacobian, the element's shape.
// Edge ratio and its kin are what the springs even out: on a regular strip of failing elements
// half of them must get longer for the other half to pass.
constexpr std::array kShapeMetrics{Metric::min_angle, Metric::max_angle, Metric::scaled_jacobian};

// No point of an element is farther from the surface than from its farthest corner, and the
// corners were on it: the largest corner distance bounds a closest-point search.
double diameter(const std::array<glm::dvec3, 4>& c, int n) {
  double d = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) d = std::max(d, glm::length(c[i] - c[j]));
  return d * (1 + 1e-9) + 1e-300;
}

bool worse(Metric m, double value, double than) {
  if (!std::isfinite(value) || !std::isfinite(than)) return false;
  return higher_is_worse(m) ? value > than : value < than;
}

}  // namespace

double element_deviation(std::span<const glm::dvec3> c, const SurfaceConstraint& constraint, double within,
                         std::span<const std::int32_t> hints) {
  // The points deviation() samples (k = 2), so the guard bounds what the map measures.
  thread_local std::vector<glm::dvec3> points;
  points.clear();
  sample_triangle(c[0], c[1], c[2], 2, points);
  if (c.size() == 4) sample_triangle(c[0], c[2], c[3], 2, points);
  double worst = 0;
  // A point on a hint triangle or one next to it (to rounding) is at distance 0 without a search:
  // on flat panels most are. (The hint cannot narrow the search radius: the BVH works in float.)
  const double on = 1e-12 * (glm::length(c[0] - c[2]) + 1e-300);
  for (const auto& p : points) {
    bool hit = false;
    for (std::int32_t t : hints) hit = hit || (t >= 0 && constraint.triangle_distance(t, p) <= on);
    for (std::size_t h = 0; h < hints.size() && !hit; ++h)  // then the triangles around them
      for (int k = 0; k < 3 && !hit && hints[h] >= 0; ++k) {
        const std::int32_t n = constraint.triangle_neighbour(hints[h], k);
        hit = n >= 0 && constraint.triangle_distance(n, p) <= on;
      }
    if (hit) continue;
    worst = std::max(worst, constraint.surface_distance(p, within));
    if (worst > within) break;
  }
  return worst;
}

// Distance from `p` to the polyline through the current positions of line.nodes[from..to].
template <class At>
double polyline_distance(const glm::dvec3& p, const SurfaceConstraint::Line& line, int from, int to, At&& at) {
  const int n = int(line.nodes.size());
  double best = std::numeric_limits<double>::infinity();
  for (int k = from; k < to; ++k) {
    const int a = line.closed ? ((k % (n - 1)) + (n - 1)) % (n - 1) : k;
    const int b = line.closed ? (a + 1) % (n - 1) : k + 1;
    if (a < 0 || b >= n) continue;
    const glm::dvec3 pa = at(line.nodes[a]), ab = at(line.nodes[b]) - pa;
    const double len2 = glm::dot(ab, ab);
    const double t = len2 > 0 ? std::clamp(glm::dot(p - pa, ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, glm::length(pa + ab * t - p));
  }
  return best;
}

// What the guard checks: an element (shell index), or a vertex of a feature line as it was (the
// relaxed line must still pass it, so sliding nodes do not cut a bend of the line).
struct Item {
  std::int32_t shell = -1;
  std::int32_t line = -1, vertex = -1;
};

// An item breaks the guard when its element newly fails a hard limit, when an angle or its
// Jacobian leaves the target range and becomes worse than the worst value any element of the
// scope had before (so the worst element never gets worse in shape), when its element leaves the
// original surface by more than max_deviation and by more than it did before, or when its line
// vertex lies farther than max_deviation from the relaxed line. The movable nodes of a breaking
// item then keep half their move, a quarter, an eighth, then none, each re-projected onto its
// constraint (several steps at once where a distance is several times the bound); a share of
// none is the original position, where nothing breaks, so this ends.
GuardResult pull_back(const FeModel& model, const Scope& scope, SurfaceConstraint& constraint, const Guard& guard,
                      std::vector<glm::dvec3>& positions, const QualityField* before_quality) {
  if (!guard.keep_quality && !guard.max_deviation) return {};
  const auto pos = model.node_positions();
  const std::vector<glm::dvec3> relaxed = positions;
  const auto movable = [&](std::int32_t v) { return v >= 0 ? scope.index_of[v] : -1; };
  std::vector<std::uint8_t> in_scope(model.shell_count(), 0);
  for (std::int32_t s : scope.shells) in_scope[std::size_t(s)] = 1;

  // Items and, per movable node, the items it takes part in (to re-check when it moves).
  std::vector<Item> items;
  std::vector<std::vector<std::int32_t>> node_items(scope.movable.size());
  for (std::size_t s = 0; s < model.shell_count(); ++s) {
    const auto c = model.shell_corners(s);
    bool any = false;
    for (int k = 0; k < model.shell_corner_count(s); ++k)
      if (const auto i = movable(c[k]); i >= 0) any = true, node_items[i].push_back(std::int32_t(items.size()));
    if (any) items.push_back({std::int32_t(s), -1, -1});
  }
  const auto& lines = constraint.lines();
  if (guard.max_deviation)
    for (std::size_t l = 0; l < lines.size(); ++l) {
      const int n = int(lines[l].nodes.size()), vertices = lines[l].closed ? n - 1 : n;
      for (int k = 0; k < vertices; ++k) {
        const auto first = std::int32_t(items.size());
        bool any = false;
        for (int w = k - kLineWindow; w <= k + kLineWindow; ++w) {
          const int j = lines[l].closed ? ((w % vertices) + vertices) % vertices : w;
          if (j < 0 || j >= n) continue;
          if (const auto i = movable(lines[l].nodes[j]); i >= 0) any = true, node_items[i].push_back(first);
        }
        if (any) items.push_back({-1, std::int32_t(l), k});
      }
    }
  for (auto& v : node_items) std::sort(v.begin(), v.end()), v.erase(std::unique(v.begin(), v.end()), v.end());

  auto original = [&](std::int32_t v) { return pos[v]; };
  auto moved = [&](std::int32_t v) { return scope.index_of[v] >= 0 ? positions[scope.index_of[v]] : pos[v]; };
  auto corners = [&](std::size_t s, auto&& at) {
    const auto c = model.shell_corners(s);
    std::array<glm::dvec3, 4> p{};
    for (int k = 0; k < model.shell_corner_count(s); ++k) p[k] = at(c[k]);
    return p;
  };

  std::vector<Check> before(items.size());
  std::vector<double> deviation_before(items.size(), std::nan(""));  // computed when first needed
  std::vector<double> deviation_now(items.size(), 0.0);  // at the last check; an item never checked has not moved
  std::array<double, metric_count> worst_before;
  worst_before.fill(std::nan(""));
  for (std::size_t a = 0; a < items.size() && items[a].shell >= 0; ++a) {
    const std::size_t sh = std::size_t(items[a].shell);
    if (before_quality) {  // the same numbers, already measured for the report
      const ElementQuality q = before_quality->element(sh);
      before[a].hard_bits = before_quality->hard_fail[sh];
      for (Metric m : all_metrics) before[a].values[int(m)] = q.value(m);
    } else {
      before[a] = check(model, sh, guard.profile, original);
    }
    for (Metric m : all_metrics) {
      const double v = before[a].values[int(m)];
      if (!std::isfinite(worst_before[int(m)]) || worse(m, v, worst_before[int(m)])) worst_before[int(m)] = v;
    }
  }
  // Levels to pull back for a distance d over the bound: distances off the surface grow about
  // linearly with the move, so halving the move log2(d / bound) times brings d under it in one
  // round where halving once per round would take several.
  auto levels_for = [&](double d) -> std::uint8_t {
    return std::uint8_t(std::clamp(std::ceil(std::log2(d / *guard.max_deviation)), 1.0, double(kLevels)));
  };
  // 0: the item passes; else how many levels to pull its nodes back.
  auto breaks = [&](std::size_t a) -> std::uint8_t {
    const Item& it = items[a];
    if (it.line >= 0) {
      const auto& line = lines[std::size_t(it.line)];
      const double d = polyline_distance(line.points[std::size_t(it.vertex)], line, it.vertex - kLineWindow, it.vertex + kLineWindow, moved);
      return d > *guard.max_deviation ? levels_for(d) : 0;
    }
    const std::size_t s = std::size_t(it.shell);
    if (guard.keep_quality) {
      const Check now = check(model, s, guard.profile, moved);
      if (now.hard_bits & ~before[a].hard_bits) return 1;
      for (Metric m : kShapeMetrics)
        if (worse(m, now.values[int(m)], worst_before[int(m)]) && check_limits(guard.profile[m], now.values[int(m)]) != LimitCheck::ok)
          return 1;
    }
    if (guard.max_deviation && in_scope[s]) {
      const int n = model.shell_corner_count(s);
      const auto now = corners(s, moved);
      const std::span<const glm::dvec3> c{now.data(), std::size_t(n)};
      std::array<std::int32_t, 4> hints{-1, -1, -1, -1};
      const auto cn = model.shell_corners(s);
      for (int k = 0; k < n; ++k)
        if (const auto i = movable(cn[k]); i >= 0) hints[k] = constraint.surface_hint(std::size_t(scope.slot[i]));
      double& d = deviation_now[a];
      d = element_deviation(c, constraint, *guard.max_deviation, {hints.data(), std::size_t(n)});  // exact when within the bound
      if (d > *guard.max_deviation) {
        // An element as it was lies on the surface (its triangles are the surface), so this is
        // only exact where an element was off it to begin with (say, a shell of another part).
        if (std::isnan(deviation_before[a])) {
          const auto was = corners(s, original);
          const std::span<const glm::dvec3> w{was.data(), std::size_t(n)};
          deviation_before[a] = element_deviation(w, constraint, *guard.max_deviation);
          if (deviation_before[a] > *guard.max_deviation) deviation_before[a] = element_deviation(w, constraint, diameter(was, n));
        }
        const double exact = element_deviation(c, constraint, diameter(now, n));
        if (deviation_before[a] <= *guard.max_deviation) return levels_for(exact);
        d = exact;
        if (d > deviation_before[a]) return 1;
      }
    }
    return 0;
  };
  // The nodes a breaking item pulls back: an element's corners; a line vertex's own node and
  // its neighbours along the line.
  // Pairs (levels << 32 | movable index), so the largest pull per node sorts last.
  auto pulled = [&](const Item& it, std::uint8_t levels, std::vector<std::uint64_t>& out) {
    auto add = [&](std::int32_t i) {
      if (i >= 0) out.push_back(std::uint64_t(i) << 8 | levels);
    };
    if (it.shell >= 0) {
      const auto c = model.shell_corners(std::size_t(it.shell));
      for (int k = 0; k < model.shell_corner_count(std::size_t(it.shell)); ++k) add(movable(c[k]));
      return;
    }
    const auto& line = lines[std::size_t(it.line)];
    const int n = int(line.nodes.size()), vertices = line.closed ? n - 1 : n;
    for (int w = it.vertex - 1; w <= it.vertex + 1; ++w) {
      const int j = line.closed ? ((w % vertices) + vertices) % vertices : w;
      if (j >= 0 && j < n) add(movable(line.nodes[j]));
    }
  };

  // First round: only items with a moved node; the others are as they were, which passes.
  std::vector<std::int32_t> queue;
  for (std::size_t i = 0; i < scope.movable.size(); ++i)
    if (positions[i] != pos[scope.movable[i]]) queue.insert(queue.end(), node_items[i].begin(), node_items[i].end());
  std::sort(queue.begin(), queue.end());
  queue.erase(std::unique(queue.begin(), queue.end()), queue.end());
  std::vector<std::uint8_t> level(scope.movable.size(), 0);
  std::vector<std::uint8_t> bad;
  while (!queue.empty()) {
      bad.assign(queue.size(), 0);
    parallel_chunks(queue.size(), kMinChunk, std::size_t(guard.threads), [&](std::size_t b, std::size_t e) {
      for (std::size_t q = b; q < e; ++q) bad[q] = breaks(std::size_t(queue[q]));
    });
    std::vector<std::uint64_t> lower;
    for (std::size_t q = 0; q < queue.size(); ++q)
      if (bad[q]) pulled(items[std::size_t(queue[q])], bad[q], lower);
    std::sort(lower.begin(), lower.end());
    std::vector<std::int32_t> next;
    for (std::size_t k = 0; k < lower.size(); ++k) {
      const auto i = std::int32_t(lower[k] >> 8);
      if ((k + 1 < lower.size() && lower[k + 1] >> 8 == lower[k] >> 8) || level[i] >= kLevels) continue;  // the largest pull only
      const std::int32_t v = scope.movable[i];
      level[i] = std::uint8_t(std::min<int>(kLevels, level[i] + int(lower[k] & 0xff)));
      positions[i] = level[i] >= kLevels
                         ? pos[v]
                         : constraint.project(std::size_t(scope.slot[i]), pos[v] + (relaxed[i] - pos[v]) / double(1 << level[i]));
      next.insert(next.end(), node_items[i].begin(), node_items[i].end());
    }
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    queue = std::move(next);
  }
  // The last check of every item passed (or found it back where it was), so its deviation is
  // the element's now.
  GuardResult out;
  for (auto l : level) out.pulled_back_count += l > 0;
  if (guard.max_deviation) {
    out.max_element_deviation = 0;
    for (std::size_t a = 0; a < items.size(); ++a)
      if (items[a].shell >= 0 && in_scope[std::size_t(items[a].shell)]) out.max_element_deviation = std::max(out.max_element_deviation, deviation_now[a]);
  }
  return out;
}

}  // namespace tessera::fe::relax_detail
