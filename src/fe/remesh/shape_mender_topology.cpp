#include "shape_mender.hpp"

#include <algorithm>
#include <cmath>

namespace tessera::fe::mend {

// Boundary edges that cut across a bulge of the part's boundary (a hole not much wider than an
// element, a rim edge's chord) by more than `reach`: a node goes onto the boundary point
// nearest the edge's middle, the element beside it then a quad (a triangle's) or split in two
// along its best diagonal (a quad's pentagon), and the nodes round it move to mend the shapes.
// Kept where the elements there end no worse than before (or within the limits). Returns the
// nodes added.
int Mender::refine_rim(double reach) {
  struct Candidate {
    int face, corner;
    glm::dvec3 point;
  };
  std::vector<Candidate> candidates;
  {
    std::unordered_map<std::uint64_t, int> uses;
    for (const Face& F : mesh_.faces)
      for (int k = 0; k < corner_count(F); ++k) ++uses[edge_key(F[std::size_t(k)], F[std::size_t((k + 1) % corner_count(F))])];
    for (std::size_t f = 0; f < mesh_.faces.size(); ++f) {
      const Face& F = mesh_.faces[f];
      for (int k = 0; k < corner_count(F); ++k) {
        const glm::dvec3 a = mesh_.nodes[std::size_t(F[std::size_t(k)])], b = mesh_.nodes[std::size_t(F[std::size_t((k + 1) % corner_count(F))])];
        if (uses[edge_key(F[std::size_t(k)], F[std::size_t((k + 1) % corner_count(F))])] != 1) continue;
        const auto hit = part_.rim().closest(0.5 * (a + b), size_);
        if (!hit || hit->distance <= reach) continue;
        // Between the edge's ends, not a corner of the boundary off to one side.
        const double t = glm::dot(hit->point - a, b - a) / std::max(glm::dot(b - a, b - a), 1e-300);
        if (t > 0.2 && t < 0.8) candidates.push_back({int(f), k, hit->point});
      }
    }
  }
  int added = 0;
  std::vector<char> changed(mesh_.faces.size(), 0);
  for (const Candidate& c : candidates) {
    if (changed[std::size_t(c.face)]) continue;
    const Face F = mesh_.faces[std::size_t(c.face)];
    const std::vector<std::int32_t> near = nodes_round({F[std::size_t(c.corner)]}, 2);
    const double before = worst_at(near);
    const Snapshot saved = snapshot();
    if (!insert_rim_node(c.face, c.corner, c.point)) continue;
    const std::vector<std::int32_t> round = nodes_round({std::int32_t(mesh_.nodes.size() - 1)}, 2);
    for (int sweep = 0; sweep < 6; ++sweep)
      for (std::int32_t v : round)
        if (roles_[std::size_t(v)] != NodeRole::corner && roles_[std::size_t(v)] != NodeRole::unused) optimize(v);
    if (worst_at(round) >= std::min(0.0, before)) {
      ++added, changed[std::size_t(c.face)] = 1;
    } else {
      restore(saved);
    }
  }
  return added;
}

// Elements at the boundary that lie off the part (over a hole about an element wide, which the
// volume's grid cannot resolve): their middle farther than `reach` from the part. Each goes,
// its nodes onto the part's boundary and the nodes round them moved to mend the shapes; kept
// where the elements there end no worse than before (or within the limits). Returns how many went.
int Mender::trim_overhangs(double reach) {
  int removed = 0;
  std::vector<std::array<std::int32_t, 4>> refused;
  for (bool again = true; again;) {
    again = false;
    const auto uses = edge_uses();
    for (std::size_t f = 0; f < mesh_.faces.size() && !again; ++f) {
      const Face F = mesh_.faces[f];
      const int n = corner_count(F);
      bool rim = false;
      glm::dvec3 mid(0.0);
      for (int k = 0; k < n; ++k) {
        rim |= uses.at(edge_key(F[std::size_t(k)], F[std::size_t((k + 1) % n)])) == 1;
        mid += mesh_.nodes[std::size_t(F[std::size_t(k)])] / double(n);
      }
      if (!rim || std::find(refused.begin(), refused.end(), F) != refused.end()) continue;
      // Off the part, or collapsed onto the rim (its nodes in a row: no area, no shape to mend).
      const auto on = part_.on_surface(mid, size_);
      const bool flat = glm::length(newell_normal(mesh_, F)) < 0.02 * size_ * size_;
      if (on && glm::length(*on - mid) <= reach && !flat) continue;
      // Each node keeps one boundary run (0 or 2 boundary edges): no two holes meeting at a node.
      bool manifold = true;
      for (int k = 0; k < n && manifold; ++k) {
        int boundary = 0;
        const std::int32_t v = F[std::size_t(k)];
        for (int g : faces_at_[std::size_t(v)]) {
          if (g == int(f)) continue;
          const Face& G = mesh_.faces[std::size_t(g)];
          const int m = corner_count(G), i = int(std::find(G.begin(), G.begin() + m, v) - G.begin());
          for (std::int32_t w : {G[std::size_t((i + 1) % m)], G[std::size_t((i + m - 1) % m)]})
            boundary += uses.at(edge_key(v, w)) - (std::find(F.begin(), F.begin() + n, w) != F.begin() + n) == 1;
        }
        manifold = boundary == 0 || boundary == 2;
      }
      if (!manifold) {
        refused.push_back(F);
        continue;
      }
      const std::vector<std::int32_t> round = nodes_round({F[0]}, 2);
      const double before = worst_at(round);
      const Snapshot saved = snapshot();
      std::vector<char> was_rim(std::size_t(n), 0);
      for (int k = 0; k < n; ++k)
        for (int g : faces_at_[std::size_t(F[std::size_t(k)])])
          for (int i = 0; i < corner_count(mesh_.faces[std::size_t(g)]); ++i) {
            const Face& G = mesh_.faces[std::size_t(g)];
            const std::int32_t a = G[std::size_t(i)], b = G[std::size_t((i + 1) % corner_count(G))];
            if ((a == F[std::size_t(k)] || b == F[std::size_t(k)]) && uses.at(edge_key(a, b)) == 1) was_rim[std::size_t(k)] = 1;
          }
      remove_face(int(f));
      for (int k = 0; k < n; ++k) {
        const std::int32_t v = F[std::size_t(k)];
        NodeRole& role = roles_[std::size_t(v)];
        // Nodes new to the boundary slide along it, whatever the mesh's creases made them.
        if (faces_at_[std::size_t(v)].empty()) role = NodeRole::unused;
        else if (!was_rim[std::size_t(k)]) role = NodeRole::boundary;
        if (role != NodeRole::boundary) continue;
        if (const auto h = part_.rim().closest(mesh_.nodes[std::size_t(v)], size_)) mesh_.nodes[std::size_t(v)] = h->point;
      }
      std::vector<std::int32_t> around;
      for (std::int32_t v : round)
        if (roles_[std::size_t(v)] != NodeRole::unused) around.push_back(v);
      for (int sweep = 0; sweep < 6; ++sweep)
        for (std::int32_t v : around)
          if (roles_[std::size_t(v)] != NodeRole::corner) optimize(v);
      if (worst_at(around) >= std::min(0.0, before)) {
        ++removed, again = true;
      } else {
        restore(saved);
        refused.push_back(F);
      }
    }
  }
  return removed;
}

// Splits pairs of elements anew where one is out of range; returns the pairs changed.
int Mender::resplit() {
  std::unordered_map<std::uint64_t, std::vector<int>> edges;
  for (std::size_t f = 0; f < mesh_.faces.size(); ++f) {
    const Face& F = mesh_.faces[f];
    for (int k = 0; k < corner_count(F); ++k) edges[edge_key(F[std::size_t(k)], F[std::size_t((k + 1) % corner_count(F))])].push_back(int(f));
  }
  std::vector<char> touched(mesh_.faces.size(), 0);
  int count = 0;
  for (std::size_t f = 0; f < mesh_.faces.size(); ++f) {
    if (touched[f] || evaluate(int(f)).score >= 0) continue;
    const Face F = mesh_.faces[f];
    struct Best {
      double worst;
      int g;
      Face a, b;
    };
    std::optional<Best> best;
    for (int k = 0; k < corner_count(F); ++k) {
      const std::int32_t u = F[std::size_t(k)], v = F[std::size_t((k + 1) % corner_count(F))];
      const auto& at = edges[edge_key(u, v)];
      if (at.size() != 2) continue;
      const int g = at[0] == int(f) ? at[1] : at[0];
      if (touched[std::size_t(g)]) continue;
      const std::vector<std::int32_t> poly = polygon(F, mesh_.faces[std::size_t(g)], u, v);
      if (poly.empty()) continue;
      const int trias = (F[3] < 0) + (mesh_.faces[std::size_t(g)][3] < 0);
      const double now = std::min(evaluate(int(f)).score, evaluate(g).score);
      const glm::dvec3 ref = glm::normalize(ref_[f] + ref_[std::size_t(g)] + glm::dvec3(1e-30));
      for_each_split(poly, [&](const Face& a, const Face& b) {
        if ((a[3] < 0) + (b[3] < 0) > trias) return;
        const std::int32_t d0 = a[0], d1 = a[std::size_t(corner_count(a) - 1)];  // the diagonal
        if (edges.count(edge_key(d0, d1))) return;
        const Eval ea = evaluate(a, ref), eb = evaluate(b, ref);
        if (ea.warping > p_.max_warping || eb.warping > p_.max_warping) return;
        const double worst = std::min(ea.score, eb.score);
        if (worst > now + 0.5 && (!best || worst > best->worst)) best = Best{worst, g, a, b};
      });
    }
    if (const auto drop = drop_rim_node(int(f)); drop && (!best || drop->second >= best->worst)) {
      touched[f] = 1;
      roles_[std::size_t(F[std::size_t(drop->first)])] = NodeRole::unused;
      Face t{-1, -1, -1, -1};
      for (int k = 1; k < 4; ++k) t[std::size_t(k - 1)] = F[std::size_t((drop->first + k) % 4)];
      mesh_.faces[f] = t;
      warp_limit_[f] = p_.max_warping;
      edges[edge_key(t[0], t[2])] = {int(f)};
      ++count;
      continue;
    }
    if (!best) continue;
    for (int h : {int(f), best->g}) touched[std::size_t(h)] = 1, ref_[std::size_t(h)] = glm::normalize(ref_[f] + ref_[std::size_t(best->g)] + glm::dvec3(1e-30));
    mesh_.faces[f] = best->a, mesh_.faces[std::size_t(best->g)] = best->b;
    for (int h : {int(f), best->g}) warp_limit_[std::size_t(h)] = std::max(p_.max_warping, evaluate(h).warping + 0.5);
    ++count;
    // The diagonal is an edge now; the pair's old edges are gone.
    edges[edge_key(best->a[0], best->a[std::size_t(corner_count(best->a) - 1)])] = {int(f), best->g};
  }
  if (count) index_faces();
  return count;
}

// A node at `point` on the edge after corner k of face f (a boundary edge): the triangle a
// quad, the quad a pentagon split along its best diagonal. False where no split is possible.
bool Mender::insert_rim_node(int f, int k, const glm::dvec3& point) {
  const Face F = mesh_.faces[std::size_t(f)];
  const int n = corner_count(F);
  std::vector<std::int32_t> poly;
  for (int i = 0; i < n; ++i) poly.push_back(F[std::size_t((k + 1 + i) % n)]);  // the edge's end ... its start
  const auto m = std::int32_t(mesh_.nodes.size());
  poly.push_back(m);
  mesh_.nodes.push_back(point), origin_.push_back(point), roles_.push_back(NodeRole::boundary);
  const glm::dvec3 ref = ref_[std::size_t(f)];
  if (n == 3) {
    mesh_.faces[std::size_t(f)] = {poly[0], poly[1], poly[2], poly[3]};
  } else {
    std::unordered_map<std::uint64_t, char> edges;
    for (int v : poly)
      if (v < m)
        for (int g : faces_at_[std::size_t(v)])
          for (int i = 0; i < corner_count(mesh_.faces[std::size_t(g)]); ++i)
            edges[edge_key(mesh_.faces[std::size_t(g)][std::size_t(i)], mesh_.faces[std::size_t(g)][std::size_t((i + 1) % corner_count(mesh_.faces[std::size_t(g)]))])] = 1;
    std::optional<std::pair<double, std::pair<Face, Face>>> best;
    for_each_split(poly, [&](const Face& x, const Face& y) {
      if (edges.count(edge_key(x[0], x[std::size_t(corner_count(x) - 1)]))) return;
      const double worst = std::min(evaluate(x, ref).score, evaluate(y, ref).score);
      if (!best || worst > best->first) best = {worst, {x, y}};
    });
    if (!best) {
      mesh_.nodes.pop_back(), origin_.pop_back(), roles_.pop_back();
      return false;
    }
    mesh_.faces[std::size_t(f)] = best->second.first;
    mesh_.faces.push_back(best->second.second), ref_.push_back(ref);
    warp_limit_.push_back(std::max(p_.max_warping, evaluate(int(mesh_.faces.size() - 1)).warping + 0.5));
  }
  warp_limit_[std::size_t(f)] = std::max(p_.max_warping, evaluate(f).warping + 0.5);
  index_faces();
  return true;
}

// A quad's flat corner on the rim, the corner's node in no other element: the quad without it
// is a triangle whose new edge stays within a quarter element of the rim. Returns the corner
// and the triangle's score where that is better than the quad's.
std::optional<std::pair<int, double>> Mender::drop_rim_node(int f) const {
  const Face& F = mesh_.faces[std::size_t(f)];
  if (F[3] < 0) return std::nullopt;
  const double now = evaluate(f).score;
  std::optional<std::pair<int, double>> best;
  for (int k = 0; k < 4; ++k) {
    const std::int32_t v = F[std::size_t(k)];
    if (roles_[std::size_t(v)] != NodeRole::boundary || faces_at_[std::size_t(v)].size() != 1) continue;
    const glm::dvec3& a = mesh_.nodes[std::size_t(F[std::size_t((k + 3) % 4)])];
    const glm::dvec3& b = mesh_.nodes[std::size_t(F[std::size_t((k + 1) % 4)])];
    if (glm::length(mesh_.nodes[std::size_t(v)] - closest_on_segment(mesh_.nodes[std::size_t(v)], a, b)) > 0.25 * size_) continue;
    Face t{-1, -1, -1, -1};
    for (int i = 1; i < 4; ++i) t[std::size_t(i - 1)] = F[std::size_t((k + i) % 4)];
    const double score = evaluate(t, ref_[std::size_t(f)]).score;
    if (score > now + 0.5 && (!best || score > best->second)) best = std::pair{k, score};
  }
  return best;
}

// The polygon of faces a and b round their shared edge u-v (a runs u -> v), in a's orientation;
// empty if the two share more than that edge.
std::vector<std::int32_t> Mender::polygon(const Face& a, const Face& b, std::int32_t u, std::int32_t v) {
  std::vector<std::int32_t> out;
  const int na = corner_count(a), nb = corner_count(b);
  const int ka = int(std::find(a.begin(), a.begin() + na, v) - a.begin());
  for (int i = 0; i < na; ++i) out.push_back(a[std::size_t((ka + i) % na)]);  // v ... u
  const int kb = int(std::find(b.begin(), b.begin() + nb, u) - b.begin());
  if (kb == nb || b[std::size_t((kb + nb - 1) % nb)] != v) return {};  // b runs v -> u, or the two are not oriented alike
  for (int i = 1; i + 1 < nb; ++i) out.push_back(b[std::size_t((kb + i) % nb)]);
  std::vector<std::int32_t> sorted = out;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return {};
  return out;
}

}  // namespace tessera::fe::mend
