#pragma once
// Builds small molecules for the solvent filter tests: protein atoms, waters and ions placed by hand.
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "tessera/mol/structure/molecule.hpp"

namespace tessera::mol::test {

struct SyntheticBuilder {
  Molecule mol;
  int next_resid = 1;

  SyntheticBuilder() {
    mol.chains.push_back({"A", "", 0, 0});
    mol.has_file_charges = true;
    mol.has_file_radii = true;
  }
  /// One residue; atoms (position, radius, charge) of one class.
  std::uint32_t residue(const std::string& name, AtomClass c, const std::vector<glm::vec3>& at, float radius,
                        const std::vector<float>& charges = {}) {
    const std::uint32_t first = std::uint32_t(mol.atom_count());
    mol.resize_atoms(first + at.size());
    const std::uint32_t r = std::uint32_t(mol.residues.size());
    for (std::size_t k = 0; k < at.size(); ++k) {
      mol.positions[first + k] = at[k];
      mol.radius[first + k] = radius;
      mol.charge[first + k] = k < charges.size() ? charges[k] : 0.0f;
      mol.classification[first + k] = c;
      mol.residue[first + k] = r;
      mol.name[first + k] = (c == AtomClass::water ? (k == 0 ? "OW" : "HW") : "X") + std::to_string(k);
      mol.element[first + k] = c == AtomClass::water ? (k == 0 ? 8 : 1) : (c == AtomClass::ion ? 11 : 6);
      mol.serial[first + k] = int(first + k + 1);
    }
    mol.residues.push_back({name, next_resid++, ' ', 0, first, std::uint32_t(at.size())});
    mol.chains[0].residue_count = std::uint32_t(mol.residues.size());
    return r;
  }
  /// A water: O at o (radius 1.5, -0.8 e), H at o ± (0.8, 0.6, 0) (radius 1.0, +0.4 e).
  std::uint32_t water(const glm::vec3& o) {
    const std::uint32_t first = std::uint32_t(mol.atom_count());
    const std::uint32_t r = residue("SOL", AtomClass::water, {o, o + glm::vec3(0.8f, 0.6f, 0.0f), o + glm::vec3(-0.8f, 0.6f, 0.0f)},
                                    1.0f, {-0.8f, 0.4f, 0.4f});
    mol.radius[first] = 1.5f;
    return r;
  }
  std::uint32_t ion(const glm::vec3& p, float charge) { return residue("NA", AtomClass::ion, {p}, 1.2f, {charge}); }
  std::uint32_t protein_atom(const glm::vec3& p, float radius) { return residue("ALA", AtomClass::protein, {p}, radius); }
};

}  // namespace tessera::mol::test
