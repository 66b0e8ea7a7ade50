// Warping removal as Jacobi sweeps: all targets of a sweep are computed from the same positions and
// only then averaged per node, so the result does not depend on the order of the quads (thesis
// §2.3.1: "the new coordinates are set no earlier than all elements are checked"). The best sweep
// (fewest quads above the limit, then least total excess) is the one returned.
#include "tessera/fe/unwarp/unwarp.hpp"

#include <algorithm>
#include <cmath>

#include "tessera/core/triangle_bvh.hpp"
#include "tessera/fe/quality/quality.hpp"
#include "tessera/fe/quality/quality_metrics.hpp"
#include "tessera/fe/topology/topology.hpp"

namespace tessera::fe {

const char* to_string(UnwarpRemain reason) {
  switch (reason) {
    case UnwarpRemain::pinned: return "pinned";
    case UnwarpRemain::no_progress: return "no_progress";
    case UnwarpRemain::iteration_limit: return "iteration_limit";
    case UnwarpRemain::degenerate: return "degenerate";
    case UnwarpRemain::other_criterion: return "other_criterion";
    case UnwarpRemain::duplicate: return "duplicate";
  }
  return "?";
}

namespace {

bool finite(const glm::dvec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

glm::dvec3 unit_or_zero(const glm::dvec3& v) {
  const double l = glm::length(v);
  return l > 1e-300 && std::isfinite(l) ? v / l : glm::dvec3(0.0);
}

enum class PlaneOutcome { ok, pinned, degenerate };

/// The smoothing plane of a quad (eq. 2.4) and its nodes' projections onto it (eq. 2.5). Fixed
/// nodes stay where they are: the plane is turned to contain them (one fixed node: through it;
/// two: normal made orthogonal to their segment; three: their plane).
PlaneOutcome quad_targets(const std::array<glm::dvec3, 4>& p, const std::array<bool, 4>& movable, std::array<glm::dvec3, 4>& target) {
  for (const auto& x : p)
    if (!finite(x)) return PlaneOutcome::degenerate;
  const QuadWarpSplits w = quad_warp_splits(p);
  glm::dvec3 n1, n2;
  if (w.split02_deg >= w.split13_deg) {
    n1 = glm::cross(p[1] - p[0], p[2] - p[0]);
    n2 = glm::cross(p[3] - p[2], p[0] - p[2]);
  } else {
    n1 = glm::cross(p[2] - p[1], p[3] - p[1]);
    n2 = glm::cross(p[0] - p[3], p[1] - p[3]);
  }
  n1 = unit_or_zero(n1);
  n2 = unit_or_zero(n2);
  glm::dvec3 n = unit_or_zero(n1 + n2);
  if (n1 == glm::dvec3(0.0) || n2 == glm::dvec3(0.0) || glm::length(n1 + n2) < 1e-9) return PlaneOutcome::degenerate;

  int fixed[4], nf = 0;
  for (int i = 0; i < 4; ++i)
    if (!movable[i]) fixed[nf++] = i;
  glm::dvec3 origin = 0.25 * (p[0] + p[1] + p[2] + p[3]);
  const double scale = std::max({glm::length(p[2] - p[0]), glm::length(p[3] - p[1])});
  if (nf == 4) return PlaneOutcome::pinned;
  if (nf == 1) origin = p[fixed[0]];
  if (nf == 2) {
    const glm::dvec3 u = unit_or_zero(p[fixed[1]] - p[fixed[0]]);
    const glm::dvec3 m = n - glm::dot(n, u) * u;
    if (glm::length(m) < 1e-6) return PlaneOutcome::pinned;
    n = glm::normalize(m);
    origin = p[fixed[0]];
  }
  if (nf == 3) {
    const glm::dvec3 c = glm::cross(p[fixed[1]] - p[fixed[0]], p[fixed[2]] - p[fixed[0]]);
    if (glm::length(c) < 1e-9 * scale * scale) return PlaneOutcome::pinned;
    n = glm::normalize(glm::dot(c, n) < 0 ? -c : c);
    origin = p[fixed[0]];
  }
  const double d = glm::dot(n, origin);
  for (int i = 0; i < 4; ++i) target[i] = movable[i] ? p[i] + (d - glm::dot(n, p[i])) * n : p[i];
  return PlaneOutcome::ok;
}

class Unwarper {
 public:
  Unwarper(const FeModel& m, const UnwarpParams& p, Progress& progress) : m_(m), p_(p), progress_(progress) {}

  UnwarpResult run() {
    setup();
    progress_.set_stage("unwarp");
    sweep();
    progress_.check();
    finish();
    return std::move(r_);
  }

 private:
  void setup() {
    for (auto s : p_.only_shells)
      if (s < 0 || std::size_t(s) >= m_.shell_count()) throw Error(StatusCode::invalid_input, "unwarp: shell index out of range");
    for (auto v : p_.only_nodes)
      if (v < 0 || std::size_t(v) >= m_.node_count()) throw Error(StatusCode::invalid_input, "unwarp: node index out of range");
    const FeatureResult f = detect_features(m_, {.crease_angle = p_.crease_angle, .corner_angle = p_.corner_angle}, progress_);
    throw_if_failed(f.status);
    r_.corner_count = f.corner_count;
    pos_.assign(m_.node_positions().begin(), m_.node_positions().end());
    movable_.assign(m_.node_count(), p_.only_nodes.empty() ? 1 : 0);
    for (auto v : p_.only_nodes) movable_[v] = 1;
    for (auto c : f.corner_nodes) movable_[c] = 0;
    for (std::size_t v = 0; v < pos_.size(); ++v)
      if (!finite(pos_[v])) movable_[v] = 0;

    // Quads with four distinct corners; a quad with the corner set of an earlier one is skipped.
    std::vector<std::pair<std::array<std::int32_t, 4>, std::int32_t>> keyed;
    auto consider = [&](std::int32_t s) {
      std::array<std::int32_t, 4> c{};
      if (distinct_corners(m_, s, c) != 4) return;
      auto k = c;
      std::sort(k.begin(), k.end());
      keyed.push_back({k, s});
    };
    if (p_.only_shells.empty())
      for (std::size_t s = 0; s < m_.shell_count(); ++s) consider(std::int32_t(s));
    else
      for (auto s : p_.only_shells) consider(s);
    std::sort(keyed.begin(), keyed.end());
    for (std::size_t i = 0; i < keyed.size(); ++i) {
      if (i > 0 && keyed[i].first == keyed[i - 1].first) { ++r_.duplicate_count; duplicates_.push_back(keyed[i].second); continue; }
      quads_.push_back(keyed[i].second);
    }
    std::sort(quads_.begin(), quads_.end());
    quads_.erase(std::unique(quads_.begin(), quads_.end()), quads_.end());
  }

  std::array<glm::dvec3, 4> corners_at(std::int32_t s, const std::vector<glm::dvec3>& pos) const {
    const auto c = m_.shell_corners(s);
    return {pos[c[0]], pos[c[1]], pos[c[2]], pos[c[3]]};
  }
  double warping(std::int32_t s, const std::vector<glm::dvec3>& pos) const {
    const auto w = quad_warp_splits(corners_at(s, pos));
    return std::max(w.split02_deg, w.split13_deg);
  }

  void sweep() {
    std::vector<glm::dvec3> sum(pos_.size());
    std::vector<std::int32_t> hits(pos_.size(), 0);
    std::vector<std::int32_t> touched;
    best_ = pos_;
    std::size_t best_count = SIZE_MAX;
    double best_excess = INFINITY;
    int stalled = 0;
    stop_ = UnwarpRemain::no_progress;
    for (int it = 0;; ++it) {
      progress_.check();
      progress_.report(it, p_.max_iterations);
      std::size_t count = 0;
      double excess = 0;
      touched.clear();
      bool any_target = false;
      for (auto s : quads_) {
        const double w = warping(s, pos_);
        if (!(w <= p_.warping_limit)) ++count;
        if (!(w > p_.warping_limit)) continue;
        excess += std::isfinite(w) ? w - p_.warping_limit : 0.0;
        const auto c = m_.shell_corners(s);
        std::array<bool, 4> mv{};
        for (int i = 0; i < 4; ++i) mv[i] = movable_[c[i]] != 0;
        std::array<glm::dvec3, 4> t{};
        if (quad_targets(corners_at(s, pos_), mv, t) != PlaneOutcome::ok) continue;
        for (int i = 0; i < 4; ++i) {
          if (!mv[i] || !finite(t[i])) continue;
          if (hits[c[i]]++ == 0) { sum[c[i]] = glm::dvec3(0.0); touched.push_back(c[i]); }
          sum[c[i]] += t[i];
          any_target = true;
        }
      }
      if (it == 0) r_.warped_before_count = int(count);
      if (count < best_count || (count == best_count && excess < best_excess * (1 - 1e-9))) {
        const bool improved = count < best_count || excess < best_excess * (1 - 1e-4);
        best_count = count;
        best_excess = excess;
        best_ = pos_;
        stalled = improved ? 0 : stalled + 1;
      } else {
        ++stalled;
      }
      r_.iteration_count = it;
      if (count == 0) break;
      if (!any_target) { stop_ = UnwarpRemain::pinned; break; }
      if (stalled >= 30) { stop_ = UnwarpRemain::no_progress; break; }
      if (it >= p_.max_iterations) { stop_ = UnwarpRemain::iteration_limit; break; }
      for (auto v : touched) {
        pos_[v] = sum[v] / double(hits[v]);
        hits[v] = 0;
      }
    }
    pos_.swap(best_);
  }

  std::uint16_t hard_bits(std::size_t s, std::span<const glm::dvec3> pos) const {
    const auto c = m_.shell_corners(s);
    const ElementQuality q = m_.shell_corner_count(s) == 4 ? quad_quality({pos[c[0]], pos[c[1]], pos[c[2]], pos[c[3]]})
                                                           : tria_quality({pos[c[0]], pos[c[1]], pos[c[2]]});
    std::uint16_t bits = 0;
    for (int k = 0; k < metric_count; ++k)
      if (check_limits(profile_[Metric(k)], q.value(Metric(k))) == LimitCheck::beyond_hard) bits |= std::uint16_t(1u << k);
    return bits;
  }

  // Puts back the nodes of every element that would newly fail a hard limit, until none does.
  void guard_quality() {
    const auto orig = m_.node_positions();
    std::vector<std::int32_t> first(m_.node_count() + 1, 0), shells;
    for (std::size_t s = 0; s < m_.shell_count(); ++s)
      for (int i = 0; i < m_.shell_corner_count(s); ++i) ++first[std::size_t(m_.shell_corners(s)[i]) + 1];
    for (std::size_t i = 1; i < first.size(); ++i) first[i] += first[i - 1];
    shells.resize(std::size_t(first.back()));
    {
      std::vector<std::int32_t> fill(first.begin(), first.end() - 1);
      for (std::size_t s = 0; s < m_.shell_count(); ++s)
        for (int i = 0; i < m_.shell_corner_count(s); ++i) shells[std::size_t(fill[std::size_t(m_.shell_corners(s)[i])]++)] = std::int32_t(s);
    }
    reverted_.assign(m_.node_count(), 0);
    std::vector<std::uint8_t> seen(m_.shell_count(), 0);
    for (int round = 0;; ++round) {
      std::vector<std::int32_t> around;
      for (std::size_t v = 0; v < pos_.size(); ++v)
        if (movable_[v] && pos_[v] != orig[v])
          for (auto i = first[v]; i < first[v + 1]; ++i)
            if (!seen[std::size_t(shells[std::size_t(i)])]) { seen[std::size_t(shells[std::size_t(i)])] = 1; around.push_back(shells[std::size_t(i)]); }
      std::vector<std::int32_t> back;
      for (auto s : around) {
        seen[std::size_t(s)] = 0;
        if (hard_bits(std::size_t(s), pos_) & ~hard_bits(std::size_t(s), orig)) back.push_back(s);
      }
      if (back.empty()) return;
      for (auto s : back) {
        const auto c = m_.shell_corners(std::size_t(s));
        for (int i = 0; i < m_.shell_corner_count(std::size_t(s)); ++i) {
          const auto v = std::size_t(c[i]);
          if (round < 50) { pos_[v] = orig[v]; reverted_[v] = 1; }
        }
      }
      if (round >= 50) {  // give up on partial repairs: everything back
        for (std::size_t v = 0; v < pos_.size(); ++v)
          if (pos_[v] != orig[v] && movable_[v]) { pos_[v] = orig[v]; reverted_[v] = 1; }
        return;
      }
    }
  }

  void finish() {
    guard_quality();
    const auto orig = m_.node_positions();
    for (std::size_t v = 0; v < pos_.size(); ++v)
      if (movable_[v] && pos_[v] != orig[v]) {
        r_.nodes.push_back(std::int32_t(v));
        r_.positions.push_back(pos_[v]);
        r_.max_displacement = std::max(r_.max_displacement, glm::length(pos_[v] - orig[v]));
      }
    r_.nodes_moved_count = int(r_.nodes.size());
    std::vector<std::int32_t> all = quads_;
    all.insert(all.end(), duplicates_.begin(), duplicates_.end());
    std::sort(all.begin(), all.end());
    std::vector<std::uint8_t> duplicate(m_.shell_count(), 0);
    for (auto s : duplicates_) duplicate[std::size_t(s)] = 1;
    for (auto s : all) {
      const double w = warping(s, pos_);
      if (w <= p_.warping_limit) continue;
      const auto c = m_.shell_corners(s);
      std::array<bool, 4> mv{};
      bool reverted = false;
      for (int i = 0; i < 4; ++i) { mv[i] = movable_[c[i]] != 0; reverted = reverted || reverted_[c[i]]; }
      std::array<glm::dvec3, 4> t{};
      const PlaneOutcome o = quad_targets(corners_at(s, pos_), mv, t);
      const UnwarpRemain why = duplicate[std::size_t(s)]       ? UnwarpRemain::duplicate
                               : o == PlaneOutcome::degenerate ? UnwarpRemain::degenerate
                               : o == PlaneOutcome::pinned     ? UnwarpRemain::pinned
                               : reverted                      ? UnwarpRemain::other_criterion
                                                               : stop_;
      r_.remaining.push_back({s, w, why});
      r_.pinned_count += why == UnwarpRemain::pinned;
      r_.no_progress_count += why == UnwarpRemain::no_progress;
      r_.iteration_limit_count += why == UnwarpRemain::iteration_limit;
      r_.degenerate_count += why == UnwarpRemain::degenerate;
      r_.other_criterion_count += why == UnwarpRemain::other_criterion;
    }
    r_.warped_after_count = int(r_.remaining.size());
    r_.max_surface_distance = surface_distance();
    progress_.check();
    r_.quality_before = build_quality_report(m_, compute_quality(m_, {.profile = profile_}));
    FeModel after = m_;
    after.apply_node_moves(r_.nodes, r_.positions);
    r_.quality_after = build_quality_report(after, compute_quality(after, {.profile = profile_}));
  }

  // Moved nodes against the shells around them as they were (both diagonal splits of a quad,
  // since a warped quad has no single surface).
  double surface_distance() const {
    if (r_.nodes.empty()) return 0;
    std::vector<std::uint8_t> moved(m_.node_count(), 0);
    for (auto v : r_.nodes) moved[v] = 1;
    const auto orig = m_.node_positions();
    const glm::dvec3 origin = orig[r_.nodes.front()];
    std::vector<glm::dvec3> rel(orig.size());
    for (std::size_t v = 0; v < orig.size(); ++v) rel[v] = finite(orig[v]) ? orig[v] - origin : glm::dvec3(0.0);
    std::vector<std::uint32_t> tris;
    for (std::size_t s = 0; s < m_.shell_count(); ++s) {
      std::array<std::int32_t, 4> c{};
      const int k = distinct_corners(m_, std::int32_t(s), c);
      bool near = false;
      for (int i = 0; i < k; ++i) near = near || moved[c[i]];
      if (!near || k < 3) continue;
      auto add = [&](int a, int b, int d) { tris.insert(tris.end(), {std::uint32_t(c[a]), std::uint32_t(c[b]), std::uint32_t(c[d])}); };
      add(0, 1, 2);
      if (k == 4) { add(0, 2, 3); add(0, 1, 3); add(1, 2, 3); }
    }
    const TriangleBvh bvh(rel, tris);
    double d = 0;
    for (std::size_t i = 0; i < r_.nodes.size(); ++i)
      if (const auto hit = bvh.closest_point(r_.positions[i] - origin)) d = std::max(d, hit->distance);
    return d;
  }

  const FeModel& m_;
  const UnwarpParams& p_;
  Progress& progress_;
  UnwarpResult r_;
  std::vector<glm::dvec3> pos_, best_;
  std::vector<std::uint8_t> movable_;
  std::vector<std::int32_t> quads_, duplicates_;
  std::vector<std::uint8_t> reverted_;
  const QualityProfile profile_ = QualityParams{}.profile;
  UnwarpRemain stop_ = UnwarpRemain::no_progress;
};

}  // namespace

UnwarpResult unwarp(const FeModel& model, const UnwarpParams& params, Progress& progress) {
  UnwarpResult r;
  r.status = capture_status([&] { r = Unwarper(model, params, progress).run(); });
  return r;
}

}  // namespace tessera::fe
