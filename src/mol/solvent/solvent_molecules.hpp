#pragma once
// The solvent molecules of a structure as pathlines track them: residues with an atom in the
// solvent selection, each represented by its first atom. Shared by the block tracker and the
// stitch, so both number the molecules alike.
#include <cstdint>
#include <string>
#include <vector>

#include "tessera/core/status.hpp"
#include "tessera/mol/selection/selection.hpp"
#include "tessera/mol/structure/molecule.hpp"

namespace tessera::mol::detail {

struct SolventMolecules {
  std::vector<std::uint32_t> residue;     // per solvent molecule: index into Molecule::residues
  std::vector<std::uint32_t> first_atom;  // per solvent molecule: the atom a geometric ROI tests
  Status status;                          // invalid_input when the selection fails or picks nothing
  std::size_t size() const { return residue.size(); }
};

inline SolventMolecules solvent_molecules(const Molecule& mol, const std::string& solvent) {
  SolventMolecules s;
  s.status = capture_status([&] {
    const Selection selection(solvent);
    for (std::uint32_t a : selection.evaluate(mol)) {
      const std::uint32_t r = mol.residue[a];
      if (s.residue.empty() || s.residue.back() != r) {
        s.residue.push_back(r);
        s.first_atom.push_back(mol.residues[r].first_atom);
      }
    }
  });
  if (s.status.ok() && s.residue.empty())
    s.status = Status::error(StatusCode::invalid_input,
                             std::string("pathlines: the solvent selection \"").append(solvent).append("\" matches no atoms in the structure"));
  return s;
}

}  // namespace tessera::mol::detail
