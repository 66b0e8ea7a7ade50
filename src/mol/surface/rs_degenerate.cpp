// Four or more atoms on one probe sphere (a probe in contact with all of them): the RS polygon is
// cut into triangles that do not overlap seen from the probe, and every pair that finds the vertex
// cuts it the same way: the atoms' contact directions in cyclic order round their mean, fanned
// from the lowest atom index. The diagonals are RS-edges whose two faces share the probe.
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
  std::vector<double> angle(n);
  for (std::size_t a = 0; a < n; ++a) angle[a] = pseudo_angle(glm::dot(dir[a], u), glm::dot(dir[a], v));
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return angle[a] != angle[b] ? angle[a] < angle[b] : a < b; });
  // atoms is sorted, so index 0 is the lowest atom: start the ring there.
  const auto start = std::find(order.begin(), order.end(), std::size_t(0));
  std::rotate(order.begin(), start, order.end());
  for (auto o : order) d.ring.push_back(d.atoms[o]);
  auto face = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const Sphere &sa = table.spheres[a], &sb = table.spheres[b], &sc = table.spheres[c];
    const bool ccw = glm::dot(glm::cross(sb.c - sa.c, sc.c - sa.c), probe - sa.c) > 0;
    const FaceKey key = ccw ? oriented_key(a, b, c) : oriented_key(a, c, b);
    glm::dvec3 up, down;
    const auto& k = key.atoms;
    if (!triple_probes(table.spheres[k[0]], table.spheres[k[1]], table.spheres[k[2]], up, down)) up = down = probe;
    return FaceRec{key, key.side ? down : up};
  };
  for (std::size_t t = 1; t + 1 < n; ++t) d.faces.push_back(face(d.ring[0], d.ring[t], d.ring[t + 1]));
  // Diagonal ring[0]–ring[t] between faces t − 1 and t; faces[0] holds the edge running low → high.
  auto runs = [](const FaceKey& f, std::uint32_t a, std::uint32_t b) {
    const auto o = oriented_atoms(f);
    for (int k = 0; k < 3; ++k)
      if (o[k] == a && o[(k + 1) % 3] == b) return true;
    return false;
  };
  for (std::size_t t = 2; t + 1 < n; ++t) {
    const std::uint32_t a = std::min(d.ring[0], d.ring[t]), b = std::max(d.ring[0], d.ring[t]);
    const FaceKey &f = d.faces[t - 2].key, &g = d.faces[t - 1].key;
    d.diagonals.push_back(runs(f, a, b) ? EdgeRec{a, b, f, g} : EdgeRec{a, b, g, f});
  }
  return d;
}

}  // namespace tessera::mol::rs
