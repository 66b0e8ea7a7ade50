#include "tessera/mol/structure/molecule.hpp"

#include <set>
#include <string>
#include <utility>

#include "tessera/core/status.hpp"

namespace tessera::mol {

const char* to_string(AtomClass c) {
  switch (c) {
    case AtomClass::protein: return "protein";
    case AtomClass::nucleic: return "nucleic";
    case AtomClass::water: return "water";
    case AtomClass::ion: return "ion";
    case AtomClass::ligand: return "ligand";
  }
  return "?";
}

const char* to_string(SecondaryStructure s) {
  switch (s) {
    case SecondaryStructure::coil: return "coil";
    case SecondaryStructure::helix: return "helix";
    case SecondaryStructure::strand: return "strand";
    case SecondaryStructure::turn: return "turn";
  }
  return "?";
}

char to_char(SecondaryStructure s) {
  switch (s) {
    case SecondaryStructure::helix: return 'H';
    case SecondaryStructure::strand: return 'E';
    case SecondaryStructure::turn: return 'T';
    default: return 'C';
  }
}

std::size_t Molecule::distinct_chain_count() const {
  std::set<std::pair<std::string, std::string>> ids;
  for (const Chain& c : chains) ids.emplace(c.name, c.segid);
  return ids.size();
}

void Molecule::resize_atoms(std::size_t n) {
  positions.resize(n, glm::vec3(0.0f));
  element.resize(n, 0);
  radius.resize(n, 1.8f);
  name.resize(n);
  residue.resize(n, 0);
  serial.resize(n, 0);
  b_factor.resize(n, 0.0f);
  occupancy.resize(n, 1.0f);
  charge.resize(n, 0.0f);
  mass.resize(n, 0.0f);
  hetatm.resize(n, 0);
  classification.resize(n, AtomClass::ligand);
}

void Molecule::validate() const {
  const std::size_t n = positions.size();
  auto bad = [](const std::string& what) { throw Error(StatusCode::invalid_input, "Molecule: " + what); };
  if (element.size() != n || radius.size() != n || name.size() != n || residue.size() != n ||
      serial.size() != n || b_factor.size() != n || occupancy.size() != n || charge.size() != n ||
      mass.size() != n || hetatm.size() != n || classification.size() != n)
    bad("per-atom arrays differ in length from positions (" + std::to_string(n) + ")");
  std::size_t next_atom = 0;
  for (std::size_t r = 0; r < residues.size(); ++r) {
    const Residue& res = residues[r];
    if (res.first_atom != next_atom || res.atom_count == 0) bad("residue " + std::to_string(r) + " does not follow on");
    if (res.chain >= chains.size()) bad("residue " + std::to_string(r) + " has no chain");
    for (std::uint32_t a = res.first_atom; a < res.first_atom + res.atom_count; ++a)
      if (a >= n || residue[a] != r) bad("atom " + std::to_string(a) + " not in its residue");
    next_atom += res.atom_count;
  }
  if (next_atom != n) bad("residues do not cover all atoms");
  std::size_t next_res = 0;
  for (const Chain& c : chains) {
    if (c.first_residue != next_res) bad("chain " + c.name + " does not follow on");
    next_res += c.residue_count;
  }
  if (next_res != residues.size()) bad("chains do not cover all residues");
  for (const Bond& b : bonds)
    if (b.a >= b.b || b.b >= n) bad("bond out of range");
}

}  // namespace tessera::mol
