#pragma once
// Builds a Molecule atom by atom, as readers meet them: a new residue starts when the residue
// identity (chain, segid, resid, insertion code, name) changes, a new chain when chain or segid
// changes. finish() fills what the file left out (element guessed from names, Bondi radius,
// standard mass) and classifies every atom.
#include <limits>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

#include "tessera/mol/structure/molecule.hpp"

namespace tessera::mol {

struct AtomRecord {
  glm::vec3 position{0.0f};  // Å
  std::string name, resname, chain, segid;
  int resid = 0;
  char insertion_code = ' ';
  int serial = 0;
  int element = -1;          // atomic number; -1 = not given, guess from name; 0 = unknown
  float b_factor = 0.0f;     // Å²
  float occupancy = 1.0f;
  float charge = 0.0f;       // e
  float mass = std::numeric_limits<float>::quiet_NaN();    // u; NaN = standard weight of element
  float radius = std::numeric_limits<float>::quiet_NaN();  // Å; NaN = Bondi by element
  bool hetatm = false;
};

class MoleculeBuilder {
 public:
  void reserve(std::size_t atoms);
  void add_atom(const AtomRecord& a);
  std::size_t atom_count() const { return mol_.atom_count(); }
  Molecule& molecule() { return mol_; }  // for file-level fields (title, cell, flags)
  /// Completes defaults and classification; the builder is left empty.
  Molecule finish();

 private:
  Molecule mol_;
  std::string last_chain_, last_segid_;
  bool any_ = false;
};

/// Classify one residue: protein / nucleic / water / ion / ligand by residue name (force-field
/// variants included), an ion being a single-atom residue of a metal or halide.
AtomClass classify_residue(std::string_view resname, std::size_t atom_count, int first_element);
/// Set Molecule::classification for every atom from its residue.
void classify_atoms(Molecule& mol);

}  // namespace tessera::mol
