#include "dual_rim.hpp"

#include <cmath>
#include <map>
#include <numeric>
#include <unordered_map>

#include "tessera/fe/remesh/quad_adjust.hpp"

namespace tessera::fe {

namespace {

constexpr double kSnap = 0.5;         // voxels: a node nearer the rim than this (or beyond it) goes onto it
constexpr double kMerge = 0.3;        // voxels: nodes whose rim points are nearer than this become one
constexpr double kFlat = 160.0;       // deg: a rim node with a corner this flat in its only element leaves it
constexpr double kGap = 0.3;          // voxels: a rim edge farther than this from the rim between its nodes gets a node there
constexpr double kCornerReach = 0.5;  // voxels: a rim corner takes a boundary node this close (farther moves fold rim quads)
constexpr double kCornerTurn = 45.0;  // deg: a rim corner is one where the rim turns more over a voxel's length

glm::dvec3 newell(const std::vector<glm::dvec3>& at, const std::array<std::int32_t, 4>& f) {
  const int n = corner_count(f);
  glm::dvec3 s(0.0);
  for (int k = 0; k < n; ++k) s += glm::cross(at[std::size_t(f[std::size_t(k)])], at[std::size_t(f[std::size_t((k + 1) % n)])]);
  return s;
}

double angle_deg(const glm::dvec3& u, const glm::dvec3& w) {
  const double l = glm::length(u) * glm::length(w);
  return l > 0 ? std::acos(std::clamp(glm::dot(u, w) / l, -1.0, 1.0)) * 180 / 3.14159265358979 : 0.0;
}

// The part's boundary segments by the cells (of edge `size`) their bounding boxes touch.
class RimGrid {
 public:
  RimGrid(const DistanceVolume& vol, double size) : vol_(vol), size_(size) {
    for (std::uint32_t i = 0; i < vol.boundary_segments.size(); ++i) {
      const auto& sg = vol.boundary_segments[i];
      const glm::ivec3 lo = cell(glm::min(sg[0], sg[1])), hi = cell(glm::max(sg[0], sg[1]));
      for (int z = lo.z; z <= hi.z; ++z)
        for (int y = lo.y; y <= hi.y; ++y)
          for (int x = lo.x; x <= hi.x; ++x) grid_[cell_key({x, y, z})].push_back(i);
    }
  }

  // The distance to the nearest rim point within `size`, and the point; nullopt: no rim near.
  std::optional<double> nearest(const glm::dvec3& p, glm::dvec3& to, std::uint32_t* segment = nullptr) const {
    const glm::ivec3 c = cell(p);
    double best = size_;
    for (int z = -1; z <= 1; ++z)
      for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x) {
          const auto it = grid_.find(cell_key(c + glm::ivec3(x, y, z)));
          if (it == grid_.end()) continue;
          for (std::uint32_t i : it->second) {
            const glm::dvec3 q = closest_on_segment(p, vol_.boundary_segments[i][0], vol_.boundary_segments[i][1]);
            if (const double d = glm::length(q - p); d < best) {
              best = d, to = q;
              if (segment) *segment = i;
            }
          }
        }
    if (best >= size_) return std::nullopt;
    return best;
  }

  private:
  glm::ivec3 cell(const glm::dvec3& p) const { return glm::ivec3(glm::floor((p - vol_.origin()) / size_)); }
  const DistanceVolume& vol_;
  double size_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> grid_;
};

// How far a node lies in the voxels beyond the rim: the trilinear blend, over its cube, of 1 for
// a voxel beyond the rim and 0 for one before it (the volume's own boundary test, at the node).
double beyond_rim(const DistanceVolume& vol, const glm::ivec3& cube, const glm::dvec3& p) {
  const glm::dvec3 t = glm::clamp((p - vol.position(cube)) / vol.voxel_size(), 0.0, 1.0);
  double out = 0;
  for (int k = 0; k < 8; ++k) {
    const glm::ivec3 o{k & 1, (k >> 1) & 1, (k >> 2) & 1};
    if (!vol.beyond_rim(cube + o)) continue;
    out += (o.x ? t.x : 1 - t.x) * (o.y ? t.y : 1 - t.y) * (o.z ? t.z : 1 - t.z);
  }
  return out;
}

// The part's boundary as a graph of its segments' end points: how a rim turns over a voxel's
// length (a jagged rim turns at every other node, which at the voxel's scale is noise), and the
// stretch of rim between two points on it.
class RimGraph {
 public:
  explicit RimGraph(const DistanceVolume& vol) : vol_(vol) {
    for (std::uint32_t i = 0; i < vol.boundary_segments.size(); ++i)
      for (const glm::dvec3& p : vol.boundary_segments[i]) at_point_[key(p)].push_back(i);
  }

  // The segments ending at p (a segment end point), or nullptr.
  const std::vector<std::uint32_t>* at(const glm::dvec3& p) const {
    const auto it = at_point_.find(key(p));
    return it == at_point_.end() ? nullptr : &it->second;
  }

  // The segment continuing the rim from `seg` at its end point p; seg itself where the rim ends or branches.
  std::uint32_t next(std::uint32_t seg, const glm::dvec3& p) const {
    const auto* here = at(p);
    if (!here || here->size() != 2) return seg;
    return (*here)[0] == seg ? (*here)[1] : (*here)[0];
  }

  // The point `length` along the rim from `from` (an end point of seg) leaving by seg.
  glm::dvec3 walk(const glm::dvec3& from, std::uint32_t seg, double length) const {
    glm::dvec3 here = from;
    double left = length;
    for (int steps = 0; steps < 64; ++steps) {
      const auto& sg = vol_.boundary_segments[seg];
      const glm::dvec3 far = sg[0] == here ? sg[1] : sg[0];
      const double l = glm::length(far - here);
      if (l >= left) return here + (left / l) * (far - here);
      left -= l;
      const std::uint32_t on = next(seg, far);
      if (on == seg) return far;  // the rim ends (or branches): as far as it goes
      here = far, seg = on;
    }
    return here;
  }

  // The segment end points along the rim from a (on segment sa) to b (on sb), the shorter way
  // within max_length; empty when b's segment is not reached (or is sa).
  std::vector<glm::dvec3> between(const glm::dvec3& a, std::uint32_t sa, const glm::dvec3& b, std::uint32_t sb, double max_length) const {
    std::vector<glm::dvec3> best;
    double best_length = max_length;
    if (sa == sb) return best;
    for (int dir = 0; dir < 2; ++dir) {
      std::vector<glm::dvec3> path;
      std::uint32_t seg = sa;
      glm::dvec3 end = vol_.boundary_segments[sa][std::size_t(dir)];
      double length = glm::length(end - a);
      for (int steps = 0; steps < 64 && length < best_length; ++steps) {
        path.push_back(end);
        const std::uint32_t on = next(seg, end);
        if (on == seg) break;
        if (on == sb) {
          length += glm::length(b - end);
          if (length < best_length) best_length = length, best = path;
          break;
        }
        const auto& sg = vol_.boundary_segments[on];
        const glm::dvec3 far = sg[0] == end ? sg[1] : sg[0];
        length += glm::length(far - end);
        seg = on, end = far;
      }
    }
    return best;
  }

 private:
  static std::array<double, 3> key(const glm::dvec3& p) { return {p.x, p.y, p.z}; }
  const DistanceVolume& vol_;
  std::map<std::array<double, 3>, std::vector<std::uint32_t>> at_point_;
};

// Rim edges that cut across the part's boundary (a bulge of it, a tight turn): where the rim
// between the edge's two nodes runs farther than kGap voxels from the edge, a node at the
// farthest point and a triangle on the edge fill the gap; twice, for deep bulges.
void fill_rim_gaps(const DistanceVolume& vol, const RimGrid& rim, const RimGraph& graph, QuadMesh& mesh, DualMeshResult& out) {
  const double h = vol.voxel_size();
  for (int pass = 0; pass < 2; ++pass) {
    // Boundary edges as their face runs them (a -> b), with the face.
    std::map<std::pair<std::int32_t, std::int32_t>, int> uses;
    for (const auto& f : mesh.faces)
      for (int k = 0; k < corner_count(f); ++k) {
        const std::int32_t a = f[std::size_t(k)], b = f[std::size_t((k + 1) % corner_count(f))];
        ++uses[{std::min(a, b), std::max(a, b)}];
      }
    const std::size_t faces = mesh.faces.size();
    int added = 0;
    for (std::size_t fi = 0; fi < faces; ++fi) {
      const auto f = mesh.faces[fi];
      for (int k = 0; k < corner_count(f); ++k) {
        const std::int32_t a = f[std::size_t(k)], b = f[std::size_t((k + 1) % corner_count(f))];
        if (uses[{std::min(a, b), std::max(a, b)}] != 1) continue;
        const glm::dvec3 pa = mesh.nodes[std::size_t(a)], pb = mesh.nodes[std::size_t(b)];
        glm::dvec3 qa(0.0), qb(0.0);
        std::uint32_t sa = 0, sb = 0;
        const auto da = rim.nearest(pa, qa, &sa), db = rim.nearest(pb, qb, &sb);
        if (!da || !db || *da > 1e-6 * h || *db > 1e-6 * h) continue;  // not both on the rim
        const auto path = graph.between(qa, sa, qb, sb, 4.0 * glm::length(pb - pa) + 2 * h);
        double far = kGap * h;
        const glm::dvec3* at = nullptr;
        for (const glm::dvec3& p : path)
          if (const double d = glm::length(p - closest_on_segment(p, pa, pb)); d > far) far = d, at = &p;
        if (!at) continue;
        const std::array<std::int32_t, 4> t{b, a, std::int32_t(mesh.nodes.size()), -1};
        mesh.nodes.push_back(*at);
        if (glm::dot(newell(mesh.nodes, t), newell(mesh.nodes, f)) <= 0) {
          mesh.nodes.pop_back();
          continue;
        }
        mesh.faces.push_back(t);
        ++added;
        ++out.rim_gaps_filled;
      }
    }
    if (!added) break;
  }
}

// A rim node in two elements, at least one a triangle, where the rim runs on straight (its two
// rim neighbours over 160 degrees apart seen from it: the quad beside a flat corner split in two
// by the trim) leaves them: the two become one element without it, a triangle and a quad a quad,
// two triangles a triangle, where that element's angles lie within 30..150 degrees. The rim edge
// through it becomes one.
void merge_at_flat_rim_nodes(QuadMesh& mesh, const std::vector<char>& snap, DualMeshResult& out) {
  std::vector<std::vector<std::size_t>> faces_at(mesh.nodes.size());
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    for (int k = 0; k < corner_count(mesh.faces[f]); ++k) faces_at[std::size_t(mesh.faces[f][std::size_t(k)])].push_back(f);
  std::vector<char> gone(mesh.faces.size(), 0);
  // The face's corners as a cycle starting at m.
  const auto from = [&](std::size_t f, std::int32_t m) {
    const auto& g = mesh.faces[f];
    const int n = corner_count(g);
    std::vector<std::int32_t> c;
    int k = 0;
    while (g[std::size_t(k)] != m) ++k;
    for (int j = 0; j < n; ++j) c.push_back(g[std::size_t((k + j) % n)]);
    return c;
  };
  for (std::size_t m = 0; m < mesh.nodes.size(); ++m) {
    if (m >= snap.size() || !snap[m] || faces_at[m].size() != 2) continue;
    const std::size_t f0 = faces_at[m][0], f1 = faces_at[m][1];
    if (gone[f0] || gone[f1] || (corner_count(mesh.faces[f0]) == 4 && corner_count(mesh.faces[f1]) == 4)) continue;
    auto P = from(f0, std::int32_t(m)), Q = from(f1, std::int32_t(m));
    if (P[1] != Q.back()) std::swap(P, Q);  // P runs m -> d, Q ends d -> m
    if (P[1] != Q.back()) continue;          // not sharing an edge at m
    const std::int32_t a = P.back(), c = Q[1];
    const glm::dvec3 pm = mesh.nodes[m];
    if (angle_deg(mesh.nodes[std::size_t(a)] - pm, mesh.nodes[std::size_t(c)] - pm) < kFlat) continue;
    std::vector<std::int32_t> merged(Q.begin() + 1, Q.end());
    merged.insert(merged.end(), P.begin() + 2, P.end());
    if (merged.size() != 3 && merged.size() != 4) continue;
    std::array<std::int32_t, 4> g{-1, -1, -1, -1};
    for (std::size_t k = 0; k < merged.size(); ++k) g[k] = merged[k];
    if (glm::dot(newell(mesh.nodes, g), newell(mesh.nodes, mesh.faces[f0]) + newell(mesh.nodes, mesh.faces[f1])) <= 0) continue;
    // Only into an element of FE shape (its angles within 30..150 degrees), the relaxation does not open them.
    bool in_range = true;
    for (std::size_t k = 0; k < merged.size(); ++k) {
      const glm::dvec3 p = mesh.nodes[std::size_t(merged[k])];
      const double at = angle_deg(mesh.nodes[std::size_t(merged[(k + merged.size() - 1) % merged.size()])] - p,
                                  mesh.nodes[std::size_t(merged[(k + 1) % merged.size()])] - p);
      in_range = in_range && at >= 30 && at <= 150;
    }
    if (!in_range) continue;
    mesh.faces[f0] = g;
    gone[f1] = 1;
    for (std::int32_t v : merged) {  // f1's other nodes now see f0 in its place
      auto& at = faces_at[std::size_t(v)];
      at.erase(std::remove(at.begin(), at.end(), f1), at.end());
      if (std::find(at.begin(), at.end(), f0) == at.end()) at.push_back(f0);
    }
    faces_at[m].clear();
    ++out.rim_flat_corners;
  }
  std::size_t w = 0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    if (!gone[f]) mesh.faces[w++] = mesh.faces[f];
  mesh.faces.resize(w);
}

// Whether element f, its nodes moved onto the rim (`onto`), keeps an area of a quarter voxel
// and its middle lies before the rim: it then spans a strip from one rim to the other.
bool spans_a_strip(const DistanceVolume& vol, const std::array<std::int32_t, 4>& f, const std::vector<glm::dvec3>& onto) {
  const int n = corner_count(f);
  glm::dvec3 area(0.0), mid(0.0);
  for (int k = 0; k < n; ++k) {
    const glm::dvec3& a = onto[std::size_t(f[std::size_t(k)])];
    area += glm::cross(a, onto[std::size_t(f[std::size_t((k + 1) % n)])]);
    mid += a / double(n);
  }
  const double h = vol.voxel_size();
  if (0.5 * glm::length(area) < 0.25 * h * h) return false;
  const glm::ivec3 cube(glm::floor((mid - vol.origin()) / h));
  return beyond_rim(vol, cube, mid) < 0.5;
}

}  // namespace

void trim_to_rim(const DistanceVolume& vol, const std::vector<glm::ivec3>& cube_of_node, QuadMesh& mesh, DualMeshResult& out,
                 std::vector<char>& corner_used, bool keep_strips) {
  if (vol.boundary_segments.empty()) return;
  const double h = vol.voxel_size();
  // Beyond the rim the mesh reaches at most rim_extension (<= 4) voxels: every such node finds the rim.
  const RimGrid rim(vol, 6.0 * h);
  const std::size_t nodes = mesh.nodes.size();
  // Nodes beyond the rim or near it go onto it (snap); one beyond it with no rim near has nowhere
  // to go (its elements are dropped).
  std::vector<char> snap(nodes, 0), lost(nodes, 0);
  std::vector<glm::dvec3> onto(nodes);
  for (std::size_t n = 0; n < nodes; ++n) {
    const auto d = rim.nearest(mesh.nodes[n], onto[n]);
    const bool beyond = beyond_rim(vol, cube_of_node[n], mesh.nodes[n]) > 0.5 - 1e-6;  // a cube half beyond: its centre is on the edge
    snap[n] = beyond || (d && *d < kSnap * h);
    lost[n] = beyond && !d;
  }
  // Elements with a node left inside stay. With keep_strips, so does one with every node on the
  // rim where it spans a strip about a voxel wide from rim to rim: on the rim it keeps an area,
  // and its middle lies before the rim (W1000 part 1: a tab 1.6 voxels tall whose nodes snapped
  // onto a crease beside one rim and past the other).
  std::vector<std::array<std::int32_t, 4>> kept;
  for (const auto& f : mesh.faces) {
    bool inside = false, gone = false;
    for (int k = 0; k < corner_count(f); ++k) {
      inside |= !snap[std::size_t(f[std::size_t(k)])];
      gone |= lost[std::size_t(f[std::size_t(k)])] != 0;
    }
    if (keep_strips && !inside && !gone && spans_a_strip(vol, f, onto)) inside = true, ++out.strip_elements;
    if (inside && !gone) kept.push_back(f);
    else ++out.rim_skipped;
  }
  // Their rim nodes go onto the rim; those landing within kMerge of one already there are it.
  const std::vector<glm::dvec3> before = mesh.nodes;
  std::vector<std::int32_t> rep(nodes);
  std::iota(rep.begin(), rep.end(), 0);
  std::vector<char> used(nodes, 0);
  for (const auto& f : kept)
    for (int k = 0; k < corner_count(f); ++k) used[std::size_t(f[std::size_t(k)])] = 1;
  const double apart = kMerge * h;
  std::unordered_map<std::uint64_t, std::vector<std::int32_t>> placed;
  auto spot = [&](const glm::dvec3& p) { return glm::ivec3(glm::floor((p - vol.origin()) / apart)); };
  for (std::size_t n = 0; n < nodes; ++n) {
    if (!snap[n] || !used[n]) continue;
    const glm::ivec3 c = spot(onto[n]);
    std::int32_t same = -1;
    for (int z = -1; z <= 1 && same < 0; ++z)
      for (int y = -1; y <= 1 && same < 0; ++y)
        for (int x = -1; x <= 1 && same < 0; ++x)
          if (const auto it = placed.find(cell_key(c + glm::ivec3(x, y, z))); it != placed.end())
            for (std::int32_t v : it->second)
              if (glm::length(mesh.nodes[std::size_t(v)] - onto[n]) < apart) {
                same = v;
                break;
              }
    out.max_boundary_move = std::max(out.max_boundary_move, glm::length(onto[n] - mesh.nodes[n]));
    if (same >= 0) {
      rep[n] = same;
      continue;
    }
    mesh.nodes[n] = onto[n];
    placed[cell_key(c)].push_back(std::int32_t(n));
    ++out.boundary_nodes;
  }
  // Elements again: merged nodes once, fewer than three corners dropped.
  mesh.faces.clear();
  for (auto f : kept) {
    std::array<std::int32_t, 4> g{-1, -1, -1, -1};
    int m = 0;
    for (int k = 0; k < corner_count(f); ++k) {
      const std::int32_t v = rep[std::size_t(f[std::size_t(k)])];
      if (std::find(g.begin(), g.begin() + m, v) == g.begin() + m) g[std::size_t(m++)] = v;
    }
    if (m < 3) {
      ++out.rim_skipped;
      continue;
    }
    mesh.faces.push_back(g);
  }
  // A rim node in one element only, where its corner is flat (the quad's outer corner where the
  // rim runs across the grid: three of its nodes on the rim), leaves it: the quad becomes a
  // triangle rather than keep a corner near 180 degrees no relaxation can open.
  std::vector<int> uses(mesh.nodes.size(), 0);
  for (const auto& f : mesh.faces)
    for (int k = 0; k < corner_count(f); ++k) ++uses[std::size_t(f[std::size_t(k)])];
  for (auto& f : mesh.faces) {
    if (f[3] < 0) continue;
    for (int k = 0; k < 4; ++k) {
      const auto v = std::size_t(f[std::size_t(k)]);
      if (!snap[v] || uses[v] != 1) continue;
      const glm::dvec3 p = mesh.nodes[v];
      if (angle_deg(mesh.nodes[std::size_t(f[std::size_t((k + 3) % 4)])] - p, mesh.nodes[std::size_t(f[std::size_t((k + 1) % 4)])] - p) < kFlat)
        continue;
      std::array<std::int32_t, 4> t{-1, -1, -1, -1};
      for (int j = 1; j < 4; ++j) t[std::size_t(j - 1)] = f[std::size_t((k + j) % 4)];
      f = t;
      uses[v] = 0;
      ++out.rim_flat_corners;
      break;
    }
  }
  merge_at_flat_rim_nodes(mesh, snap, out);
  // Folds: an element the snap turned over (its rim nodes' order reversed along a tight rim).
  for (const auto& f : mesh.faces)
    if (glm::dot(newell(mesh.nodes, f), newell(before, f)) <= 0) ++out.rim_folds;
  drop_unused_nodes(mesh);
  // Rim corners of the part (feature corners on its boundary) take the nearest boundary node.
  std::vector<char> now_rim(mesh.nodes.size(), 0);
  for (const auto& e : boundary_edges(mesh)) now_rim[std::size_t(e[0])] = now_rim[std::size_t(e[1])] = 1;
  const RimGraph graph(vol);
  for (std::size_t ci = 0; ci < vol.feature_corners.size(); ++ci) {
    if (corner_used[ci]) continue;
    const glm::dvec3& corner = vol.feature_corners[ci];
    const auto* at = graph.at(corner);
    if (!at || at->size() != 2) continue;  // an inner corner: the cubes' business
    // A node on it already (a feature line's node at the line's end on the rim) is its node.
    if (std::any_of(mesh.nodes.begin(), mesh.nodes.end(), [&](const glm::dvec3& p) { return glm::length(p - corner) < 1e-9 * h; })) {
      corner_used[ci] = 1;
      continue;
    }
    const glm::dvec3 p1 = graph.walk(corner, (*at)[0], h), p2 = graph.walk(corner, (*at)[1], h);
    const glm::dvec3 u = corner - p1, w = p2 - corner;
    if (glm::dot(u, w) > std::cos(kCornerTurn * 3.14159265358979 / 180) * glm::length(u) * glm::length(w)) continue;
    double best = kCornerReach * h;
    std::int32_t arg = -1;
    for (std::size_t v = 0; v < mesh.nodes.size(); ++v)
      if (now_rim[v])
        if (const double e = glm::length(mesh.nodes[v] - corner); e < best) best = e, arg = std::int32_t(v);
    if (arg < 0) continue;
    now_rim[std::size_t(arg)] = 0;
    corner_used[ci] = 1;
    mesh.nodes[std::size_t(arg)] = corner;
    ++out.corner_nodes;
  }
  fill_rim_gaps(vol, rim, graph, mesh, out);
}

}  // namespace tessera::fe
