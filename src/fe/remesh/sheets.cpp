#include "tessera/fe/remesh/sheets.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "segment_grid.hpp"
#include "tessera/fe/quality/quality_metrics.hpp"
#include "tessera/fe/remesh/quad_adjust.hpp"

namespace tessera::fe {

namespace {

using Face = std::array<std::int32_t, 4>;

int find_root(std::vector<int>& parent, int i) {
  while (parent[std::size_t(i)] != i) i = parent[std::size_t(i)] = parent[std::size_t(parent[std::size_t(i)])];
  return i;
}

// The unit direction from edge a-b into the element with centroid c, across the edge.
glm::dvec3 direction_into(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 e = b - a;
  const double l2 = glm::dot(e, e);
  glm::dvec3 d = c - a;
  if (l2 > 0) d -= glm::dot(d, e) / l2 * e;
  const double l = glm::length(d);
  return l > 0 ? d / l : glm::dvec3(0.0);
}

int corners(const Face& f) { return f[3] < 0 ? 3 : 4; }

double shape_score(const QuadMesh& mesh, const Face& f) {
  const auto p = [&](int k) { return mesh.nodes[std::size_t(f[std::size_t(k)])]; };
  const ElementQuality q = corners(f) == 3 ? tria_quality({p(0), p(1), p(2)}) : quad_quality({p(0), p(1), p(2), p(3)});
  return std::min(q.min_angle_deg, 180 - q.max_angle_deg);
}

// The polygon `poly` (3..6 corners) as one or two elements, the split whose worse element is
// best; empty when it has more corners.
std::vector<Face> split_polygon(const QuadMesh& mesh, const std::vector<std::int32_t>& poly) {
  const int n = int(poly.size());
  if (n == 3) return {{poly[0], poly[1], poly[2], -1}};
  if (n == 4) return {{poly[0], poly[1], poly[2], poly[3]}};
  if (n > 6) return {};
  std::vector<Face> best;
  double best_score = -1e300;
  for (int i = 0; i < n; ++i) {
    // n = 5: a quad i..i+3 and a triangle i+3..i; n = 6: quads i..i+3 and i+3..i.
    Face a{-1, -1, -1, -1}, b{-1, -1, -1, -1};
    for (int k = 0; k < 4; ++k) a[std::size_t(k)] = poly[std::size_t((i + k) % n)];
    for (int k = 0; k < n - 2; ++k) b[std::size_t(k)] = poly[std::size_t((i + 3 + k) % n)];
    const double s = std::min(shape_score(mesh, a), shape_score(mesh, b));
    if (s > best_score) best_score = s, best = {a, b};
  }
  return best;
}

}  // namespace

double part_voxel_size(const FeModel& model, std::span<const std::int32_t> shells, const VolumeParams& params) {
  if (params.voxel_size) return *params.voxel_size;
  std::vector<double> lengths;  // of distinct edges, as the volume counts them
  std::set<std::pair<std::int32_t, std::int32_t>> seen;
  glm::dvec3 lo(1e300), hi(-1e300);
  for (std::int32_t sh : shells) {
    const auto c = model.shell_corners(std::size_t(sh));
    const int n = model.shell_corner_count(std::size_t(sh));
    for (int k = 0; k < n; ++k) {
      const glm::dvec3 p = model.node_position(std::size_t(c[k]));
      lo = glm::min(lo, p), hi = glm::max(hi, p);
      if (!seen.insert({std::min(c[k], c[(k + 1) % n]), std::max(c[k], c[(k + 1) % n])}).second) continue;
      const double l = glm::length(p - model.node_position(std::size_t(c[(k + 1) % n])));
      if (l > 0 && std::isfinite(l)) lengths.push_back(l);
    }
  }
  if (lengths.empty()) return 0;
  if (params.size_from == VoxelSizeFrom::shortest_edge) {
    const glm::dvec3 size = hi - lo;
    return std::max(*std::min_element(lengths.begin(), lengths.end()), std::max({size.x, size.y, size.z}) / 2048);
  }
  const auto mid = lengths.begin() + std::ptrdiff_t(lengths.size() / 2);
  std::nth_element(lengths.begin(), mid, lengths.end());
  return *mid;
}

SheetSplit split_sheets(const FeModel& model, std::span<const std::int32_t> shells) {
  SheetSplit out;
  std::map<std::pair<std::int32_t, std::int32_t>, std::vector<int>> at_edge;  // edge -> positions in shells
  std::vector<glm::dvec3> centroid(shells.size(), glm::dvec3(0.0));
  for (std::size_t i = 0; i < shells.size(); ++i) {
    const auto c = model.shell_corners(std::size_t(shells[i]));
    const int n = model.shell_corner_count(std::size_t(shells[i]));
    for (int k = 0; k < n; ++k) {
      centroid[i] += model.node_position(std::size_t(c[k])) / double(n);
      const std::int32_t a = c[k], b = c[(k + 1) % n];
      auto& list = at_edge[{std::min(a, b), std::max(a, b)}];
      if (std::find(list.begin(), list.end(), int(i)) == list.end()) list.push_back(int(i));
    }
  }
  std::vector<int> parent(shells.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto unite = [&](int a, int b) { parent[std::size_t(find_root(parent, a))] = find_root(parent, b); };
  constexpr double kStraight = -0.5;  // cos 120 deg: within 60 degrees of straight on
  for (const auto& [e, list] : at_edge) {
    if (list.size() == 2) unite(list[0], list[1]);
    if (list.size() < 3) continue;
    const glm::dvec3 a = model.node_position(std::size_t(e.first)), b = model.node_position(std::size_t(e.second));
    out.t_joint_lines.push_back({a, b});
    std::vector<glm::dvec3> dir;
    for (int i : list) dir.push_back(direction_into(a, b, centroid[std::size_t(i)]));
    std::vector<std::tuple<double, int, int>> pairs;
    for (std::size_t i = 0; i < list.size(); ++i)
      for (std::size_t j = i + 1; j < list.size(); ++j)
        if (const double d = glm::dot(dir[i], dir[j]); d < kStraight) pairs.emplace_back(d, int(i), int(j));
    std::sort(pairs.begin(), pairs.end());
    std::vector<char> taken(list.size(), 0);
    for (const auto& [d, i, j] : pairs)
      if (!taken[std::size_t(i)] && !taken[std::size_t(j)]) taken[std::size_t(i)] = taken[std::size_t(j)] = 1, unite(list[std::size_t(i)], list[std::size_t(j)]);
  }
  std::map<int, std::size_t> sheet_of_root;
  for (std::size_t i = 0; i < shells.size(); ++i) {
    const int root = find_root(parent, int(i));
    const auto [it, fresh] = sheet_of_root.emplace(root, out.sheets.size());
    if (fresh) out.sheets.emplace_back();
    out.sheets[it->second].push_back(shells[i]);
  }
  return out;
}

StitchResult stitch_sheets(QuadMesh& mesh, std::span<const int> face_sheet, std::span<const std::array<glm::dvec3, 2>> lines, double size) {
  StitchResult r;
  if (lines.empty() || mesh.faces.empty()) return r;
  const SegmentGrid grid(std::vector<std::array<glm::dvec3, 2>>(lines.begin(), lines.end()));
  const std::size_t n = mesh.nodes.size();
  std::vector<int> sheet_of(n, -1);
  std::unordered_map<std::uint64_t, int> uses;
  const auto key = [](std::int32_t a, std::int32_t b) {
    return (std::uint64_t(std::uint32_t(std::min(a, b))) << 32) | std::uint32_t(std::max(a, b));
  };
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    for (int k = 0; k < corners(mesh.faces[f]); ++k) {
      const std::int32_t v = mesh.faces[f][std::size_t(k)];
      sheet_of[std::size_t(v)] = face_sheet[f];
      ++uses[key(v, mesh.faces[f][std::size_t((k + 1) % corners(mesh.faces[f]))])];
    }
  std::unordered_set<std::uint64_t> edges;
  for (const auto& [e, count] : uses) edges.insert(e);
  std::vector<char> on_boundary(n, 0), on_line(n, 0);
  for (const auto& f : mesh.faces)
    for (int k = 0; k < corners(f); ++k)
      if (uses[key(f[std::size_t(k)], f[std::size_t((k + 1) % corners(f))])] == 1)
        on_boundary[std::size_t(f[std::size_t(k)])] = on_boundary[std::size_t(f[std::size_t((k + 1) % corners(f))])] = 1;
  for (std::size_t v = 0; v < n; ++v) on_line[v] = sheet_of[v] >= 0 && grid.closest(mesh.nodes[v], 0.05 * size);
  const int sheets = 1 + *std::max_element(face_sheet.begin(), face_sheet.end());
  std::vector<std::vector<std::int32_t>> line_nodes(static_cast<std::size_t>(sheets));
  std::vector<int> inner(static_cast<std::size_t>(sheets), 0);
  for (std::size_t v = 0; v < n; ++v)
    if (on_line[v]) {
      line_nodes[std::size_t(sheet_of[v])].push_back(std::int32_t(v));
      inner[std::size_t(sheet_of[v])] += !on_boundary[v];
    }
  // Sheets running on through a line (their nodes there inside them) set its nodes first.
  std::vector<int> order(static_cast<std::size_t>(sheets));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    if (inner[std::size_t(a)] != inner[std::size_t(b)]) return inner[std::size_t(a)] > inner[std::size_t(b)];
    return line_nodes[std::size_t(a)].size() > line_nodes[std::size_t(b)].size();
  });
  std::vector<std::int32_t> target(n);
  std::iota(target.begin(), target.end(), 0);
  std::vector<std::int32_t> anchors;
  const double reach = 0.6 * size;
  for (int s : order) {
    const auto& mine = line_nodes[std::size_t(s)];
    std::vector<std::tuple<double, std::int32_t, std::int32_t>> pairs;  // distance, node, anchor
    for (std::int32_t v : mine)
      for (std::int32_t a : anchors)
        if (const double d = glm::length(mesh.nodes[std::size_t(v)] - mesh.nodes[std::size_t(a)]); d < reach) pairs.emplace_back(d, v, a);
    std::sort(pairs.begin(), pairs.end());
    std::unordered_map<std::int32_t, std::int32_t> taken_by;  // anchor -> this sheet's node on it
    std::unordered_map<std::int32_t, char> node_done;
    for (const auto& [d, v, a] : pairs)
      if (!node_done[v] && !taken_by.count(a)) node_done[v] = 1, taken_by[a] = v, target[std::size_t(v)] = a;
    // A node left over close to a taken anchor collapses onto it where an edge joins it to the
    // node there (that edge along the line goes; a diagonal would fold its element); the rest
    // are nodes of the line the other sheets take in below.
    for (const auto& [d, v, a] : pairs)
      if (!node_done[v] && d < 0.25 * size && edges.count(key(v, taken_by[a]))) node_done[v] = 1, target[std::size_t(v)] = a;
    for (std::int32_t v : mine)
      if (!node_done[v]) anchors.push_back(v);
  }
  for (std::size_t v = 0; v < n; ++v) r.merged += target[v] != std::int32_t(v);
  std::vector<Face> faces;
  std::vector<int> faces_sheet;
  std::set<std::array<std::int32_t, 4>> seen;
  for (std::size_t g = 0; g < mesh.faces.size(); ++g) {
    const Face& f = mesh.faces[g];
    std::vector<std::int32_t> poly;
    for (int k = 0; k < corners(f); ++k) {
      const std::int32_t v = target[std::size_t(f[std::size_t(k)])];
      if (poly.empty() || poly.back() != v) poly.push_back(v);
    }
    while (poly.size() > 1 && poly.front() == poly.back()) poly.pop_back();
    std::array<std::int32_t, 4> sorted{-1, -1, -1, -1};
    std::copy_n(poly.begin(), std::min<std::size_t>(poly.size(), 4), sorted.begin());
    std::sort(sorted.begin(), sorted.end());
    const bool repeated = std::adjacent_find(sorted.begin() + (poly.size() == 3 ? 1 : 0), sorted.end()) != sorted.end();
    // Fewer than three corners, two opposite corners on one node, or an element twice: it goes.
    if (poly.size() < 3 || poly.size() > 4 || repeated || !seen.insert(sorted).second) {
      ++r.dropped;
      continue;
    }
    faces.push_back({poly[0], poly[1], poly[2], poly.size() > 3 ? poly[3] : -1});
    faces_sheet.push_back(face_sheet[g]);
  }
  // Nodes of a line inside another sheet's element edge along it go into that element; a node
  // of a sheet running on through the line that its snap left a little off it (within 0.35
  // size) goes onto the edge.
  std::vector<std::int32_t> near;
  for (std::size_t v = 0; v < n; ++v)
    if (target[v] == std::int32_t(v) && sheet_of[v] >= 0 && (on_line[v] || (!on_boundary[v] && grid.closest(mesh.nodes[v], 0.35 * size)))) near.push_back(std::int32_t(v));
  std::vector<std::vector<std::int32_t>> polys;
  std::unordered_map<std::int32_t, glm::dvec3> moves;
  for (std::size_t g = 0; g < faces.size(); ++g) {
    const Face& f = faces[g];
    std::vector<std::int32_t>& poly = polys.emplace_back();
    for (int k = 0; k < corners(f); ++k) {
      const std::int32_t u = f[std::size_t(k)], w = f[std::size_t((k + 1) % corners(f))];
      poly.push_back(u);
      if (!on_line[std::size_t(u)] || !on_line[std::size_t(w)]) continue;
      const glm::dvec3 a = mesh.nodes[std::size_t(u)], b = mesh.nodes[std::size_t(w)];
      const double l2 = glm::dot(b - a, b - a);
      if (!(l2 > 0)) continue;
      std::vector<std::pair<double, std::int32_t>> inside;
      for (std::int32_t m : near) {
        if (std::find(f.begin(), f.end(), m) != f.end() || sheet_of[std::size_t(m)] == faces_sheet[g]) continue;
        const glm::dvec3 p = mesh.nodes[std::size_t(m)];
        const double t = glm::dot(p - a, b - a) / l2;
        if (t > 0.02 && t < 0.98 && glm::length(a + t * (b - a) - p) < (on_line[std::size_t(m)] ? 0.1 : 0.35) * size) {
          inside.emplace_back(t, m);
          if (!on_line[std::size_t(m)]) moves[m] = a + t * (b - a);
        }
      }
      std::sort(inside.begin(), inside.end());
      for (const auto& [t, m] : inside) poly.push_back(m);
    }
  }
  // A move is taken where the elements at the node stay within 30..150 degrees or get no worse.
  std::unordered_map<std::int32_t, std::vector<std::size_t>> faces_at;
  for (const auto& [m, p] : moves) faces_at[m];
  for (std::size_t g = 0; g < faces.size(); ++g)
    for (int k = 0; k < corners(faces[g]); ++k)
      if (auto it = faces_at.find(faces[g][std::size_t(k)]); it != faces_at.end()) it->second.push_back(g);
  std::unordered_set<std::int32_t> refused;
  for (const auto& [m, p] : moves) {
    const auto worst = [&] {
      double w = 1e300;
      for (std::size_t g : faces_at[m]) w = std::min(w, shape_score(mesh, faces[g]));
      return w;
    };
    const double before = worst();
    const glm::dvec3 was = mesh.nodes[std::size_t(m)];
    mesh.nodes[std::size_t(m)] = p;
    if (const double after = worst(); after < 30 && after < before - 1) mesh.nodes[std::size_t(m)] = was, refused.insert(m);
  }
  for (std::size_t g = 0; g < faces.size(); ++g) {
    const Face& f = faces[g];
    auto& poly = polys[g];
    poly.erase(std::remove_if(poly.begin(), poly.end(),
                              [&](std::int32_t v) { return refused.count(v) > 0 && std::find(f.begin(), f.end(), v) == f.end(); }),
               poly.end());
  }
  mesh.faces.clear();
  for (std::size_t g = 0; g < faces.size(); ++g) {
    const std::vector<Face> split = split_polygon(mesh, polys[g]);
    if (split.empty()) {
      mesh.faces.push_back(faces[g]);  // too many nodes on its edges: left as it was
      continue;
    }
    r.inserted += int(polys[g].size()) - corners(faces[g]);
    mesh.faces.insert(mesh.faces.end(), split.begin(), split.end());
  }
  drop_unused_nodes(mesh);
  return r;
}

}  // namespace tessera::fe
