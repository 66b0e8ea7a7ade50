// Holes of a few nodes the remesh leaves inside the part (where T-joint lines or creases meet at
// a box corner the trim can cut a cube's pieces apart): their loops closed by quads.
#include <algorithm>
#include <unordered_map>

#include "tessera/fe/quality/quality_metrics.hpp"
#include "tessera/fe/remesh/quad_adjust.hpp"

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

}  // namespace

int close_small_holes(QuadMesh& mesh, int max_nodes, const std::function<bool(std::span<const glm::dvec3>)>& is_hole) {
  // Boundary half-edges a -> b (of one face, its edge used once); the hole's face runs b -> a.
  std::unordered_map<std::uint64_t, int> uses;
  const auto key = [](std::int32_t a, std::int32_t b) { return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b); };
  for (const auto& f : mesh.faces) {
    const int n = f[3] < 0 ? 3 : 4;
    for (int k = 0; k < n; ++k) ++uses[key(std::min(f[k], f[(k + 1) % n]), std::max(f[k], f[(k + 1) % n]))];
  }
  std::unordered_map<std::int32_t, std::int32_t> next;  // along the hole: b -> a
  std::unordered_map<std::int32_t, int> starts;         // boundary half-edges ending at a node
  for (const auto& f : mesh.faces) {
    const int n = f[3] < 0 ? 3 : 4;
    for (int k = 0; k < n; ++k) {
      const std::int32_t a = f[k], b = f[(k + 1) % n];
      if (uses[key(std::min(a, b), std::max(a, b))] != 1) continue;
      next[b] = a, ++starts[b];
    }
  }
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
  std::unordered_map<std::uint64_t, int> uses;
  const auto key = [](std::int32_t a, std::int32_t b) { return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b); };
  for (const auto& f : mesh.faces) {
    const int n = f[3] < 0 ? 3 : 4;
    for (int k = 0; k < n; ++k) ++uses[key(std::min(f[k], f[(k + 1) % n]), std::max(f[k], f[(k + 1) % n]))];
  }
  // Along the boundary as the faces run: into[b] = a for a face edge a -> b, out[b] = c for b -> c.
  std::unordered_map<std::int32_t, std::int32_t> into, out;
  std::unordered_map<std::int32_t, int> count;
  for (const auto& f : mesh.faces) {
    const int n = f[3] < 0 ? 3 : 4;
    for (int k = 0; k < n; ++k) {
      const std::int32_t a = f[k], b = f[(k + 1) % n];
      if (uses[key(std::min(a, b), std::max(a, b))] != 1) continue;
      out[a] = b, into[b] = a, ++count[a], ++count[b];
    }
  }
  std::unordered_map<std::int32_t, char> used;  // a node of a notch filled: its neighbours' notches wait
  int filled = 0;
  for (const auto& [b, a] : into) {
    if (count[b] != 2 || !out.count(b) || used.count(b) || used.count(a)) continue;
    const std::int32_t c = out[b];
    if (c == a || used.count(c) || uses.count(key(std::min(a, c), std::max(a, c)))) continue;  // a and c joined already
    if (!is_notch(mesh.nodes[std::size_t(a)], mesh.nodes[std::size_t(b)], mesh.nodes[std::size_t(c)])) continue;
    mesh.faces.push_back({b, a, c, -1});  // against the faces beside it: b -> a and c -> b
    used[a] = used[b] = used[c] = 1;
    ++filled;
  }
  return filled;
}

}  // namespace tessera::fe
