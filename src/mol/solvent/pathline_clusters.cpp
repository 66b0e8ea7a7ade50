// Pathline clustering (thesis §3.6.2, Figs. 3.30–3.32): slow runs -> cluster bases -> merged
// clusters, helper clusters at path ends, directed weighted edges, Bézier curves pushed apart.
// Every step is deterministic: clusters and edges come out in the order of the input.
#include "tessera/mol/solvent/pathline_clusters.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <string>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "tessera/mol/solvent/pathline_smoothing.hpp"
#include "spatial_grid.hpp"

namespace tessera::mol {

namespace {

using detail::SphereGrid;
using detail::UnionFind;
using detail::single_linkage;

/// The radius that covers ⌈coverage · n⌉ of `points` around `centre`.
double covering_radius(const glm::dvec3& centre, std::span<const glm::dvec3> points, double coverage) {
  if (points.empty()) return 0.0;
  std::vector<double> d(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) d[i] = glm::length(points[i] - centre);
  // The 1e-9 keeps 0.9 · 10 at 9, not at 10 through rounding of 0.9.
  const double want = std::ceil(coverage * double(points.size()) - 1e-9);
  const std::size_t k = std::clamp<std::size_t>(std::size_t(want), 1, points.size());
  std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(k - 1), d.end());
  return d[k - 1];
}

glm::dvec3 mean_of(std::span<const glm::dvec3> points) {
  glm::dvec3 s(0.0);
  for (const auto& p : points) s += p;
  return points.empty() ? s : s / double(points.size());
}

struct VertexRef {
  std::uint32_t path = 0, vertex = 0;
};

struct Sphere {
  glm::dvec3 centre{0.0};
  double radius = 0.0;
};

class Clusterer {
 public:
  Clusterer(std::span<const PathlineInput> paths, double dt_ps, const PathlineClusterParams& params, Progress& progress)
      : in_(paths), dt_(dt_ps), p_(params), progress_(progress) {}

  PathlineClusterResult run() {
    validate();
    progress_.set_stage("smoothing pathlines");
    smooth_and_speed();
    progress_.check();
    progress_.set_stage("clustering slow regions");
    slow_clusters();
    progress_.check();
    helper_clusters();
    assign_vertices();
    progress_.check();
    progress_.set_stage("building edges");
    build_edges();
    progress_.check();
    fit_curves();
    separate_curves();
    progress_.report(1.0);
    return std::move(out_);
  }

 private:
  void validate() const {
    if (!(dt_ > 0.0) || !std::isfinite(dt_))
      throw Error(StatusCode::invalid_input, "pathline clustering: the frame spacing must be a positive time in ps, got " + std::to_string(dt_));
    if (!(p_.coverage > 0.0 && p_.coverage <= 1.0))
      throw Error(StatusCode::invalid_input, "pathline clustering: coverage must be in (0, 1], got " + std::to_string(p_.coverage));
    if (!(p_.slow_speed >= 0.0) || !std::isfinite(p_.slow_speed))
      throw Error(StatusCode::invalid_input, "pathline clustering: slow_speed must be a finite speed ≥ 0 Å/ps");
    if (!(p_.helper_merge_distance >= 0.0) || !std::isfinite(p_.helper_merge_distance))
      throw Error(StatusCode::invalid_input, "pathline clustering: helper_merge_distance must be a finite distance ≥ 0 Å");
    if (!(p_.separation >= 0.0) || !std::isfinite(p_.separation))
      throw Error(StatusCode::invalid_input, "pathline clustering: separation must be a finite distance ≥ 0 Å");
    if (p_.smooth_half_width < 0)
      throw Error(StatusCode::invalid_input, "pathline clustering: smooth_half_width must be ≥ 0 points");
    for (std::size_t i = 0; i < in_.size(); ++i) {
      if (in_[i].positions.empty())
        throw Error(StatusCode::invalid_input, "pathline clustering: path " + std::to_string(i) + " has no positions");
      for (std::size_t v = 0; v < in_[i].positions.size(); ++v) {
        const glm::vec3& q = in_[i].positions[v];
        if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
          throw Error(StatusCode::invalid_input, "pathline clustering: path " + std::to_string(i) + " vertex " + std::to_string(v) +
                                                     " is not a finite position (NaN or inf)");
      }
    }
  }

  void smooth_and_speed() {
    const std::size_t n = in_.size();
    pts_.resize(n);
    speed_.resize(n);
    out_.smoothed.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<glm::dvec3> raw(in_[i].positions.begin(), in_[i].positions.end());
      pts_[i] = smooth_pathline(raw, p_.smooth_half_width);
      const auto& q = pts_[i];
      out_.smoothed[i].assign(q.begin(), q.end());
      auto& s = speed_[i];
      s.assign(q.size(), std::numeric_limits<double>::infinity());  // one vertex: no speed, never "slow"
      if (q.size() >= 2) {
        s.front() = glm::length(q[1] - q[0]) / dt_;
        s.back() = glm::length(q[q.size() - 1] - q[q.size() - 2]) / dt_;
        for (std::size_t v = 1; v + 1 < q.size(); ++v) s[v] = glm::length(q[v + 1] - q[v - 1]) / (2.0 * dt_);
      }
      if (i % 64 == 0) progress_.report(0.1 * double(i) / double(n));
    }
  }

  // A base per slow run; overlapping bases are merged (union-find) until no two clusters
  // overlap, each merged cluster re-fitted to the vertices of all its runs.
  void slow_clusters() {
    std::vector<std::vector<VertexRef>> members;  // per base
    for (std::uint32_t i = 0; i < pts_.size(); ++i) {
      const auto& s = speed_[i];
      for (std::size_t v = 0; v < s.size();) {
        if (!(s[v] < p_.slow_speed)) {
          ++v;
          continue;
        }
        std::size_t e = v;
        while (e < s.size() && s[e] < p_.slow_speed) ++e;
        out_.slow_vertices += e - v;
        if (e - v >= p_.min_run) {
          std::vector<VertexRef> run;
          for (std::size_t k = v; k < e; ++k) run.push_back({i, std::uint32_t(k)});
          members.push_back(std::move(run));
        }
        v = e;
      }
    }
    std::vector<Sphere> spheres(members.size());
    for (std::size_t b = 0; b < members.size(); ++b) spheres[b] = fit(members[b]);
    // Merging grows spheres, which may then overlap others: repeat until none overlap.
    for (;;) {
      progress_.check();
      UnionFind uf(spheres.size());
      bool merged = false;
      for (auto [a, b] : overlapping_pairs(spheres)) merged |= uf.unite(a, b);
      if (!merged) break;
      std::vector<std::vector<VertexRef>> next;
      std::vector<std::int64_t> slot(spheres.size(), -1);
      for (std::size_t b = 0; b < spheres.size(); ++b) {
        const std::size_t r = uf.find(b);
        if (slot[r] < 0) {
          slot[r] = std::int64_t(next.size());
          next.emplace_back();
        }
        auto& dst = next[std::size_t(slot[r])];
        dst.insert(dst.end(), members[b].begin(), members[b].end());
      }
      members = std::move(next);
      spheres.resize(members.size());
      for (std::size_t b = 0; b < members.size(); ++b) spheres[b] = fit(members[b]);
    }
    for (const Sphere& s : spheres) out_.clusters.push_back({.centre = s.centre, .radius = s.radius});
    slow_count_ = out_.clusters.size();
  }

  Sphere fit(const std::vector<VertexRef>& refs) const {
    std::vector<glm::dvec3> q;
    q.reserve(refs.size());
    for (const VertexRef& r : refs) q.push_back(pts_[r.path][r.vertex]);
    Sphere s;
    s.centre = mean_of(q);
    s.radius = covering_radius(s.centre, q, p_.coverage);
    return s;
  }

  /// Pairs (a < b) of touching spheres, by a sweep along x: no all-pairs test.
  static std::vector<std::pair<std::size_t, std::size_t>> overlapping_pairs(const std::vector<Sphere>& s) {
    std::vector<std::size_t> order(s.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      const double la = s[a].centre.x - s[a].radius, lb = s[b].centre.x - s[b].radius;
      return la != lb ? la < lb : a < b;
    });
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    for (std::size_t i = 0; i < order.size(); ++i) {
      const Sphere& a = s[order[i]];
      const double hi = a.centre.x + a.radius;
      for (std::size_t j = i + 1; j < order.size(); ++j) {
        const Sphere& b = s[order[j]];
        if (b.centre.x - b.radius > hi) break;
        if (glm::length(a.centre - b.centre) <= a.radius + b.radius)
          pairs.emplace_back(std::min(order[i], order[j]), std::max(order[i], order[j]));
      }
    }
    return pairs;
  }

  /// The slow cluster containing `q` (the nearest centre if several), or -1.
  std::int32_t slow_cluster_at(const glm::dvec3& q) const {
    std::int32_t best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    slow_grid_.visit(q, [&](std::uint32_t c) {
      const double d = glm::length(q - out_.clusters[c].centre);
      if (d <= out_.clusters[c].radius && d < best_d) {
        best_d = d;
        best = std::int32_t(c);
      }
    });
    return best;
  }

  // Path ends outside every slow cluster get a helper; ends closer than helper_merge_distance
  // share one (single linkage over a grid of that cell size).
  void helper_clusters() {
    slow_grid_ = SphereGrid(out_.clusters, 0, slow_count_);
    std::vector<glm::dvec3> ends;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> where;  // (path, vertex)
    for (std::uint32_t i = 0; i < pts_.size(); ++i) {
      const auto& q = pts_[i];
      const std::uint32_t last = std::uint32_t(q.size() - 1);
      const std::uint32_t path_ends[2] = {0, last};
      for (int e = 0; e < (last == 0 ? 1 : 2); ++e) {  // a one-vertex path has one end
        const std::uint32_t v = path_ends[e];
        if (slow_cluster_at(q[v]) >= 0) continue;
        ends.push_back(q[v]);
        where.emplace_back(i, v);
      }
    }
    const std::vector<std::uint32_t> group = single_linkage(ends, p_.helper_merge_distance);
    std::uint32_t groups = 0;
    for (std::uint32_t g : group) groups = std::max(groups, g + 1);
    std::vector<std::vector<glm::dvec3>> members(groups);
    for (std::size_t e = 0; e < ends.size(); ++e) members[group[e]].push_back(ends[e]);
    for (const auto& m : members) {
      const glm::dvec3 c = mean_of(m);
      // Single linkage chains ends far apart; capped at the merge distance, a helper's sphere
      // stays a path end and does not swallow the inner vertices of paths passing by.
      const double r = std::min(covering_radius(c, m, p_.coverage), p_.helper_merge_distance);
      out_.clusters.push_back({.centre = c, .radius = r, .helper = true});
    }
    forced_.assign(pts_.size(), {-1, -1});
    for (std::size_t e = 0; e < ends.size(); ++e) {
      const auto [path, v] = where[e];
      const std::int32_t c = std::int32_t(slow_count_ + group[e]);
      (v == 0 ? forced_[path].first : forced_[path].second) = c;
    }
  }

  void assign_vertices() {
    const SphereGrid helper_grid(out_.clusters, slow_count_, out_.clusters.size());
    out_.vertex_cluster.resize(pts_.size());
    std::vector<std::size_t> seen(out_.clusters.size(), std::numeric_limits<std::size_t>::max());
    for (std::size_t i = 0; i < pts_.size(); ++i) {
      const auto& q = pts_[i];
      auto& vc = out_.vertex_cluster[i];
      vc.assign(q.size(), -1);
      for (std::size_t v = 0; v < q.size(); ++v) {
        std::int32_t c = slow_cluster_at(q[v]);
        if (c < 0 && v == 0) c = forced_[i].first;
        if (c < 0 && v + 1 == q.size()) c = forced_[i].second;
        if (c < 0) {
          double best_d = std::numeric_limits<double>::infinity();
          helper_grid.visit(q[v], [&](std::uint32_t h) {
            const double d = glm::length(q[v] - out_.clusters[h].centre);
            if (d <= out_.clusters[h].radius && d < best_d) {
              best_d = d;
              c = std::int32_t(h);
            }
          });
        }
        vc[v] = c;
        if (c >= 0) {
          auto& cl = out_.clusters[std::size_t(c)];
          ++cl.vertex_count;
          if (seen[std::size_t(c)] != i) {
            seen[std::size_t(c)] = i;
            ++cl.path_count;
          }
        }
      }
      if (i % 64 == 0) progress_.report(0.1 + 0.5 * double(i) / double(pts_.size()));
    }
  }

  // Walk each path in time order: from the last vertex in one cluster to the first vertex in
  // the next distinct cluster is one segment of the edge between them.
  void build_edges() {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> index;
    for (std::uint32_t i = 0; i < pts_.size(); ++i) {
      const auto& vc = out_.vertex_cluster[i];
      std::int32_t cur = -1;
      std::uint32_t last_in_cur = 0;
      for (std::uint32_t v = 0; v < vc.size(); ++v) {
        const std::int32_t c = vc[v];
        if (c < 0) continue;
        if (cur >= 0 && c != cur) {
          const auto key = std::make_pair(std::uint32_t(cur), std::uint32_t(c));
          auto [it, fresh] = index.try_emplace(key, groups_.size());
          if (fresh) groups_.push_back({key.first, key.second, {}});
          groups_[it->second].segments.push_back({i, last_in_cur, v});
          ++out_.segment_count;
        }
        cur = c;
        last_in_cur = v;
      }
    }
    // Edges in (from, to) order: independent of which path happened to come first.
    std::vector<EdgeGroup> sorted;
    for (const auto& [key, g] : index) sorted.push_back(std::move(groups_[g]));
    groups_.clear();
    for (auto& g : sorted) {
      if (p_.drop_single_edges && g.segments.size() == 1) {
        ++out_.dropped_edges;
        continue;
      }
      groups_.push_back(std::move(g));
    }
  }

  void fit_curves() {
    out_.edges.reserve(groups_.size());
    for (const EdgeGroup& g : groups_) {
      PathEdge e;
      e.from = g.from;
      e.to = g.to;
      e.weight = g.segments.size();
      std::vector<std::span<const glm::dvec3>> segs;
      for (const Segment& s : g.segments)
        segs.emplace_back(pts_[s.path].data() + s.first, std::size_t(s.last - s.first + 1));
      e.bezier = fit_bezier(out_.clusters[g.from].centre, out_.clusters[g.to].centre, segs);
      out_.edges.push_back(e);
    }
  }

  // Thesis Fig. 3.32: each inner control point moves away from the inner-control-point segments
  // of the other curves, along the normalised distance vector, more for nearer and heavier
  // curves. All moves are computed from the fitted points first (order does not matter).
  void separate_curves() {
    if (p_.separation <= 0.0 || out_.edges.size() < 2) return;
    std::size_t w_max = 1;
    for (const PathEdge& e : out_.edges) w_max = std::max(w_max, e.weight);
    const double s = p_.separation;
    std::vector<std::array<glm::dvec3, 2>> moved(out_.edges.size());
    for (std::size_t a = 0; a < out_.edges.size(); ++a) {
      const PathEdge& ea = out_.edges[a];
      for (int k = 0; k < 2; ++k) {
        const glm::dvec3 c = ea.bezier[std::size_t(1 + k)];
        glm::dvec3 push(0.0);
        for (std::size_t b = 0; b < out_.edges.size(); ++b) {
          if (b == a) continue;
          const PathEdge& eb = out_.edges[b];
          glm::dvec3 d = c - closest_on_segment(c, eb.bezier[1], eb.bezier[2]);
          const double len = glm::length(d);
          const double scale = s * (double(eb.weight) / double(w_max)) / (1.0 + (len / s) * (len / s));
          if (scale < 1e-6 * s) continue;
          d = len > 1e-9 * s ? d / len : fallback_direction(ea, eb);
          push += scale * d;
        }
        moved[a][std::size_t(k)] = c + push;
      }
      if (a % 64 == 0) progress_.check();
    }
    for (std::size_t a = 0; a < out_.edges.size(); ++a) {
      out_.edges[a].bezier[1] = moved[a][0];
      out_.edges[a].bezier[2] = moved[a][1];
    }
  }

  static glm::dvec3 closest_on_segment(const glm::dvec3& c, const glm::dvec3& p, const glm::dvec3& q) {
    const glm::dvec3 d = q - p;
    const double l2 = glm::dot(d, d);
    const double t = l2 > 0.0 ? std::clamp(glm::dot(c - p, d) / l2, 0.0, 1.0) : 0.0;
    return p + t * d;
  }

  /// Curves that coincide (A→B and B→A through the same vertices) have no distance vector: push
  /// perpendicular to the chord, to opposite sides for opposite chords.
  static glm::dvec3 fallback_direction(const PathEdge& a, const PathEdge& b) {
    glm::dvec3 chord = a.bezier[3] - a.bezier[0];
    if (glm::length(chord) < 1e-12) chord = a.bezier[2] - a.bezier[1];
    if (glm::length(chord) < 1e-12) return {0.0, 0.0, a.from < b.from ? 1.0 : -1.0};
    const glm::dvec3 ac = glm::abs(chord);
    const glm::dvec3 axis = ac.x <= ac.y && ac.x <= ac.z ? glm::dvec3(1, 0, 0) : ac.y <= ac.z ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1);
    glm::dvec3 n = glm::cross(chord, axis);
    return n / glm::length(n);
  }

  struct Segment {
    std::uint32_t path = 0, first = 0, last = 0;  // vertices first..last of the smoothed path
  };
  struct EdgeGroup {
    std::uint32_t from = 0, to = 0;
    std::vector<Segment> segments;
  };

  std::span<const PathlineInput> in_;
  double dt_;
  const PathlineClusterParams& p_;
  Progress& progress_;
  std::vector<std::vector<glm::dvec3>> pts_;  // smoothed
  std::vector<std::vector<double>> speed_;    // Å/ps per vertex
  std::size_t slow_count_ = 0;
  SphereGrid slow_grid_;
  std::vector<std::pair<std::int32_t, std::int32_t>> forced_;  // per path: helper of its first / last vertex
  std::vector<EdgeGroup> groups_;
  PathlineClusterResult out_;
};

}  // namespace

glm::dvec3 bezier_point(const std::array<glm::dvec3, 4>& b, double t) {
  const double u = 1.0 - t;
  return u * u * u * b[0] + 3.0 * t * u * u * b[1] + 3.0 * t * t * u * b[2] + t * t * t * b[3];
}

PathlineClusterResult cluster_pathlines(std::span<const PathlineInput> paths, double dt_ps, const PathlineClusterParams& params,
                                        Progress& progress) {
  PathlineClusterResult result;
  result.status = capture_status([&] { result = Clusterer(paths, dt_ps, params, progress).run(); });
  if (!result.status.ok()) {
    Status s = std::move(result.status);
    result = {};
    result.status = std::move(s);
  }
  return result;
}

}  // namespace tessera::mol
