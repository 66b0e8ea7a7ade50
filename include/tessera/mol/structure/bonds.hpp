#pragma once
// Covalent bond detection by distance with covalent radii on a uniform spatial grid.
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "tessera/core/params.hpp"
#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/mol/structure/molecule.hpp"

namespace tessera::mol {

struct BondParams {
  float tolerance = 0.45f;      // Å added to r_cov(a)+r_cov(b) (VMD/Jmol-style slack, 0.4–0.45 usual)
  float min_distance = 0.4f;    // Å; closer pairs are overlapping alt-locs or errors, never bonded
  bool skip_water_water = true; // no bonds between different water residues
  bool keep_existing = true;    // keep bonds already in the molecule (CONECT) and add detected ones
};

inline const FieldTable<BondParams> bond_fields{"bonds", "Covalent bond detection by distance", {
    field<&BondParams::tolerance>("tolerance", range(0.0, 2.0), "Å", "slack added to the sum of covalent radii"),
    field<&BondParams::min_distance>("min_distance", range(0.0, 2.0), "Å", "closer pairs are never bonded (alt-locs, errors)"),
    field<&BondParams::skip_water_water>("skip_water_water", "", "no bonds between different water residues"),
    field<&BondParams::keep_existing>("keep_existing", "", "keep the file's bonds (CONECT) beside the detected ones"),
}};

struct BondResult {
  std::size_t detected = 0;     // pairs found by distance
  std::size_t total = 0;        // bonds in the molecule afterwards
  Status status;
};

/// Replace/extend mol.bonds with distance-detected covalent bonds (sorted, unique, a < b).
BondResult detect_bonds(Molecule& mol, const BondParams& params = {},
                        Progress& progress = Progress::none());

}  // namespace tessera::mol
