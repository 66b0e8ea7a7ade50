#include "tessera/mol/structure/bonds.hpp"

#include <algorithm>

#include "tessera/core/spatial_grid.hpp"
#include "tessera/mol/structure/element.hpp"

namespace tessera::mol {

BondResult detect_bonds(Molecule& mol, const BondParams& params, Progress& progress) {
  BondResult result;
  const std::size_t n = mol.atom_count();
  float max_cov = 0.0f;
  std::vector<float> cov(n);
  for (std::size_t i = 0; i < n; ++i) {
    cov[i] = covalent_radius(mol.element[i]);
    max_cov = std::max(max_cov, cov[i]);
  }
  const float reach = 2.0f * max_cov + params.tolerance;  // largest possible bond length
  std::vector<Bond> found;
  found.reserve(n + n / 4);
  if (n > 0) {
    // Cell of ~2.1 Å keeps each query to a few dozen atoms; queries use the pair's own cutoff.
    const float cell = std::min(reach, 2.2f);
    SpatialGrid grid(mol.positions, cell);
    const float min2 = params.min_distance * params.min_distance;
    for (std::uint32_t i = 0; i < n; ++i) {
      if ((i & 0x3fff) == 0) { progress.check(); progress.report(i, n); }
      const AtomClass ci = mol.classification[i];
      if (ci == AtomClass::ion) continue;  // ions coordinate, they do not bond covalently
      const float query = cov[i] + max_cov + params.tolerance;
      grid.for_each_within(mol.positions[i], query, [&](std::uint32_t j, float d2) {
        if (j <= i || d2 < min2) return;
        const AtomClass cj = mol.classification[j];
        if (cj == AtomClass::ion) return;
        const std::uint32_t ri = mol.residue[i], rj = mol.residue[j];
        if (ri != rj && params.skip_water_water && (ci == AtomClass::water || cj == AtomClass::water)) return;
        // Hydrogens bond once, inside their own residue or to a heavy atom.
        if (mol.element[i] == 1 && mol.element[j] == 1) return;
        const float cut = cov[i] + cov[j] + params.tolerance;
        if (d2 <= cut * cut) found.push_back({i, j});
      });
    }
  }
  result.detected = found.size();
  if (params.keep_existing) found.insert(found.end(), mol.bonds.begin(), mol.bonds.end());
  for (Bond& b : found)
    if (b.a > b.b) std::swap(b.a, b.b);
  std::sort(found.begin(), found.end(), [](const Bond& x, const Bond& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  found.erase(std::unique(found.begin(), found.end(), [](const Bond& x, const Bond& y) { return x.a == y.a && x.b == y.b; }),
              found.end());
  found.erase(std::remove_if(found.begin(), found.end(), [](const Bond& b) { return b.a == b.b; }), found.end());
  mol.bonds = std::move(found);
  result.total = mol.bonds.size();
  progress.report(1.0);
  return result;
}

}  // namespace tessera::mol
