// A triangle left alone (none within reach to pair with, or an odd number of them: a mesh of
// quads has an even number of boundary edges) pairs with the rim instead: the strip of quads
// between one of its edges and a boundary edge is split down the middle, which gives the
// triangle a fourth node and the rim one node more. The shape repair then moves the new node
// off the triangle's old edge. The strip may cross the foot of a flange one element high
// standing on the sheet (a T-joint line): the flange's element there is split in two as well,
// from the node on its foot to one on its top, its own rim.
#include <algorithm>
#include <map>
#include <optional>

#include "shape_mender.hpp"
#include "tessera/fe/remesh/quad_adjust.hpp"

namespace tessera::fe {

namespace {

using Face = std::array<std::int32_t, 4>;
using Edge = std::pair<std::int32_t, std::int32_t>;

Edge key(std::int32_t a, std::int32_t b) { return {std::min(a, b), std::max(a, b)}; }

std::map<Edge, std::vector<int>> faces_at_edges(const QuadMesh& mesh) {
  std::map<Edge, std::vector<int>> at;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const int n = corner_count(mesh.faces[f]);
    for (int k = 0; k < n; ++k) at[key(mesh.faces[f][std::size_t(k)], mesh.faces[f][std::size_t((k + 1) % n)])].push_back(int(f));
  }
  return at;
}

// Position of edge (a, b) in face f (k: the edge from corner k to k + 1), or -1.
int edge_in(const Face& f, const Edge& e) {
  const int n = corner_count(f);
  for (int k = 0; k < n; ++k)
    if (key(f[std::size_t(k)], f[std::size_t((k + 1) % n)]) == e) return k;
  return -1;
}

struct Strip {
  int entry = -1;          // the triangle's edge (corner index) the strip leaves from
  std::vector<int> quads;  // crossed in order
  // Flange elements split with the strip: (crossing, face), crossing i the edge into quads[i].
  std::vector<std::pair<std::size_t, int>> flanges;
  int end = -1;  // the triangle the strip ends at, or -1: it ends at the rim
};

glm::dvec3 normal_of(const QuadMesh& mesh, const Face& f) {
  const glm::dvec3 n = mend::newell_normal(mesh, f);
  return glm::length(n) > 0 ? glm::normalize(n) : n;
}

// Across edge e of face `from`: the face the strip goes on into, and the flange quads standing
// on e, each with its opposite edge on the rim. False where e is the rim or is not so crossed.
bool cross(const QuadMesh& mesh, const std::map<Edge, std::vector<int>>& at, const Edge& e, int from, int& next, std::vector<int>& flanges) {
  const std::vector<int>& fs = at.at(e);
  next = -1, flanges.clear();
  if (fs.size() < 2) return false;
  if (fs.size() == 2) return next = fs[0] == from ? fs[1] : fs[0], true;
  // A T-joint line: the sheet goes on in the face most nearly in from's plane.
  const glm::dvec3 n = normal_of(mesh, mesh.faces[std::size_t(from)]);
  double best = -1;
  for (int g : fs)
    if (g != from && std::abs(glm::dot(n, normal_of(mesh, mesh.faces[std::size_t(g)]))) > best)
      best = std::abs(glm::dot(n, normal_of(mesh, mesh.faces[std::size_t(g)]))), next = g;
  if (best < std::cos(glm::radians(30.0))) return false;
  for (int g : fs) {
    if (g == from || g == next) continue;
    const Face& q = mesh.faces[std::size_t(g)];
    const int in = edge_in(q, e);
    if (corner_count(q) != 4 || in < 0 || at.at(key(q[std::size_t((in + 2) % 4)], q[std::size_t((in + 3) % 4)])).size() != 1) return false;
    flanges.push_back(g);
  }
  return true;
}

// The shortest strip of quads (at most `max_quads`) from an edge of triangle t to the rim or to
// another triangle: into the quad across the edge, out through its opposite edge, until that
// edge is a boundary edge or the element beyond it a triangle.
std::optional<Strip> strip_to_rim(const QuadMesh& mesh, const std::map<Edge, std::vector<int>>& at, int t, int max_quads) {
  std::optional<Strip> best;
  const Face& tri = mesh.faces[std::size_t(t)];
  for (int k = 0; k < 3; ++k) {
    Edge e = key(tri[std::size_t(k)], tri[std::size_t((k + 1) % 3)]);
    int from = t, next = -1;
    Strip s{k, {}, {}, -1};
    std::vector<int> flanges;
    while (int(s.quads.size()) < max_quads) {
      if (!cross(mesh, at, e, from, next, flanges)) break;  // the rim (only where a quad was crossed), or a joint not so crossed
      const Face& q = mesh.faces[std::size_t(next)];
      // Each element split once: no flange also crossed by the strip.
      const auto split = [&](int g) {
        return g == t || std::find(s.quads.begin(), s.quads.end(), g) != s.quads.end() ||
               std::any_of(s.flanges.begin(), s.flanges.end(), [&](const auto& x) { return x.second == g; });
      };
      if (split(next) || std::any_of(flanges.begin(), flanges.end(), split) || std::find(flanges.begin(), flanges.end(), next) != flanges.end()) break;
      for (int g : flanges) s.flanges.emplace_back(s.quads.size(), g);
      if (corner_count(q) == 3) {  // another triangle: the strip pairs the two (a neighbour pairs without one)
        if (s.quads.empty()) break;
        s.end = next;
        if (!best || s.quads.size() < best->quads.size()) best = s;
        break;
      }
      s.quads.push_back(next);
      const int in = edge_in(q, e);
      e = key(q[std::size_t((in + 2) % 4)], q[std::size_t((in + 3) % 4)]);
      from = next;
      if (at.at(e).size() == 1) {
        if (!best || s.quads.size() < best->quads.size()) best = s;
        break;
      }
    }
  }
  return best;
}

}  // namespace

bool pair_triangle_with_rim(QuadMesh& mesh, int t, int max_quads) {
  if (t < 0 || std::size_t(t) >= mesh.faces.size() || corner_count(mesh.faces[std::size_t(t)]) != 3) return false;
  const std::optional<Strip> s = strip_to_rim(mesh, faces_at_edges(mesh), t, max_quads);
  if (!s) return false;
  // A node in the middle of every edge crossed, the triangle's first.
  const auto middle = [&](std::int32_t a, std::int32_t b) {
    mesh.nodes.push_back(0.5 * (mesh.nodes[std::size_t(a)] + mesh.nodes[std::size_t(b)]));
    return std::int32_t(mesh.nodes.size() - 1);
  };
  const Face tri = mesh.faces[std::size_t(t)];
  const int k = s->entry;
  Edge e = key(tri[std::size_t(k)], tri[std::size_t((k + 1) % 3)]);
  std::int32_t m = middle(e.first, e.second);
  mesh.faces[std::size_t(t)] = {tri[std::size_t(k)], m, tri[std::size_t((k + 1) % 3)], tri[std::size_t((k + 2) % 3)]};
  for (std::size_t i = 0; i <= s->quads.size(); ++i) {
    // A flange on the edge crossed: its foot gets node m, its top a node as far along.
    for (const auto& [crossing, g] : s->flanges) {
      if (crossing != i) continue;
      const Face f = mesh.faces[std::size_t(g)];
      const int in = edge_in(f, e);
      const auto c = [&](int j) { return f[std::size_t((in + j) % 4)]; };
      const double along = glm::length(mesh.nodes[std::size_t(m)] - mesh.nodes[std::size_t(c(0))]) /
                           std::max(glm::length(mesh.nodes[std::size_t(c(1))] - mesh.nodes[std::size_t(c(0))]), 1e-300);
      mesh.nodes.push_back(glm::mix(mesh.nodes[std::size_t(c(3))], mesh.nodes[std::size_t(c(2))], along));
      const auto top = std::int32_t(mesh.nodes.size() - 1);
      mesh.faces[std::size_t(g)] = {c(0), m, top, c(3)};
      mesh.faces.push_back({m, c(1), c(2), top});
    }
    if (i == s->quads.size()) break;
    const int qi = s->quads[i];
    const Face q = mesh.faces[std::size_t(qi)];
    const int in = edge_in(q, e);
    const auto c = [&](int j) { return q[std::size_t((in + j) % 4)]; };
    const std::int32_t out = middle(c(2), c(3));
    // Corners c0 c1 (entry edge), c2 c3 (exit edge): halves c0 m out c3 and m c1 c2 out.
    mesh.faces[std::size_t(qi)] = {c(0), m, out, c(3)};
    mesh.faces.push_back({m, c(1), c(2), out});
    e = key(c(2), c(3));
    m = out;
  }
  if (s->end >= 0) {  // the other triangle takes the last node and is a quad
    const Face f = mesh.faces[std::size_t(s->end)];
    const int in = edge_in(f, e);
    mesh.faces[std::size_t(s->end)] = {f[std::size_t(in)], m, f[std::size_t((in + 1) % 3)], f[std::size_t((in + 2) % 3)]};
  }
  return true;
}

std::vector<int> triangles_with_strip_to_rim(const QuadMesh& mesh, int max_quads) {
  const std::map<Edge, std::vector<int>> at = faces_at_edges(mesh);
  std::vector<int> out;
  for (std::size_t t = 0; t < mesh.faces.size(); ++t)
    if (corner_count(mesh.faces[t]) == 3 && strip_to_rim(mesh, at, int(t), max_quads)) out.push_back(int(t));
  return out;
}

int pair_triangles_with_rim(QuadMesh& mesh, int max_quads) {
  int paired = 0;
  // Faces keep their indices (the split halves are appended), so one pass sees every triangle.
  const std::size_t faces = mesh.faces.size();
  for (std::size_t t = 0; t < faces; ++t) paired += pair_triangle_with_rim(mesh, int(t), max_quads) ? 1 : 0;
  return paired;
}

}  // namespace tessera::fe
