// Joining remeshed sheets along their T-joint lines (sheets.hpp, stitch_sheets): the nodes on a
// line merge, sheet by sheet; elements the merge collapsed go; then the nodes of a line still
// inside another sheet's element edge along it go into that element, so no node hangs.
#include <algorithm>
#include <numeric>
#include <optional>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "segment_grid.hpp"
#include "tessera/fe/quality/quality_metrics.hpp"
#include "tessera/fe/remesh/quad_adjust.hpp"
#include "tessera/fe/remesh/sheets.hpp"

namespace tessera::fe {

namespace {

using Face = std::array<std::int32_t, 4>;

int corners(const Face& f) { return f[3] < 0 ? 3 : 4; }

std::uint64_t edge_key(std::int32_t a, std::int32_t b) {
  return (std::uint64_t(std::uint32_t(std::min(a, b))) << 32) | std::uint32_t(std::max(a, b));
}

double shape_score(const QuadMesh& mesh, const Face& f) {
  const auto p = [&](int k) { return mesh.nodes[std::size_t(f[std::size_t(k)])]; };
  const ElementQuality q = corners(f) == 3 ? tria_quality({p(0), p(1), p(2)}) : quad_quality({p(0), p(1), p(2), p(3)});
  return std::min(q.min_angle_deg, 180 - q.max_angle_deg);
}

// The split of polygon `poly` (5 or 6 corners) into a quad and a triangle or two quads whose
// diagonal joins two nodes `on` accepts, the one whose worse element is best; empty where none.
template <class On>
std::vector<Face> split_along(const QuadMesh& mesh, const std::vector<std::int32_t>& poly, On on) {
  const int n = int(poly.size());
  std::vector<Face> best;
  double best_score = -1e300;
  if (n != 5 && n != 6) return best;
  for (int i = 0; i < n; ++i) {
    if (!on(poly[std::size_t(i)]) || !on(poly[std::size_t((i + 3) % n)])) continue;
    // n = 5: a quad i..i+3 and a triangle i+3..i; n = 6: quads i..i+3 and i+3..i.
    Face a{-1, -1, -1, -1}, b{-1, -1, -1, -1};
    for (int k = 0; k < 4; ++k) a[std::size_t(k)] = poly[std::size_t((i + k) % n)];
    for (int k = 0; k < n - 2; ++k) b[std::size_t(k)] = poly[std::size_t((i + 3 + k) % n)];
    const double s = std::min(shape_score(mesh, a), shape_score(mesh, b));
    if (s > best_score) best_score = s, best = {a, b};
  }
  return best;
}

// The polygon `poly` (3..6 corners) as one or two elements, the split whose worse element is
// best; empty when it has more corners.
std::vector<Face> split_polygon(const QuadMesh& mesh, const std::vector<std::int32_t>& poly) {
  if (poly.size() == 3) return {{poly[0], poly[1], poly[2], -1}};
  if (poly.size() == 4) return {{poly[0], poly[1], poly[2], poly[3]}};
  return split_along(mesh, poly, [](std::int32_t) { return true; });
}

class Stitcher {
 public:
  Stitcher(QuadMesh& mesh, std::span<const int> face_sheet, std::span<const std::array<glm::dvec3, 2>> lines, double size)
      : mesh_(mesh), face_sheet_(face_sheet), grid_(std::vector<std::array<glm::dvec3, 2>>(lines.begin(), lines.end())), size_(size) {
    const std::size_t n = mesh.nodes.size();
    sheet_of_.assign(n, -1), on_boundary_.assign(n, 0), on_line_.assign(n, 0);
    std::unordered_map<std::uint64_t, int> uses;
    for (std::size_t f = 0; f < mesh.faces.size(); ++f)
      for (int k = 0; k < corners(mesh.faces[f]); ++k) {
        sheet_of_[std::size_t(mesh.faces[f][std::size_t(k)])] = face_sheet[f];
        ++uses[edge_key(mesh.faces[f][std::size_t(k)], mesh.faces[f][std::size_t((k + 1) % corners(mesh.faces[f]))])];
      }
    for (const auto& [e, count] : uses) edges_.insert(e);
    for (const auto& f : mesh.faces)
      for (int k = 0; k < corners(f); ++k)
        if (const std::int32_t u = f[std::size_t(k)], w = f[std::size_t((k + 1) % corners(f))]; uses[edge_key(u, w)] == 1)
          on_boundary_[std::size_t(u)] = on_boundary_[std::size_t(w)] = 1;
    for (std::size_t v = 0; v < n; ++v) on_line_[v] = sheet_of_[v] >= 0 && grid_.closest(mesh.nodes[v], 0.05 * size).has_value();
  }

  StitchResult run() {
    merge();
    remap();
    insert();
    drop_unused_nodes(mesh_);
    return r_;
  }

 private:
  // Each sheet's nodes on a line merge with the nearest taken before (sheets running on through
  // the line first: their nodes there are inside them), one to one where they can.
  void merge() {
    const int sheets = 1 + *std::max_element(face_sheet_.begin(), face_sheet_.end());
    std::vector<std::vector<std::int32_t>> line_nodes(static_cast<std::size_t>(sheets));
    std::vector<int> inner(static_cast<std::size_t>(sheets), 0);
    for (std::size_t v = 0; v < on_line_.size(); ++v)
      if (on_line_[v]) line_nodes[std::size_t(sheet_of_[v])].push_back(std::int32_t(v)), inner[std::size_t(sheet_of_[v])] += !on_boundary_[v];
    std::vector<int> order(static_cast<std::size_t>(sheets));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      if (inner[std::size_t(a)] != inner[std::size_t(b)]) return inner[std::size_t(a)] > inner[std::size_t(b)];
      return line_nodes[std::size_t(a)].size() > line_nodes[std::size_t(b)].size();
    });
    target_.resize(mesh_.nodes.size());
    std::iota(target_.begin(), target_.end(), 0);
    std::vector<std::int32_t> anchors;
    for (int s : order) {
      const auto& mine = line_nodes[std::size_t(s)];
      std::vector<std::tuple<double, std::int32_t, std::int32_t>> pairs;  // distance, node, anchor
      for (std::int32_t v : mine)
        for (std::int32_t a : anchors)
          if (const double d = glm::length(mesh_.nodes[std::size_t(v)] - mesh_.nodes[std::size_t(a)]); d < 0.6 * size_) pairs.emplace_back(d, v, a);
      std::sort(pairs.begin(), pairs.end());
      std::unordered_map<std::int32_t, std::int32_t> taken_by;  // anchor -> this sheet's node on it
      std::unordered_set<std::int32_t> done;
      for (const auto& [d, v, a] : pairs)
        if (!done.count(v) && !taken_by.count(a)) done.insert(v), taken_by[a] = v, target_[std::size_t(v)] = a;
      // A node left over close to a taken anchor collapses onto it where an edge joins it to the
      // node there (that edge along the line goes; a diagonal would fold its element); the rest
      // are nodes of the line the other sheets take in (insert).
      for (const auto& [d, v, a] : pairs)
        if (const auto it = taken_by.find(a); !done.count(v) && d < 0.25 * size_ && it != taken_by.end() && edges_.count(edge_key(v, it->second)))
          done.insert(v), target_[std::size_t(v)] = a;
      for (std::int32_t v : mine)
        if (!done.count(v)) anchors.push_back(v);
    }
    for (std::size_t v = 0; v < target_.size(); ++v) r_.merged += target_[v] != std::int32_t(v);
  }

  // The elements on the merged nodes: one with fewer than three corners, two opposite corners on
  // one node, or the same as another goes.
  void remap() {
    std::set<Face> seen;
    for (std::size_t g = 0; g < mesh_.faces.size(); ++g) {
      const Face& f = mesh_.faces[g];
      std::vector<std::int32_t> poly;
      for (int k = 0; k < corners(f); ++k)
        if (const std::int32_t v = target_[std::size_t(f[std::size_t(k)])]; poly.empty() || poly.back() != v) poly.push_back(v);
      while (poly.size() > 1 && poly.front() == poly.back()) poly.pop_back();
      Face sorted{-1, -1, -1, -1};
      std::copy_n(poly.begin(), std::min<std::size_t>(poly.size(), 4), sorted.begin());
      std::sort(sorted.begin(), sorted.end());
      const bool repeated = std::adjacent_find(sorted.begin() + (poly.size() == 3 ? 1 : 0), sorted.end()) != sorted.end();
      if (poly.size() < 3 || poly.size() > 4 || repeated || !seen.insert(sorted).second) {
        ++r_.dropped;
        continue;
      }
      faces_.push_back({poly[0], poly[1], poly[2], poly.size() > 3 ? poly[3] : -1});
      faces_sheet_.push_back(face_sheet_[g]);
    }
  }

  // Nodes of a line inside another sheet's element edge along it go into that element; a node of
  // a sheet running on through the line that its snap left a little off it (within 0.35 size)
  // goes onto the edge where the elements at it stay within 30..150 degrees or get no worse.
  void insert() {
    std::vector<std::int32_t> near;
    for (std::size_t v = 0; v < target_.size(); ++v)
      if (target_[v] == std::int32_t(v) && sheet_of_[v] >= 0 &&
          (on_line_[v] || (!on_boundary_[v] && grid_.closest(mesh_.nodes[v], 0.35 * size_).has_value())))
        near.push_back(std::int32_t(v));
    const std::unordered_map<std::uint64_t, std::int32_t> crossing = crossings(near);
    std::vector<std::vector<std::int32_t>> polys;
    std::unordered_map<std::int32_t, glm::dvec3> moves;
    for (std::size_t g = 0; g < faces_.size(); ++g) {
      const Face& f = faces_[g];
      std::vector<std::int32_t>& poly = polys.emplace_back();
      for (int k = 0; k < corners(f); ++k) {
        const std::int32_t u = f[std::size_t(k)], w = f[std::size_t((k + 1) % corners(f))];
        poly.push_back(u);
        if (const auto it = crossing.find(edge_key(u, w)); it != crossing.end()) poly.push_back(it->second);
        if (!on_line_[std::size_t(u)] || !on_line_[std::size_t(w)]) continue;
        const glm::dvec3 a = mesh_.nodes[std::size_t(u)], b = mesh_.nodes[std::size_t(w)];
        const double l2 = glm::dot(b - a, b - a);
        if (!(l2 > 0)) continue;
        std::vector<std::pair<double, std::int32_t>> inside;
        for (std::int32_t m : near) {
          if (std::find(f.begin(), f.end(), m) != f.end() || sheet_of_[std::size_t(m)] == faces_sheet_[g]) continue;
          const glm::dvec3 p = mesh_.nodes[std::size_t(m)];
          const double t = glm::dot(p - a, b - a) / l2;
          if (t > 0.02 && t < 0.98 && glm::length(a + t * (b - a) - p) < (on_line_[std::size_t(m)] ? 0.1 : 0.35) * size_) {
            inside.emplace_back(t, m);
            if (!on_line_[std::size_t(m)]) moves[m] = a + t * (b - a);
          }
        }
        std::sort(inside.begin(), inside.end());
        for (const auto& [t, m] : inside) poly.push_back(m);
      }
    }
    const std::unordered_set<std::int32_t> refused = take_moves(moves);
    std::unordered_map<std::uint64_t, int> uses;
    for (const Face& f : faces_)
      for (int k = 0; k < corners(f); ++k) ++uses[edge_key(f[std::size_t(k)], f[std::size_t((k + 1) % corners(f))])];
    mesh_.faces.clear();
    for (std::size_t g = 0; g < faces_.size(); ++g) {
      const Face& f = faces_[g];
      std::vector<std::int32_t>& poly = polys[g];
      poly.erase(std::remove_if(poly.begin(), poly.end(),
                                [&](std::int32_t v) { return refused.count(v) > 0 && std::find(f.begin(), f.end(), v) == f.end(); }),
                 poly.end());
      // Put into one of its edges, not one of its own corners (the wall's foot node).
      const bool crossed = std::any_of(poly.begin(), poly.end(), [&](std::int32_t v) {
        return std::find(f.begin(), f.end(), v) == f.end() && crossing_node(crossing, v);
      });
      std::vector<Face> split = crossed ? split_along(mesh_, poly, [&](std::int32_t v) { return on_line_[std::size_t(v)] != 0; })
                                        : split_polygon(mesh_, poly);
      if (corners(f) == 4 && poly.size() == 5 && !crossed) split_at_rim(f, poly, uses, split);
      if (split.empty()) {
        mesh_.faces.push_back(f);  // too many nodes on its edges: left as it was
        continue;
      }
      r_.inserted += int(poly.size()) - corners(f);
      r_.crossed += crossed;
      mesh_.faces.insert(mesh_.faces.end(), split.begin(), split.end());
    }
  }

  // Where one sheet's element runs across another's line (a floor quad across a wall's foot at
  // a corner of three lines), the wall's nodes there join nothing. Such a node of a line, left
  // unmerged on its own sheet's rim, goes into the crossing edge (edge key -> node) where both
  // elements at that edge then split along the line (the new diagonal from the node to a node
  // of the line: the wall's foot an edge of the floor).
  std::unordered_map<std::uint64_t, std::int32_t> crossings(const std::vector<std::int32_t>& near) const {
    std::unordered_map<std::uint64_t, std::vector<std::size_t>> at;
    for (std::size_t g = 0; g < faces_.size(); ++g)
      for (int k = 0; k < corners(faces_[g]); ++k) at[edge_key(faces_[g][std::size_t(k)], faces_[g][std::size_t((k + 1) % corners(faces_[g]))])].push_back(g);
    // Inner edges with no end on a line, by the voxel-sized cell of their middle.
    const auto cell_of = [&](const glm::dvec3& p) {
      const glm::ivec3 c(glm::floor(p / size_));
      return (std::uint64_t(std::uint32_t(c.x) & 0x1fffff) << 42) | (std::uint64_t(std::uint32_t(c.y) & 0x1fffff) << 21) | (std::uint32_t(c.z) & 0x1fffff);
    };
    std::unordered_map<std::uint64_t, std::vector<std::uint64_t>> cells;
    for (const auto& [e, fs] : at) {
      const auto u = std::int32_t(e >> 32), w = std::int32_t(e & 0xffffffffu);
      if (fs.size() == 2 && !on_line_[std::size_t(u)] && !on_line_[std::size_t(w)])
        cells[cell_of(0.5 * (mesh_.nodes[std::size_t(u)] + mesh_.nodes[std::size_t(w)]))].push_back(e);
    }
    std::unordered_map<std::uint64_t, std::int32_t> out;
    for (std::int32_t m : near) {
      if (!on_line_[std::size_t(m)] || !on_boundary_[std::size_t(m)]) continue;
      const glm::dvec3 p = mesh_.nodes[std::size_t(m)];
      std::optional<std::uint64_t> found;
      for (int dx = -1; dx <= 1 && !found; ++dx)
        for (int dy = -1; dy <= 1 && !found; ++dy)
          for (int dz = -1; dz <= 1 && !found; ++dz) {
            const auto it = cells.find(cell_of(p + size_ * glm::dvec3(dx, dy, dz)));
            if (it == cells.end()) continue;
            for (std::uint64_t e : it->second) {
              const auto u = std::int32_t(e >> 32), w = std::int32_t(e & 0xffffffffu);
              if (out.count(e) || faces_sheet_[at.at(e)[0]] == sheet_of_[std::size_t(m)]) continue;
              const glm::dvec3 a = mesh_.nodes[std::size_t(u)], b = mesh_.nodes[std::size_t(w)];
              const double t = glm::dot(p - a, b - a) / std::max(glm::dot(b - a, b - a), 1e-300);
              if (t > 0.1 && t < 0.9 && glm::length(a + t * (b - a) - p) <= 0.2 * size_) {
                found = e;
                break;
              }
            }
          }
      if (!found) continue;
      // Both elements split along the line: each has a node of the line to join m to.
      bool splits = true;
      for (std::size_t g : at.at(*found)) {
        std::vector<std::int32_t> poly;
        const Face& f = faces_[g];
        for (int k = 0; k < corners(f); ++k) {
          poly.push_back(f[std::size_t(k)]);
          if (edge_key(f[std::size_t(k)], f[std::size_t((k + 1) % corners(f))]) == *found) poly.push_back(m);
        }
        splits = splits && !split_along(mesh_, poly, [&](std::int32_t v) { return on_line_[std::size_t(v)] != 0; }).empty();
      }
      if (splits) out[*found] = m;
    }
    return out;
  }

  static bool crossing_node(const std::unordered_map<std::uint64_t, std::int32_t>& crossing, std::int32_t v) {
    return std::any_of(crossing.begin(), crossing.end(), [&](const auto& c) { return c.second == v; });
  }

  // A quad with one node put into an edge is a quad and a triangle; where its opposite edge is
  // on the rim a node there, as far along, makes it two quads, if they are no worse shaped.
  void split_at_rim(const Face& f, const std::vector<std::int32_t>& poly, const std::unordered_map<std::uint64_t, int>& uses,
                    std::vector<Face>& split) {
    int k = 0;
    while (k < 4 && poly[std::size_t(k + 1)] == f[std::size_t(k + 1) % 4]) ++k;  // poly[k + 1] is the node put in, on edge k
    if (k >= 4) return;
    const std::int32_t a = f[std::size_t(k)], b = f[std::size_t((k + 1) % 4)], c = f[std::size_t((k + 2) % 4)], d = f[std::size_t((k + 3) % 4)];
    const auto it = uses.find(edge_key(c, d));
    if (it == uses.end() || it->second != 1) return;
    const std::int32_t m = poly[std::size_t(k + 1)];
    const glm::dvec3 pa = mesh_.nodes[std::size_t(a)], pb = mesh_.nodes[std::size_t(b)];
    const double t = glm::dot(mesh_.nodes[std::size_t(m)] - pa, pb - pa) / glm::dot(pb - pa, pb - pa);
    const auto n = std::int32_t(mesh_.nodes.size());
    mesh_.nodes.push_back(glm::mix(mesh_.nodes[std::size_t(d)], mesh_.nodes[std::size_t(c)], t));
    const std::vector<Face> quads{{a, m, n, d}, {m, b, c, n}};
    const auto worst = [&](const std::vector<Face>& fs) {
      double w = 1e300;
      for (const Face& x : fs) w = std::min(w, shape_score(mesh_, x));
      return w;
    };
    if (!split.empty() && worst(quads) < std::min(30.0, worst(split))) {
      mesh_.nodes.pop_back();
      return;
    }
    split = quads;
    ++r_.rim_splits;
  }

  // Moves the nodes where the elements at them stay within 30..150 degrees or get no worse;
  // returns those that stay where they were.
  std::unordered_set<std::int32_t> take_moves(const std::unordered_map<std::int32_t, glm::dvec3>& moves) {
    std::unordered_map<std::int32_t, std::vector<std::size_t>> faces_at;
    for (const auto& [m, p] : moves) faces_at[m];
    for (std::size_t g = 0; g < faces_.size(); ++g)
      for (int k = 0; k < corners(faces_[g]); ++k)
        if (auto it = faces_at.find(faces_[g][std::size_t(k)]); it != faces_at.end()) it->second.push_back(g);
    std::unordered_set<std::int32_t> refused;
    for (const auto& [m, p] : moves) {
      const auto worst = [&] {
        double w = 1e300;
        for (std::size_t g : faces_at[m]) w = std::min(w, shape_score(mesh_, faces_[g]));
        return w;
      };
      const double before = worst();
      const glm::dvec3 was = mesh_.nodes[std::size_t(m)];
      mesh_.nodes[std::size_t(m)] = p;
      if (const double after = worst(); after < 30 && after < before - 1) mesh_.nodes[std::size_t(m)] = was, refused.insert(m);
    }
    return refused;
  }

  QuadMesh& mesh_;
  std::span<const int> face_sheet_;
  const SegmentGrid grid_;
  const double size_;
  std::vector<int> sheet_of_;
  std::vector<char> on_boundary_, on_line_;
  std::unordered_set<std::uint64_t> edges_;
  std::vector<std::int32_t> target_;  // each node, or the node of another sheet it merged with
  std::vector<Face> faces_;           // after the merge
  std::vector<int> faces_sheet_;
  StitchResult r_;
};

}  // namespace

StitchResult stitch_sheets(QuadMesh& mesh, std::span<const int> face_sheet, std::span<const std::array<glm::dvec3, 2>> lines, double size) {
  if (lines.empty() || mesh.faces.empty()) return {};
  return Stitcher(mesh, face_sheet, lines, size).run();
}

}  // namespace tessera::fe
