// The atom table of the reduced surface: atoms grown by the probe radius on a uniform grid of
// cells 2 r_max + 2 r_p, so every atom within reach of another (the vicinity of eq. 3.1) lies in
// the 3×3×3 cells around it.
#include <algorithm>
#include <cmath>

#include "rs_internal.hpp"
#include "tessera/core/parallel.hpp"

namespace tessera::mol::rs {

std::size_t AtomTable::slot(std::uint32_t i, std::uint32_t j) const {
  const auto n = neighbours(i);
  const auto it = std::lower_bound(n.begin(), n.end(), j);
  return it != n.end() && *it == j ? std::size_t(&*it - nb.data()) : ~std::size_t(0);
}

AtomTable make_atom_table(std::span<const glm::dvec4> atoms, double rp, int threads) {
  AtomTable t;
  const std::size_t n = atoms.size();
  t.threads = threads > 0 ? threads : int(std::clamp(std::thread::hardware_concurrency(), 1u, 16u));
  t.spheres.resize(n);
  t.state.assign(n, AtomState::ignored);
  double r_max = 0, scale = 0;
  glm::dvec3 lo(HUGE_VAL), hi(-HUGE_VAL);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec4& a = atoms[i];
    if (!(a.w > 0) || !std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(a.z) || !std::isfinite(a.w)) continue;
    t.state[i] = AtomState::usable;
    t.spheres[i] = {glm::dvec3(a), a.w + rp};
    r_max = std::max(r_max, a.w);
    lo = glm::min(lo, glm::dvec3(a));
    hi = glm::max(hi, glm::dvec3(a));
    scale = std::max({scale, std::abs(a.x), std::abs(a.y), std::abs(a.z)});
  }
  t.cell = 2 * r_max + 2 * rp;
  // Doubles carry ~16 digits; 1e-9 of the scale leaves room for the squares in the geometry.
  t.tol = 1e-9 * (scale + t.cell);
  if (!(t.cell > 0)) return t;
  t.origin = lo;
  t.dims = glm::ivec3(glm::floor((hi - lo) / t.cell)) + 1;
  const std::size_t cells = std::size_t(t.dims.x) * t.dims.y * t.dims.z;
  std::vector<std::uint32_t> cell_of(n, 0);
  t.cell_start.assign(cells + 1, 0);
  for (std::uint32_t i = 0; i < n; ++i) {
    if (t.state[i] != AtomState::usable) continue;
    const glm::ivec3 c = glm::clamp(glm::ivec3(glm::floor((t.spheres[i].c - lo) / t.cell)), glm::ivec3(0), t.dims - 1);
    cell_of[i] = std::uint32_t((std::size_t(c.z) * t.dims.y + c.y) * t.dims.x + c.x);
    ++t.cell_start[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) t.cell_start[c + 1] += t.cell_start[c];
  t.cell_atoms.resize(t.cell_start[cells]);
  {
    std::vector<std::uint32_t> fill(t.cell_start.begin(), t.cell_start.end() - 1);
    for (std::uint32_t i = 0; i < n; ++i)
      if (t.state[i] == AtomState::usable) t.cell_atoms[fill[cell_of[i]]++] = i;
  }
  // An atom whose grown sphere lies inside another's can never touch a free probe; of two equal
  // spheres the lower index stays. Dropping them takes coincident and internally tangent atoms out
  // of every later degeneracy.
  std::vector<AtomState> state = t.state;
  const double tol = t.tol;
  parallel_chunks(n, 256, std::size_t(t.threads), [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      if (t.state[i] != AtomState::usable) continue;
      const Sphere si = t.spheres[i];
      bool inside = false;
      t.for_each_reaching(si.c, 0.0, [&](std::uint32_t j) {
        if (inside || j == i || t.spheres[j].s < si.s - tol) return;
        const double d = glm::distance(si.c, t.spheres[j].c);
        if (d + si.s <= t.spheres[j].s + tol && (si.s < t.spheres[j].s - tol || j < i)) inside = true;
      });
      if (inside) state[i] = AtomState::inside;
    }
  });
  t.state = std::move(state);
  // Neighbours within reach, per chunk, joined in atom order.
  const std::size_t chunks = std::max<std::size_t>(1, std::min<std::size_t>(std::size_t(t.threads) * 4, n / 512 + 1));
  std::vector<std::vector<std::uint32_t>> part_nb(chunks), part_count(chunks);
  const std::size_t step = (n + chunks - 1) / chunks;
  parallel_chunks(chunks, 1, std::size_t(t.threads), [&](std::size_t cb, std::size_t ce) {
    for (std::size_t c = cb; c < ce; ++c) {
      auto& out = part_nb[c];
      auto& count = part_count[c];
      for (std::size_t i = c * step; i < std::min(n, (c + 1) * step); ++i) {
        const std::size_t before = out.size();
        if (t.state[i] == AtomState::usable) {
          const Sphere si = t.spheres[i];
          t.for_each_reaching(si.c, si.s, [&](std::uint32_t j) {
            if (j != i && t.state[j] == AtomState::usable) out.push_back(j);
          });
          std::sort(out.begin() + std::ptrdiff_t(before), out.end());
        }
        count.push_back(std::uint32_t(out.size() - before));
      }
    }
  });
  t.nb_start.assign(n + 1, 0);
  std::size_t i = 0;
  for (auto& count : part_count)
    for (auto c : count) t.nb_start[i + 1] = t.nb_start[i] + c, ++i;
  t.nb.reserve(t.nb_start[n]);
  for (auto& p : part_nb) t.nb.insert(t.nb.end(), p.begin(), p.end());
  return t;
}

}  // namespace tessera::mol::rs
