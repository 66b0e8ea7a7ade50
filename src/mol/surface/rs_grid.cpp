// The atom table of the reduced surface: atoms grown by the probe radius on a uniform grid of
// cells 2 r_max + 2 r_p, so every atom within reach of another (the vicinity of eq. 3.1) lies in
// the 3×3×3 cells around it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "rs_internal.hpp"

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
  // The tolerances scale with the coordinates: far beyond a molecule's size they would swallow
  // its geometry (one atom at 1e300 Å made crambin a single sphere, silently).
  if (scale > rs_max_coordinate) {
    char what[160];
    std::snprintf(what, sizeof what, "reduced surface: an atom lies %.3g Å from the origin, beyond the %.0g Å accepted", scale,
                  rs_max_coordinate);
    throw Error(StatusCode::invalid_input, what);
  }
  t.cell = 2 * r_max + 2 * rp;
  // Doubles carry ~16 digits; 1e-9 of the scale leaves room for the squares in the geometry.
  t.tol = 1e-9 * (scale + t.cell);
  if (!(t.cell > 0) || !(hi.x >= lo.x)) return t;  // no usable atom
  // Atoms spread far apart (two molecules kilometres apart, or garbage) would ask for more cells
  // than atoms: larger cells keep the 3×3×3 neighbourhoods correct and the grid small.
  const double max_cells = 8.0 * double(n) + 64.0;
  auto cells_for = [&](double cell) {
    const glm::dvec3 d = glm::floor((hi - lo) / cell) + 1.0;
    return d.x * d.y * d.z;
  };
  while (cells_for(t.cell) > max_cells) t.cell *= 2;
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
  // Cell by cell: the atoms of the 27 cells round it, ascending, in flat arrays (one pass over
  // them per atom of the cell, no per-atom sort); the neighbours within reach and whether the
  // atom lies inside another. An atom whose grown sphere lies inside another's can never touch a
  // free probe; of two equal spheres the lower index stays. Dropping them takes coincident and
  // internally tangent atoms out of every later degeneracy.
  const double tol = t.tol;
  const std::size_t runs = std::max<std::size_t>(1, std::min<std::size_t>(std::size_t(t.threads) * 16, cells / 64 + 1));
  const std::size_t run_cells = (cells + runs - 1) / runs;
  std::vector<std::vector<std::uint32_t>> part_nb(runs);
  std::vector<std::uint32_t> count(n, 0), first(n, 0);  // per atom: its list in its run's part
  std::vector<std::uint8_t> inside(n, 0);
  dynamic_chunks(runs, 1, t.threads, [&](std::size_t rb, std::size_t re) {
    std::vector<std::uint32_t> cand;
    std::vector<double> cx, cy, cz, cs;
    for (std::size_t r = rb; r < re; ++r) {
      auto& out = part_nb[r];
      for (std::size_t cell = r * run_cells; cell < std::min(cells, (r + 1) * run_cells); ++cell) {
        if (t.cell_start[cell] == t.cell_start[cell + 1]) continue;
        const int x = int(cell % std::size_t(t.dims.x)), y = int(cell / std::size_t(t.dims.x) % std::size_t(t.dims.y)),
                  z = int(cell / (std::size_t(t.dims.x) * std::size_t(t.dims.y)));
        cand.clear();
        for (int zz = std::max(z - 1, 0); zz <= std::min(z + 1, t.dims.z - 1); ++zz)
          for (int yy = std::max(y - 1, 0); yy <= std::min(y + 1, t.dims.y - 1); ++yy) {
            const std::size_t row = (std::size_t(zz) * t.dims.y + yy) * t.dims.x;
            const int x0 = std::max(x - 1, 0), x1 = std::min(x + 1, t.dims.x - 1);
            cand.insert(cand.end(), t.cell_atoms.begin() + t.cell_start[row + x0], t.cell_atoms.begin() + t.cell_start[row + x1 + 1]);
          }
        std::sort(cand.begin(), cand.end());
        const std::size_t m = cand.size();
        cx.resize(m), cy.resize(m), cz.resize(m), cs.resize(m);
        for (std::size_t q = 0; q < m; ++q) {
          const Sphere& sq = t.spheres[cand[q]];
          cx[q] = sq.c.x, cy[q] = sq.c.y, cz[q] = sq.c.z, cs[q] = sq.s;
        }
        for (std::uint32_t k = t.cell_start[cell]; k < t.cell_start[cell + 1]; ++k) {
          const std::uint32_t i = t.cell_atoms[k];
          const Sphere si = t.spheres[i];
          first[i] = std::uint32_t(out.size());
          bool in = false;
          for (std::size_t q = 0; q < m; ++q) {
            const double dx = cx[q] - si.c.x, dy = cy[q] - si.c.y, dz = cz[q] - si.c.z, d2 = dx * dx + dy * dy + dz * dz, reach = si.s + cs[q];
            if (!(d2 < reach * reach) || cand[q] == i) continue;
            out.push_back(cand[q]);
            if (!in && cs[q] >= si.s - tol && d2 < cs[q] * cs[q]) {
              const double d = std::sqrt(d2);
              in = d + si.s <= cs[q] + tol && (si.s < cs[q] - tol || cand[q] < i);
            }
          }
          count[i] = std::uint32_t(out.size()) - first[i];
          inside[i] = in;
        }
      }
    }
  });
  for (std::uint32_t i = 0; i < n; ++i)
    if (inside[i]) t.state[i] = AtomState::inside;
  // The lists without the atoms found inside (in place), then joined in atom order.
  dynamic_chunks(n, 1024, t.threads, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      if (t.state[i] != AtomState::usable) {
        count[i] = 0;
        continue;
      }
      std::uint32_t* l = part_nb[cell_of[i] / run_cells].data() + first[i];
      std::uint32_t w = 0;
      for (std::uint32_t q = 0; q < count[i]; ++q)
        if (t.state[l[q]] == AtomState::usable) l[w++] = l[q];
      count[i] = w;
    }
  });
  t.nb_start.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) t.nb_start[i + 1] = t.nb_start[i] + count[i];
  t.nb.resize(t.nb_start[n]);
  dynamic_chunks(n, 1024, t.threads, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i)
      if (count[i]) std::copy_n(part_nb[cell_of[i] / run_cells].data() + first[i], count[i], t.nb.data() + t.nb_start[i]);
  });
  return t;
}

}  // namespace tessera::mol::rs
