// The advancing front's checks: validation of a step before it is committed (thesis "Vertex and
// Triangle Validation") and the merging of nodes too close to make a valid edge.
#include <algorithm>
#include <iterator>
#include <string>

#include "front.hpp"
#include "front_geometry.hpp"
#include "tessera/fe/holes/patch_check.hpp"

namespace tessera::fe::front {

namespace {

constexpr double kMinAngle = 12.0;  // deg: strict steps make no triangle with a smaller angle
constexpr double kTooClose = 0.35;  // x edge length: a new node nearer a front edge than this is refused

}  // namespace

bool Front::crosses_model(const std::array<glm::dvec3, 3>& t, const std::array<std::int64_t, 3>& ia) const {
  const glm::dvec3 g = (t[0] + t[1] + t[2]) / 3.0;
  const double r = std::max({glm::length(t[0] - g), glm::length(t[1] - g), glm::length(t[2] - g)});
  s_.bvh->triangles_near(g, r * (1 + 1e-5), near_);
  for (std::uint32_t m : near_) {
    const std::uint32_t* s = &s_.surface.triangles[std::size_t(m) * 3];
    const std::array<glm::dvec3, 3> b{s_.surface.positions[s[0]], s_.surface.positions[s[1]], s_.surface.positions[s[2]]};
    if (triangles_intersect(t, ia, b, {std::int64_t(s[0]), std::int64_t(s[1]), std::int64_t(s[2])})) return true;
  }
  return false;
}

// Thesis "Vertex and Triangle Validation": a step is refused when a triangle is degenerate or
// folds back against the front, a new edge passes through a fence of a front edge it does not
// touch (or a front edge through a new triangle), a new node comes too close to the front, or a
// triangle crosses the patch or the model.
bool Front::valid(const Cycle& c, const std::vector<Tri>& tris, const std::vector<std::array<int, 2>>& new_edges, bool strict,
                  const glm::dvec3* new_point) const {
  const std::size_t n = c.size();
  auto& pos = pos_;
  auto& touched = touched_;
  pos.resize(tris.size());
  touched.clear();
  for (std::size_t i = 0; i < tris.size(); ++i) {
    const Tri& t = tris[i];
    for (int k = 0; k < 3; ++k) pos[i][k] = t[k] >= 0 ? P(t[k]) : *new_point, touched.push_back(t[k]);
    const glm::dvec3 tn = glm::cross(pos[i][1] - pos[i][0], pos[i][2] - pos[i][0]);
    if (!(glm::length(tn) > 0)) return refuse(0);
    // The front edge the triangle rests on sets the side it must face.
    glm::dvec3 ref(0.0);
    for (int k = 0; k < 3; ++k)
      if (auto it = normal_.find(dkey(t[k], t[(k + 1) % 3])); it != normal_.end()) ref += it->second;
    if (glm::length(ref) > 0 && glm::dot(unit(tn), unit(ref)) < (strict ? 0.2 : -0.3)) return refuse(1);
    if (strict && min_angle_deg(pos[i][0], pos[i][1], pos[i][2]) < kMinAngle) return refuse(2);
  }
  auto is_touched = [&](int v) { return std::find(touched.begin(), touched.end(), v) != touched.end(); };
  // The step's bounding sphere: front edges farther away than their half length plus a fence
  // cannot meet it (nor come too close to its new node).
  glm::dvec3 centre(0.0);
  for (const auto& t : pos) centre += t[0] + t[1] + t[2];
  centre /= double(3 * pos.size());
  double radius = 0;
  for (const auto& t : pos)
    for (const auto& q : t) radius = std::max(radius, glm::length(q - centre));
  for (std::size_t e = 0; e < n; ++e) {
    const int a = c[e], b = c[(e + 1) % n];
    if (is_touched(a) || is_touched(b)) continue;
    const double reach = 0.5 * glm::length(P(b) - P(a)) + std::max(fence_, kTooClose * verts_[std::size_t(a)].len) + radius;
    if (glm::length(0.5 * (P(a) + P(b)) - centre) > reach) continue;
    const glm::dvec3 h = fence_ * edge_normal(a, b);
    const std::array<glm::dvec3, 3> f0{P(a) - h, P(b) - h, P(b) + h}, f1{P(a) - h, P(b) + h, P(a) + h};
    for (const auto& ne : new_edges) {
      const glm::dvec3 x = ne[0] >= 0 ? P(ne[0]) : *new_point, y = ne[1] >= 0 ? P(ne[1]) : *new_point;
      if (segment_crosses_triangle(x, y, f0) || segment_crosses_triangle(x, y, f1)) return refuse(3);
    }
    for (const auto& t : pos)
      if (segment_crosses_triangle(P(a), P(b), t)) return refuse(4);
    if (new_point && segment_distance(*new_point, P(a), P(b)) < kTooClose * verts_[std::size_t(a)].len) return refuse(5);
  }
  for (std::size_t i = 0; i < tris.size(); ++i) {
    const Tri& t = tris[i];
    const std::array<std::int64_t, 3> ia{t[0] >= 0 ? id_of(t[0]) : -1, t[1] >= 0 ? id_of(t[1]) : -1, t[2] >= 0 ? id_of(t[2]) : -1};
    const glm::dvec3 g = (pos[i][0] + pos[i][1] + pos[i][2]) / 3.0;
    const double r = std::max({glm::length(pos[i][0] - g), glm::length(pos[i][1] - g), glm::length(pos[i][2] - g)});
    // Committed triangles near it: the grid cells within its radius plus the largest triangle's.
    const double reach = r + max_tri_radius_;
    const glm::ivec3 lo(glm::floor((g - reach) / cell_)), hi(glm::floor((g + reach) / cell_));
    for (int z = lo.z; z <= hi.z; ++z)
      for (int y = lo.y; y <= hi.y; ++y)
        for (int x = lo.x; x <= hi.x; ++x) {
          auto it = grid_.find(cell_key((glm::dvec3(x, y, z) + 0.5) * cell_));
          if (it == grid_.end()) continue;
          for (int ti : it->second) {
            const Tri& u = tris_[std::size_t(ti)];
            if (u[0] < 0) continue;
            const std::array<glm::dvec3, 3> q{P(u[0]), P(u[1]), P(u[2])};
            const glm::dvec3 gu = (q[0] + q[1] + q[2]) / 3.0;
            if (glm::length(gu - g) > r + std::max({glm::length(q[0] - gu), glm::length(q[1] - gu), glm::length(q[2] - gu)})) continue;
            if (triangles_intersect(pos[i], ia, q, {id_of(u[0]), id_of(u[1]), id_of(u[2])})) return refuse(6);
          }
        }
    if (crosses_model(pos[i], ia)) return refuse(7);
  }
  // No edge twice: a new edge the patch or the model already has would be used three times.
  for (const auto& ne : new_edges)
    if (ne[0] >= 0 && ne[1] >= 0) {
      if (edges_.count(ukey(ne[0], ne[1]))) return refuse(8);
      const std::int32_t ma = verts_[std::size_t(ne[0])].node, mb = verts_[std::size_t(ne[1])].node;
      if (ma >= 0 && mb >= 0 && !s_.shells_with_edge(m_, ma, mb).empty()) return refuse(9);
    }
  return true;
}

std::string Front::refusals() const {
  static constexpr const char* names[kReasons] = {"degenerate",           "facing back",      "angle under 12 deg", "through a fence",
                                                   "front through it",     "too near the front", "crossing the patch", "crossing the model",
                                                   "edge already in the patch", "edge already in the model"};
  std::string out;
  for (int i = 0; i < kReasons; ++i)
    if (refused_[std::size_t(i)]) out += (out.empty() ? "" : ", ") + std::string(names[i]) + " " + std::to_string(refused_[std::size_t(i)]);
  return out;
}

// Thesis "nodes that are not distant enough from each other to make a valid edge are merged":
// the shortest front edge with a new node, when shorter than merge_distance x its target length,
// collapses (the triangle behind it goes); refused where it would fold a triangle or join two
// nodes that share more than that triangle.
bool Front::merge_short_edge() {
  std::size_t best_c = 0, best_k = 0;
  double best = 1.0;
  for (std::size_t ci = 0; ci < cycles_.size(); ++ci) {
    const Cycle& c = cycles_[ci];
    for (std::size_t k = 0; k < c.size(); ++k) {
      const Vertex &x = verts_[std::size_t(c[k])], &y = verts_[std::size_t(c[next_of(c, k)])];
      if (x.fixed && y.fixed) continue;
      const double r = glm::length(y.p - x.p) / (p_.merge_distance * std::min(x.len, y.len));
      if (r < best) best = r, best_c = ci, best_k = k;
    }
  }
  return best < 1.0 && merge(best_c, best_k);
}

bool Front::merge(std::size_t ci, std::size_t pos) {
  Cycle& c = cycles_[ci];
  if (c.size() <= 3) return false;
  const int x = c[pos], y = c[next_of(c, pos)];
  const bool keep_x = !verts_[std::size_t(y)].fixed;
  const int keep = keep_x ? x : y, gone = keep_x ? y : x;
  const glm::dvec3 to = verts_[std::size_t(x)].fixed || verts_[std::size_t(y)].fixed ? P(keep) : 0.5 * (P(x) + P(y));
  std::vector<std::size_t> behind, around;
  std::vector<int> nk, ng;
  for (std::size_t t = 0; t < tris_.size(); ++t) {
    const Tri& tr = tris_[t];
    if (tr[0] < 0) continue;
    const bool hk = std::find(tr.begin(), tr.end(), keep) != tr.end(), hg = std::find(tr.begin(), tr.end(), gone) != tr.end();
    if (hk && hg) behind.push_back(t);
    else if (hk || hg) around.push_back(t);
    for (int v : tr) {
      if (hk && v != keep) nk.push_back(v);
      if (hg && v != gone) ng.push_back(v);
    }
  }
  if (behind.size() != 1) return false;
  std::sort(nk.begin(), nk.end()), std::sort(ng.begin(), ng.end());
  nk.erase(std::unique(nk.begin(), nk.end()), nk.end()), ng.erase(std::unique(ng.begin(), ng.end()), ng.end());
  std::vector<int> common;
  std::set_intersection(nk.begin(), nk.end(), ng.begin(), ng.end(), std::back_inserter(common));
  if (common.size() != 1 || std::find(tris_[behind[0]].begin(), tris_[behind[0]].end(), common[0]) == tris_[behind[0]].end())
    return false;
  // No triangle may fold over when its corner moves.
  for (std::size_t t : around) {
    std::array<glm::dvec3, 3> before, after;
    for (int k = 0; k < 3; ++k) {
      const int v = tris_[t][k];
      before[k] = P(v);
      after[k] = v == keep || v == gone ? to : P(v);
    }
    const glm::dvec3 nb = glm::cross(before[1] - before[0], before[2] - before[0]), na = glm::cross(after[1] - after[0], after[2] - after[0]);
    if (!(glm::length(na) > 0) || glm::dot(unit(na), unit(nb)) < 0.3 || min_angle_deg(after[0], after[1], after[2]) < 3) return false;
  }
  const std::size_t gpos = keep_x ? next_of(c, pos) : pos;
  const int before_x = c[prev_of(c, pos)], after_y = c[next_of(c, next_of(c, pos))];
  const glm::dvec3 n_new = keep_x ? edge_normal(y, after_y) : edge_normal(before_x, x);
  normal_.erase(dkey(before_x, x)), normal_.erase(dkey(x, y)), normal_.erase(dkey(y, after_y));
  if (keep_x) normal_[dkey(x, after_y)] = n_new;
  else normal_[dkey(before_x, y)] = n_new;
  verts_[std::size_t(keep)].p = to;
  dirty(keep), dirty(before_x), dirty(after_y), dirty(x), dirty(y);
  const Tri dead = tris_[behind[0]];
  for (int k = 0; k < 3; ++k)
    if (dead[k] != keep && dead[k] != gone) edges_.erase(ukey(gone, dead[k]));
  edges_.erase(ukey(keep, gone));
  tris_[behind[0]] = {-1, -1, -1};
  for (std::size_t t : around) {
    Tri& tr = tris_[t];
    for (int k = 0; k < 3; ++k)
      if (tr[k] == gone) {
        edges_.erase(ukey(gone, tr[(k + 1) % 3])), edges_.erase(ukey(gone, tr[(k + 2) % 3]));
        tr[k] = keep;
        edges_.insert(ukey(keep, tr[(k + 1) % 3])), edges_.insert(ukey(keep, tr[(k + 2) % 3]));
      }
    grid_add(int(t));  // its centroid moved; a stale cell entry is only tested once more
  }
  c.erase(c.begin() + std::ptrdiff_t(gpos));
  return true;
}

}  // namespace tessera::fe::front
