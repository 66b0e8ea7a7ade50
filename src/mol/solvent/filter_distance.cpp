#include "filter_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tessera/mol/solvent/periodic_cell.hpp"
#include "tessera/core/parallel.hpp"
#include "tessera/core/spatial_grid.hpp"

namespace tessera::mol::detail {

float protein_max_radius(const Molecule& mol, std::size_t* count) {
  float r = 0.0f;
  std::size_t n = 0;
  for (std::size_t i = 0; i < mol.atom_count(); ++i)
    if (mol.classification[i] == AtomClass::protein) {
      r = std::max(r, mol.radius[i]);
      ++n;
    }
  if (count) *count = n;
  return r;
}

namespace {
bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }
}  // namespace

std::vector<float> surface_distance(const Molecule& mol, std::span<const glm::vec3> positions, const Box* box,
                                    std::span<const std::uint32_t> molecules, double max_distance, int max_threads) {
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float> out(molecules.size(), inf);
  const double reach = max_distance + protein_max_radius(mol);
  const bool periodic = box && box->present;
  const PeriodicCell cell = periodic ? PeriodicCell(*box) : PeriodicCell();

  // Protein atoms (their images near the cell when periodic) and the atom each point came from.
  std::vector<glm::vec3> points;
  std::vector<float> radii;
  for (std::size_t i = 0; i < mol.atom_count(); ++i) {
    if (mol.classification[i] != AtomClass::protein || !finite(positions[i])) continue;
    if (!periodic) {
      points.push_back(positions[i]);
      radii.push_back(mol.radius[i]);
      continue;
    }
    const glm::dvec3 w = cell.wrap(glm::dvec3(positions[i]));
    for (int a = -1; a <= 1; ++a)
      for (int b = -1; b <= 1; ++b)
        for (int c = -1; c <= 1; ++c) {
          const glm::dvec3 q = w + cell.vectors() * glm::dvec3(a, b, c);
          if (glm::all(glm::greaterThanEqual(q, cell.lo() - reach)) && glm::all(glm::lessThanEqual(q, cell.hi() + reach))) {
            points.push_back(glm::vec3(q));
            radii.push_back(mol.radius[i]);
          }
        }
  }
  if (points.empty()) return out;
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (const auto& p : points) lo = glm::min(lo, p), hi = glm::max(hi, p);
  lo -= float(reach);
  hi += float(reach);
  const SpatialGrid grid(points, float(std::clamp(reach, 0.5, 6.0)));

  parallel_chunks(molecules.size(), 512, std::size_t(std::max(0, max_threads)), [&](std::size_t b, std::size_t e) {
    for (std::size_t m = b; m < e; ++m) {
      const Residue& res = mol.residues[molecules[m]];
      float best = inf;
      for (std::uint32_t a = res.first_atom; a < res.first_atom + res.atom_count; ++a) {
        if (!finite(positions[a])) continue;
        const glm::vec3 q = periodic ? glm::vec3(cell.wrap(glm::dvec3(positions[a]))) : positions[a];
        if (glm::any(glm::lessThan(q, lo)) || glm::any(glm::greaterThan(q, hi))) continue;  // far from every point
        grid.for_each_within(q, float(reach), [&](std::uint32_t i, float d2) {
          const float s = std::sqrt(d2) - radii[i];
          if (s < best) best = s;
        });
      }
      out[m] = best;  // exact when <= max_distance; beyond it only known to be > max_distance
    }
  });
  return out;
}

}  // namespace tessera::mol::detail
