// Where the trim leaves the new mesh open inside the part: holes of a few nodes (T-joint lines or
// creases meeting at a box corner can cut a cube's pieces apart), closed by quads; notches where
// joined sheets meet the rim, filled by a triangle; slits across a neck narrower than a voxel,
// bridged by quads.
#include <algorithm>
#include <unordered_map>

#include "tessera/fe/quality/quality_metrics.hpp"
#include "tessera/fe/remesh/quad_adjust.hpp"
#include "tessera/fe/topology/topology.hpp"

namespace tessera::fe {

namespace {

// How far the worst angle of a face of `pieces` lies inside 30..150 degrees (negative: outside).
double worst_margin(const QuadMesh& mesh, const std::vector<std::array<std::int32_t, 4>>& pieces) {
  double worst = 1e9;
  for (const auto& f : pieces) {
    const auto P = [&](int k) { return mesh.nodes[std::size_t(f[std::size_t(k)])]; };
    const ElementQuality q = f[3] < 0 ? tria_quality({P(0), P(1), P(2)}) : quad_quality({P(0), P(1), P(2), P(3)});
    worst = std::min({worst, q.min_angle_deg - 30, 150 - q.max_angle_deg});
  }
  return worst;
}

// The loop's faces from corner `start`: quads fanning from it two edges at a time, a triangle last
// where the loop is odd. Oriented as the loop (which runs against the faces beside it).
std::vector<std::array<std::int32_t, 4>> pieces_of(const std::vector<std::int32_t>& loop, std::size_t start) {
  const std::size_t n = loop.size();
  const auto at = [&](std::size_t i) { return loop[(start + i) % n]; };
  std::vector<std::array<std::int32_t, 4>> out;
  std::size_t i = 1;
  for (; i + 2 < n; i += 2) out.push_back({at(0), at(i), at(i + 1), at(i + 2)});
  if (i + 1 < n) out.push_back({at(0), at(i), at(i + 1), -1});
  return out;
}

// The mesh's edges with how many faces use each, and its boundary: the half-edges a -> b, as the
// faces run, of the edges one face uses (in face order).
struct MeshRim {
  std::unordered_map<std::uint64_t, int> uses;
  std::vector<std::array<std::int32_t, 2>> half_edges;
  int uses_of(std::int32_t a, std::int32_t b) const {
    const auto it = uses.find(edge_key(a, b));
    return it == uses.end() ? 0 : it->second;
  }
};

MeshRim rim_of(const QuadMesh& mesh) {
  MeshRim r;
  for (const auto& f : mesh.faces) {
    const int n = f[3] < 0 ? 3 : 4;
    for (int k = 0; k < n; ++k) ++r.uses[edge_key(f[k], f[(k + 1) % n])];
  }
  for (const auto& f : mesh.faces) {
    const int n = f[3] < 0 ? 3 : 4;
    for (int k = 0; k < n; ++k)
      if (r.uses[edge_key(f[k], f[(k + 1) % n])] == 1) r.half_edges.push_back({f[k], f[(k + 1) % n]});
  }
  return r;
}

}  // namespace

int close_small_holes(QuadMesh& mesh, int max_nodes, const std::function<bool(std::span<const glm::dvec3>)>& is_hole) {
  // The hole's face runs against the boundary half-edges a -> b: b -> a.
  std::unordered_map<std::int32_t, std::int32_t> next;  // along the hole: b -> a
  std::unordered_map<std::int32_t, int> starts;         // boundary half-edges ending at a node
  for (const auto& [a, b] : rim_of(mesh).half_edges) next[b] = a, ++starts[b];
  std::unordered_map<std::int32_t, char> done;
  int closed = 0;
  for (const auto& [first, unused] : next) {
    (void)unused;
    if (done.count(first)) continue;
    std::vector<std::int32_t> loop;
    bool simple = true;
    for (std::int32_t v = first;;) {
      if (starts[v] != 1) simple = false;  // two boundary edges leave the node: which loop is ambiguous
      loop.push_back(v), done[v] = 1;
      const auto it = next.find(v);
      if (it == next.end()) { simple = false; break; }
      v = it->second;
      if (v == first) break;
      if (done.count(v) || int(loop.size()) > max_nodes) { simple = false; break; }
    }
    if (!simple || loop.size() < 3 || int(loop.size()) > max_nodes) continue;
    std::vector<glm::dvec3> points;
    for (std::int32_t v : loop) points.push_back(mesh.nodes[std::size_t(v)]);
    if (!is_hole(points)) continue;
    std::vector<std::array<std::int32_t, 4>> best;
    double best_margin = -1e9;
    for (std::size_t s = 0; s < loop.size(); ++s) {
      auto pieces = pieces_of(loop, s);
      const double m = worst_margin(mesh, pieces);
      if (m > best_margin) best_margin = m, best = std::move(pieces);
    }
    mesh.faces.insert(mesh.faces.end(), best.begin(), best.end());
    ++closed;
  }
  return closed;
}

int fill_rim_notches(QuadMesh& mesh, const std::function<bool(const glm::dvec3&, const glm::dvec3&, const glm::dvec3&)>& is_notch) {
  const MeshRim rim = rim_of(mesh);
  // Along the boundary as the faces run: into[b] = a for a face edge a -> b, out[b] = c for b -> c.
  std::unordered_map<std::int32_t, std::int32_t> into, out;
  std::unordered_map<std::int32_t, int> count;
  for (const auto& [a, b] : rim.half_edges) out[a] = b, into[b] = a, ++count[a], ++count[b];
  std::unordered_map<std::int32_t, char> used;  // a node of a notch filled: its neighbours' notches wait
  int filled = 0;
  for (const auto& [b, a] : into) {
    if (count[b] != 2 || !out.count(b) || used.count(b) || used.count(a)) continue;
    const std::int32_t c = out[b];
    if (c == a || used.count(c) || rim.uses_of(a, c) > 0) continue;  // a and c joined already
    if (!is_notch(mesh.nodes[std::size_t(a)], mesh.nodes[std::size_t(b)], mesh.nodes[std::size_t(c)])) continue;
    mesh.faces.push_back({b, a, c, -1});  // against the faces beside it: b -> a and c -> b
    used[a] = used[b] = used[c] = 1;
    ++filled;
  }
  return filled;
}

namespace {

using SlitTest = std::function<bool(const glm::dvec3&, const glm::dvec3&, const glm::dvec3&, const glm::dvec3&)>;

// One pass of bridge_rim_slits: the quads it adds share no node.
int bridge_slits_once(QuadMesh& mesh, double reach, const SlitTest& is_slit) {
  const MeshRim edges = rim_of(mesh);
  const std::vector<std::array<std::int32_t, 2>>& rim = edges.half_edges;
  if (!(reach > 0) || rim.size() < 2) return 0;
  // Half-edges by the cell of their first node, cells `reach` wide.
  const auto cell = [&](const glm::dvec3& p) {
    const glm::ivec3 c(glm::floor(p / reach));
    return (std::uint64_t(std::uint32_t(c.x) & 0x1fffff) << 42) | (std::uint64_t(std::uint32_t(c.y) & 0x1fffff) << 21) |
           (std::uint64_t(std::uint32_t(c.z) & 0x1fffff));
  };
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> by_cell;
  for (std::size_t e = 0; e < rim.size(); ++e) by_cell[cell(mesh.nodes[std::size_t(rim[e][0])])].push_back(e);
  std::unordered_map<std::int32_t, char> used;
  int bridged = 0;
  for (std::size_t e = 0; e < rim.size(); ++e) {
    const auto [a, b] = rim[e];
    if (used.count(a) || used.count(b)) continue;
    const glm::dvec3 pa = mesh.nodes[std::size_t(a)], pb = mesh.nodes[std::size_t(b)];
    const glm::ivec3 cb(glm::floor(pb / reach));
    std::int32_t best_c = -1, best_d = -1;
    double best = 1e300;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto it = by_cell.find(cell(reach * (glm::dvec3(cb + glm::ivec3(dx, dy, dz)) + 0.5)));
          if (it == by_cell.end()) continue;
          for (std::size_t g : it->second) {
            const auto [c, d] = rim[g];
            if (c == a || c == b || d == a || d == b || used.count(c) || used.count(d)) continue;
            const glm::dvec3 pc = mesh.nodes[std::size_t(c)], pd = mesh.nodes[std::size_t(d)];
            const double span = glm::length(pb - pc) + glm::length(pa - pd);
            if (glm::length(pb - pc) > reach || glm::length(pa - pd) > reach || span >= best) continue;
            // A pair already joined by an edge along the slit's end (its bottom) shares it; not
            // across the inside of the mesh.
            const int ad = edges.uses_of(a, d), bc = edges.uses_of(b, c);
            if (ad > 1 || bc > 1 || (ad && bc)) continue;
            if (!is_slit(pb, pa, pd, pc)) continue;
            best = span, best_c = c, best_d = d;
          }
        }
    if (best_c < 0) continue;
    mesh.faces.push_back({b, a, best_d, best_c});  // runs b -> a and d -> c, against the faces beside it
    used[a] = used[b] = used[best_c] = used[best_d] = 1;
    ++bridged;
  }
  return bridged;
}

}  // namespace

int bridge_rim_slits(QuadMesh& mesh, double reach, const SlitTest& is_slit) {
  // A slit deeper than one element takes a quad a pass, from either end.
  int bridged = 0;
  for (int pass = 0; pass < 4; ++pass) {
    const int n = bridge_slits_once(mesh, reach, is_slit);
    if (n == 0) break;
    bridged += n;
  }
  return bridged;
}

}  // namespace tessera::fe
