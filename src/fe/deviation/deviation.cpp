#include "tessera/fe/deviation/deviation.hpp"

#include <atomic>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "tessera/core/parallel.hpp"
#include "tessera/core/triangle_bvh.hpp"

namespace tessera::fe {

TriangleSurface shell_surface(const FeModel& model) {
  TriangleSurface s;
  s.positions.assign(model.node_positions().begin(), model.node_positions().end());
  s.used.assign(model.node_count(), 0);
  s.triangles.reserve(model.shell_count() * 6);
  for (std::size_t e = 0; e < model.shell_count(); ++e) {
    const auto c = model.shell_corners(e);
    const int n = model.shell_corner_count(e);
    const std::uint32_t v[4] = {std::uint32_t(c[0]), std::uint32_t(c[1]), std::uint32_t(c[2]), std::uint32_t(c[3])};
    s.triangles.insert(s.triangles.end(), {v[0], v[1], v[2]});
    if (n == 4) s.triangles.insert(s.triangles.end(), {v[0], v[2], v[3]});
    for (int i = 0; i < n; ++i) s.used[v[i]] = 1;
  }
  return s;
}

void sample_triangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, int k, std::vector<glm::dvec3>& out) {
  // The regular k-subdivision has k^2 sub-triangles: (i,j) upright ones with i+j <= k-1 and
  // inverted ones with i+j <= k-2; each contributes its centroid, so the points are uniform in area.
  const glm::dvec3 u = (b - a) / double(k), v = (c - a) / double(k);
  for (int i = 0; i < k; ++i)
    for (int j = 0; i + j < k; ++j) {
      out.push_back(a + (double(i) + 1.0 / 3.0) * u + (double(j) + 1.0 / 3.0) * v);
      if (i + j <= k - 2) out.push_back(a + (double(i) + 2.0 / 3.0) * u + (double(j) + 2.0 / 3.0) * v);
    }
}

namespace {

// Nearest distance to one surface: Embree finds the triangle (single precision), the distance is
// then measured in double on the original vertices so a mesh against itself gives exactly 0.
class SurfaceDistance {
 public:
  explicit SurfaceDistance(const TriangleSurface& s) : s_(s), bvh_(s.positions, s.triangles) {}
  /// `hint`: a point on the surface (the previous query's answer) or none; its distance bounds
  /// the search, which prunes most of the tree for coherent queries. Set to this answer.
  double operator()(const glm::dvec3& p, std::optional<glm::dvec3>& hint) const {
    std::optional<ClosestPoint> hit;
    if (hint) hit = bvh_.closest_point(p, glm::length(p - *hint) * (1 + 1e-5) + 1e-30);
    if (!hit) hit = bvh_.closest_point(p);
    if (!hit) return std::numeric_limits<double>::quiet_NaN();  // cannot happen with triangles present
    const std::uint32_t* t = &s_.triangles[std::size_t(hit->triangle) * 3];
    const glm::dvec3 q = closest_point_on_triangle(p, s_.positions[t[0]], s_.positions[t[1]], s_.positions[t[2]]);
    hint = q;
    return glm::length(p - q);
  }

 private:
  const TriangleSurface& s_;
  TriangleBvh bvh_;
};

// Partial sums per item, reduced in index order afterwards: the figures do not depend on how
// the items were split over threads.
struct Partial {
  double max = 0, sum = 0, sum_sq = 0;
  std::uint32_t count = 0;
  void add(double d) {
    max = std::max(max, d);
    sum += d;
    sum_sq += d * d;
    ++count;
  }
};

class Measure {
 public:
  Measure(Progress& progress, std::size_t total) : progress_(progress), total_(total) {}

  // f(i, hint) for i in [0, n) on every core, in fixed blocks of `block` items run in order with
  // one hint (so the hints, and the result, do not depend on the thread count); stops early (and
  // the caller checks) when cancelled.
  template <class F>
  void each(std::size_t n, F&& f) {
    constexpr std::size_t block = 256;
    const std::size_t blocks = (n + block - 1) / block;
    parallel_chunks(blocks, 4, [&](std::size_t b, std::size_t e) {
      for (std::size_t k = b; k < e; ++k) {
        if (progress_.cancelled()) return;
        const std::size_t end = std::min(n, (k + 1) * block);
        std::optional<glm::dvec3> hint;
        for (std::size_t j = k * block; j < end; ++j) f(j, hint);
        progress_.report(double(done_.fetch_add(end - k * block) + (end - k * block)) / double(std::max<std::size_t>(1, total_)));
      }
    });
    progress_.check();
  }

 private:
  Progress& progress_;
  std::size_t total_;
  std::atomic<std::size_t> done_{0};
};

DistanceStats reduce(std::span<const Partial> parts) {
  DistanceStats s;
  double sum = 0, sum_sq = 0;
  for (const Partial& p : parts) {
    s.point_count += p.count;
    s.max = std::max(s.max, p.max);
    sum += p.sum;
    sum_sq += p.sum_sq;
  }
  if (s.point_count) {
    s.mean = sum / double(s.point_count);
    s.rms = std::sqrt(sum_sq / double(s.point_count));
  }
  return s;
}

// Distances from the used nodes (and the samples of every triangle) of `from` to `to`; fills
// `node_out` (NaN for unused nodes) when given.
DistanceStats one_way(const TriangleSurface& from, const SurfaceDistance& to, const DeviationParams& params, Measure& m,
                      std::vector<double>* node_out) {
  const std::size_t n = from.positions.size(), tri = from.triangles.size() / 3;
  std::vector<double> nodes(n, std::numeric_limits<double>::quiet_NaN());
  m.each(n, [&](std::size_t i, std::optional<glm::dvec3>& hint) {
    if (from.used[i]) nodes[i] = to(from.positions[i], hint);
  });
  std::vector<Partial> parts(n + (params.sample_elements ? tri : 0));
  for (std::size_t i = 0; i < n; ++i)
    if (from.used[i]) parts[i].add(nodes[i]);
  if (params.sample_elements)
    m.each(tri, [&](std::size_t t, std::optional<glm::dvec3>& hint) {
      thread_local std::vector<glm::dvec3> pts;
      pts.clear();
      const std::uint32_t* v = &from.triangles[t * 3];
      sample_triangle(from.positions[v[0]], from.positions[v[1]], from.positions[v[2]], params.samples, pts);
      for (const auto& p : pts) parts[n + t].add(to(p, hint));
    });
  if (node_out) *node_out = std::move(nodes);
  return reduce(parts);
}

void check_surface(const TriangleSurface& s, const char* what) {
  if (s.triangles.empty()) throw Error(StatusCode::invalid_input, std::string("deviation: the ") + what + " has no shells");
  for (std::size_t i = 0; i < s.positions.size(); ++i) {
    const auto& p = s.positions[i];
    if (s.used[i] && !(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)))
      throw Error(StatusCode::invalid_input, std::string("deviation: the ") + what + " has a node with a non-finite coordinate (index " +
                                                 std::to_string(i) + ")");
  }
}

}  // namespace

struct DeviationSolver::Impl {
  TriangleSurface reference;
  SurfaceDistance to_reference;
  explicit Impl(TriangleSurface s) : reference(std::move(s)), to_reference((check_surface(reference, "reference"), reference)) {}
};

DeviationSolver::DeviationSolver(TriangleSurface reference) : impl_(std::make_unique<Impl>(std::move(reference))) {}
DeviationSolver::~DeviationSolver() = default;
const TriangleSurface& DeviationSolver::reference() const { return impl_->reference; }

DeviationResult DeviationSolver::measure(const TriangleSurface& current, const DeviationParams& params, Progress& progress) const {
  DeviationResult r;
  r.status = capture_status([&] {
    if (params.samples < 1) throw Error(StatusCode::invalid_input, "deviation: \"samples\" must be at least 1");
    if (params.lower && params.upper && *params.lower > *params.upper)
      throw Error(StatusCode::invalid_input, "deviation: \"lower\" is above \"upper\"");
    check_surface(current, "current mesh");
    const TriangleSurface& reference = impl_->reference;
    const std::size_t per_tri = params.sample_elements ? 1 : 0;
    Measure m(progress, current.positions.size() + current.triangles.size() / 3 * per_tri +
                            (params.backward ? reference.positions.size() + reference.triangles.size() / 3 * per_tri : 0));
    progress.set_stage("deviation: current -> reference");
    r.forward = one_way(current, impl_->to_reference, params, m, &r.node_distances);
    if (params.backward) {
      progress.set_stage("deviation: reference -> current");
      const SurfaceDistance to_current(current);
      r.backward = one_way(reference, to_current, params, m, nullptr);
    }

    double sum = 0, sum_sq = 0;
    for (double d : r.node_distances)
      if (!std::isnan(d)) {
        ++r.node_count;
        r.max = std::max(r.max, d);
        sum += d;
        sum_sq += d * d;
      }
    if (r.node_count) {
      r.mean = sum / double(r.node_count);
      r.rms = std::sqrt(sum_sq / double(r.node_count));
    }
    r.hausdorff_forward = r.forward.max;
    r.hausdorff_backward = r.backward.max;
    r.hausdorff = std::max(r.hausdorff_forward, r.hausdorff_backward);
    r.lower = params.lower.value_or(0.0);
    r.upper = params.upper.value_or(std::max(r.max, r.lower));
  });
  return r;
}

DeviationResult deviation(const TriangleSurface& current, const TriangleSurface& reference, const DeviationParams& params,
                          Progress& progress) {
  DeviationResult r;
  r.status = capture_status([&] {
    check_surface(current, "current mesh");  // named before the reference, as the caller reads them
    r = DeviationSolver(reference).measure(current, params, progress);
    return r.status;
  });
  return r;
}

DeviationResult deviation(const FeModel& current, const FeModel& reference, const DeviationParams& params, Progress& progress) {
  return deviation(shell_surface(current), shell_surface(reference), params, progress);
}

}  // namespace tessera::fe
