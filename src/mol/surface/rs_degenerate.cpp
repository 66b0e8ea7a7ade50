// Four or more atoms on one probe sphere (a probe in contact with all of them): the RS polygon is
// cut into triangles that do not overlap seen from the probe, and every pair that finds the vertex
// cuts it the same way: the convex hull of the atoms' contact directions round their mean, fanned
// from its lowest atom index. The diagonals are RS-edges whose two faces share the probe.
#include <algorithm>
#include <numeric>

#include "rs_internal.hpp"

namespace tessera::mol::rs {

const FaceRec* Degenerate::side_face(std::uint32_t a, std::uint32_t b) const {
  const std::size_t n = ring.size();
  for (std::size_t t = 0; t < n; ++t) {
    const std::uint32_t x = ring[t], y = ring[(t + 1) % n];
    if (!((x == a && y == b) || (x == b && y == a))) continue;
    // Side (ring[t], ring[t+1]) lies in fan triangle t − 1, clamped to the first and last.
    const std::size_t f = t == 0 ? 0 : t == n - 1 ? n - 3 : t - 1;
    return &faces[f];
  }
  return nullptr;
}

bool four_on_probe_sphere(const AtomTable& table, const std::array<std::uint32_t, 4>& q, const glm::dvec3& p) {
  // The distance of the fourth atom from a triple's probe differs from triple to triple (by the
  // triples' conditioning, 20× at adk frame 28): the smallest over the four is the measure.
  for (int omit = 0; omit < 4; ++omit) {
    std::array<std::uint32_t, 3> t{};
    for (int a = 0, w = 0; a < 4; ++a)
      if (a != omit) t[std::size_t(w++)] = q[std::size_t(a)];
    glm::dvec3 up, down;
    if (!triple_probes(table.spheres[t[0]], table.spheres[t[1]], table.spheres[t[2]], up, down)) continue;
    const glm::dvec3 probe = glm::dot(up - p, up - p) <= glm::dot(down - p, down - p) ? up : down;
    const Sphere& x = table.spheres[q[std::size_t(omit)]];
    const glm::dvec3 d = probe - x.c;
    if (std::abs(glm::dot(d, d) - x.s * x.s) < 8 * x.s * table.tol) return true;
  }
  return false;
}

Degenerate triangulate(const AtomTable& table, std::vector<std::uint32_t> atoms, const glm::dvec3& probe) {
  Degenerate d;
  d.atoms = std::move(atoms);
  const std::size_t n = d.atoms.size();
  std::vector<glm::dvec3> dir(n);
  glm::dvec3 mean(0.0);
  for (std::size_t a = 0; a < n; ++a) mean += dir[a] = glm::normalize(table.spheres[d.atoms[a]].c - probe);
  const double len = glm::length(mean);
  const glm::dvec3 w = len > 1e-12 ? mean / len : glm::dvec3(0, 0, 1);
  const glm::dvec3 u = glm::normalize(glm::cross(w, std::abs(w.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
  const glm::dvec3 v = glm::cross(w, u);
  // The polygon is the convex hull of the contact directions, seen from the probe (gnomonic
  // projection: great circles stay straight). An atom inside it (adk frame 28: a fourth atom
  // 1e-7 Å from the probe of three round it) is on the probe sphere only within the tolerance;
  // it is taken as just outside: its pairs' arcs at this vertex have both ends here and are
  // dropped (rs_pair.cpp), so it is no vertex of these faces.
  std::vector<glm::dvec2> at(n);
  for (std::size_t a = 0; a < n; ++a) at[a] = glm::dvec2(glm::dot(dir[a], u), glm::dot(dir[a], v)) / std::max(glm::dot(dir[a], w), 1e-12);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return at[a].x != at[b].x ? at[a].x < at[b].x : at[a].y != at[b].y ? at[a].y < at[b].y : a < b; });
  auto turn = [&](std::size_t o, std::size_t a, std::size_t b) {
    const glm::dvec2 p = at[a] - at[o], q = at[b] - at[o];
    return p.x * q.y - p.y * q.x;
  };
  std::vector<std::size_t> hull;  // counter-clockwise about w (Andrew's monotone chain)
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t base = hull.size();
    for (std::size_t o : order) {
      while (hull.size() >= base + 2 && turn(hull[hull.size() - 2], hull.back(), o) <= 0) hull.pop_back();
      hull.push_back(o);
    }
    hull.pop_back();
    std::reverse(order.begin(), order.end());
  }
  // Start the ring at its lowest atom (atoms is sorted: the lowest position).
  std::rotate(hull.begin(), std::min_element(hull.begin(), hull.end()), hull.end());
  for (auto o : hull) d.ring.push_back(d.atoms[o]);
  if (d.ring.size() < 3) return d;  // no polygon: side_face finds nothing, the closure check reports it
  auto face = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const Sphere &sa = table.spheres[a], &sb = table.spheres[b], &sc = table.spheres[c];
    const bool ccw = glm::dot(glm::cross(sb.c - sa.c, sc.c - sa.c), probe - sa.c) > 0;
    const FaceKey key = ccw ? oriented_key(a, b, c) : oriented_key(a, c, b);
    glm::dvec3 up, down;
    const auto& k = key.atoms;
    if (!triple_probes(table.spheres[k[0]], table.spheres[k[1]], table.spheres[k[2]], up, down)) up = down = probe;
    return FaceRec{key, key.side ? down : up};
  };
  const std::size_t m = d.ring.size();
  for (std::size_t t = 1; t + 1 < m; ++t) d.faces.push_back(face(d.ring[0], d.ring[t], d.ring[t + 1]));
  // Diagonal ring[0]–ring[t] between faces t − 1 and t; faces[0] holds the edge running low → high.
  auto runs = [](const FaceKey& f, std::uint32_t a, std::uint32_t b) {
    const auto o = oriented_atoms(f);
    for (int k = 0; k < 3; ++k)
      if (o[k] == a && o[(k + 1) % 3] == b) return true;
    return false;
  };
  for (std::size_t t = 2; t + 1 < m; ++t) {
    const std::uint32_t a = std::min(d.ring[0], d.ring[t]), b = std::max(d.ring[0], d.ring[t]);
    const FaceKey &f = d.faces[t - 2].key, &g = d.faces[t - 1].key;
    d.diagonals.push_back(runs(f, a, b) ? EdgeRec{a, b, f, g} : EdgeRec{a, b, g, f});
  }
  return d;
}

}  // namespace tessera::mol::rs
