// The shape repair's last step: two triangles, side by side or a few elements apart, made
// quads. The pairing before the repair takes only quads within the limits as they lie; here the
// polygon of the two and the quads between them is split into quads and the nodes round it move
// (boundary nodes along the boundary, crease nodes along the crease) to bring them within.
#include <algorithm>
#include <cmath>
#include <set>

#include "shape_mender.hpp"

namespace tessera::fe::mend {

namespace {

// The boundary of `faces` as one loop in their orientation; empty unless it is one simple loop.
std::vector<std::int32_t> loop_of(const std::vector<Face>& faces) {
  std::vector<std::pair<std::int32_t, std::int32_t>> directed;
  for (const Face& F : faces)
    for (int k = 0; k < corner_count(F); ++k) directed.emplace_back(F[std::size_t(k)], F[std::size_t((k + 1) % corner_count(F))]);
  std::vector<std::pair<std::int32_t, std::int32_t>> rim;
  for (const auto& [a, b] : directed)
    if (std::find(directed.begin(), directed.end(), std::pair{b, a}) == directed.end()) rim.emplace_back(a, b);
  std::vector<std::int32_t> loop;
  if (rim.empty()) return loop;
  for (std::int32_t at = rim[0].first; loop.size() < rim.size();) {
    loop.push_back(at);
    int out = 0;
    std::int32_t next = -1;
    for (const auto& [a, b] : rim)
      if (a == at) ++out, next = b;
    if (out != 1) return {};
    at = next;
    if (at == loop[0]) break;
  }
  if (loop.size() != rim.size()) return {};
  return loop;
}

// Every split of polygon `p` (an even number of corners) into quads with no corner inside.
std::vector<std::vector<Face>> quadrangulations(const std::vector<std::int32_t>& p) {
  const int n = int(p.size());
  if (n == 4) return {{Face{p[0], p[1], p[2], p[3]}}};
  std::vector<std::vector<Face>> out;
  if (n < 4 || n % 2) return out;
  const auto piece = [&](int from, int to) {  // corners from..to (mod n): an edge or a polygon
    std::vector<std::int32_t> q;
    for (int k = from;; k = (k + 1) % n) {
      q.push_back(p[std::size_t(k)]);
      if (k == to) break;
    }
    return q;
  };
  // The quad on edge p0-p1 is p0 p1 pi pj; the pieces between its corners split on their own.
  for (int i = 2; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      std::vector<std::vector<Face>> ways{{Face{p[0], p[1], p[std::size_t(i)], p[std::size_t(j)]}}};
      for (const auto& [a, b] : {std::pair{1, i}, std::pair{i, j}, std::pair{j, 0}}) {
        const std::vector<std::int32_t> q = piece(a, b);
        if (q.size() == 2) continue;
        std::vector<std::vector<Face>> next;
        for (const auto& sub : quadrangulations(q))
          for (auto w : ways) w.insert(w.end(), sub.begin(), sub.end()), next.push_back(std::move(w));
        ways = std::move(next);
      }
      out.insert(out.end(), ways.begin(), ways.end());
    }
  return out;
}

}  // namespace

int Mender::merge_triangles() {
  // Sets of up to kMaxFaces elements, two of them triangles; at most kMaxTries splits get the node moves.
  constexpr std::size_t kMaxFaces = 4;
  constexpr int kMaxTries = 60;
  constexpr double kHopeless = 10;  // degrees out of the limits after the polygon's nodes moved
  // Elements of the set may differ more than the crease angle where no crease runs between them
  // (a node dragged down by a rib's corner tilts them), not fold over.
  const double kBent = std::cos(glm::radians(60.0));
  int merged = 0, tries = 0;
  std::set<std::vector<std::int32_t>> refused;  // polygons whose splits did not mend
  // The element across each edge of f (not along a crease, the rim or a T-joint), -1 where none.
  const auto across = [&](int f, int k) {
    const Face& F = mesh_.faces[std::size_t(f)];
    const std::int32_t u = F[std::size_t(k)], v = F[std::size_t((k + 1) % corner_count(F))];
    int g = -1, sharing = 0;
    for (int h : faces_at_[std::size_t(u)]) {
      const Face& H = mesh_.faces[std::size_t(h)];
      if (h != f && std::find(H.begin(), H.end(), v) != H.end()) g = h, ++sharing;
    }
    const auto on_line = [&](std::int32_t w) { return roles_[std::size_t(w)] == NodeRole::feature || roles_[std::size_t(w)] == NodeRole::corner; };
    if (sharing != 1 || (on_line(u) && on_line(v))) return -1;
    return glm::dot(ref_[std::size_t(f)], ref_[std::size_t(g)]) >= kBent ? g : -1;
  };
  // A split worth the moves: corners of nodes that cannot move within the limits, the rest not folded.
  const auto promising = [&](const std::vector<Face>& quads, const glm::dvec3& ref) {
    for (const Face& q : quads)
      for (int k = 0; k < 4; ++k) {
        const std::int32_t v = q[std::size_t(k)];
        const glm::dvec3 a = mesh_.nodes[std::size_t(q[std::size_t((k + 3) % 4)])] - mesh_.nodes[std::size_t(v)];
        const glm::dvec3 b = mesh_.nodes[std::size_t(q[std::size_t((k + 1) % 4)])] - mesh_.nodes[std::size_t(v)];
        double angle = glm::degrees(std::acos(std::clamp(glm::dot(a, b) / std::max(glm::length(a) * glm::length(b), 1e-300), -1.0, 1.0)));
        if (glm::dot(glm::cross(b, a), ref) < 0) angle = 360 - angle;
        const bool fixed = roles_[std::size_t(v)] == NodeRole::corner;
        if (fixed ? angle < p_.min_angle || angle > p_.max_angle : angle < 10 || angle > 190) return false;
      }
    return true;
  };
  for (bool again = true; again && tries < kMaxTries;) {
    again = false;
    // The sets grown from each triangle, element by element, smallest first.
    std::set<std::vector<int>> sets;
    for (std::size_t t = 0; t < mesh_.faces.size(); ++t) {
      if (mesh_.faces[t][3] >= 0) continue;
      std::vector<std::vector<int>> grow{{int(t)}};
      for (std::size_t at = 0; at < grow.size(); ++at) {
        const std::vector<int> s = grow[at];
        const auto trias = std::count_if(s.begin(), s.end(), [&](int h) { return mesh_.faces[std::size_t(h)][3] < 0; });
        if (trias == 2) {
          sets.insert(s);
          continue;
        }
        if (s.size() == kMaxFaces) continue;
        for (int h : s)
          for (int k = 0; k < corner_count(mesh_.faces[std::size_t(h)]); ++k) {
            const int g = across(h, k);
            if (g < 0 || std::find(s.begin(), s.end(), g) != s.end()) continue;
            std::vector<int> next = s;
            next.insert(std::upper_bound(next.begin(), next.end(), g), g);
            if (std::find(grow.begin(), grow.end(), next) == grow.end()) grow.push_back(next);
          }
      }
    }
    std::vector<std::vector<int>> order(sets.begin(), sets.end());
    std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.size() < b.size(); });
    for (const std::vector<int>& set : order) {
      if (tries >= kMaxTries) break;
      std::vector<Face> faces;
      glm::dvec3 ref(0.0);
      for (int h : set) faces.push_back(mesh_.faces[std::size_t(h)]), ref += ref_[std::size_t(h)];
      const std::vector<std::int32_t> poly = loop_of(faces);
      // Two triangles and the quads between, with no node inside: 2n corners for n elements.
      if (poly.size() != 2 * set.size() || refused.count(poly)) continue;
      refused.insert(poly);
      ref = glm::normalize(ref + glm::dvec3(1e-30));
      const std::vector<std::int32_t> round = nodes_round(poly, 1);
      // The elements round the set as they are: none may leave the limits, none out of them get worse.
      std::vector<std::pair<int, double>> around;
      for (std::int32_t w : round)
        for (int h : faces_at_[std::size_t(w)])
          if (std::find(set.begin(), set.end(), h) == set.end() && std::none_of(around.begin(), around.end(), [&](const auto& a) { return a.first == h; }))
            around.emplace_back(h, evaluate(h).score);
      for (const std::vector<Face>& quads : quadrangulations(poly)) {
        if (!promising(quads, ref)) continue;
        ++tries;
        const Snapshot saved = snapshot();
        for (std::size_t i = 0; i < quads.size(); ++i) {
          mesh_.faces[std::size_t(set[i])] = quads[i], ref_[std::size_t(set[i])] = ref;
          warp_limit_[std::size_t(set[i])] = std::max(p_.max_warping, evaluate(set[i]).warping + 0.5);
        }
        // The set's last element goes; the mesh's last face takes its place.
        const int last = int(mesh_.faces.size()) - 1, gone = set.back();
        remove_face(gone);
        const auto quads_worst = [&] {
          double worst = 1e9;
          for (std::size_t i = 0; i < quads.size(); ++i) {
            const Eval e = evaluate(set[i] == last ? gone : set[i]);
            worst = std::min(worst, e.warping <= p_.max_warping ? e.score : -1000.0);
          }
          return worst;
        };
        const auto movable = [&](std::int32_t w) { return roles_[std::size_t(w)] != NodeRole::corner && roles_[std::size_t(w)] != NodeRole::unused; };
        // The polygon's own nodes first: a split they leave far out of the limits is not pursued.
        for (std::int32_t w : poly)
          if (movable(w)) optimize(w);
        bool good = quads_worst() > -kHopeless;
        for (int sweep = 0, moved = 1; good && sweep < 6 && moved; ++sweep) {
          moved = 0;
          for (std::int32_t w : round)
            if (movable(w)) moved += optimize(w);
        }
        good = good && quads_worst() >= 0;
        for (const auto& [h, was] : around)
          if (good) good = evaluate(h == last ? gone : h).score >= std::min(0.0, was);
        if (good) {
          ++merged, again = true;
          break;
        }
        restore(saved);
      }
      if (again) break;  // the elements changed: grow the sets anew
    }
  }
  return merged;
}

}  // namespace tessera::fe::mend
