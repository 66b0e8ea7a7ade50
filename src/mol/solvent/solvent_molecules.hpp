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
  std::size_t polymer = 0, first_polymer = 0;
  s.status = capture_status([&] {
    const Selection selection(solvent);
    for (std::uint32_t a : selection.evaluate(mol)) {
      // Protein and nucleic acids are not solvent: tracking their residues as molecules through an
      // ROI is a mistaken selection (`--solvent protein`), not a result. Ligands may be co-solvent.
      const AtomClass c = mol.classification[a];
      if (c == AtomClass::protein || c == AtomClass::nucleic) {
        if (polymer++ == 0) first_polymer = a;
        continue;
      }
      const std::uint32_t r = mol.residue[a];
      if (s.residue.empty() || s.residue.back() != r) {
        s.residue.push_back(r);
        s.first_atom.push_back(mol.residues[r].first_atom);
      }
    }
  });
  if (s.status.ok() && polymer > 0) {
    const Residue& r = mol.residues[mol.residue[first_polymer]];
    s.status = Status::error(StatusCode::invalid_input,
                             std::string("pathlines: the solvent selection \"").append(solvent).append("\" picks ")
                                 .append(std::to_string(polymer)).append(" protein or nucleic-acid atoms (the first in ")
                                 .append(r.name).append(" ").append(std::to_string(r.resid))
                                 .append("); solvent is water, ions or small molecules, e.g. \"water\" or \"resname SOL\""));
    s.residue.clear();
    s.first_atom.clear();
    return s;
  }
  if (s.status.ok() && s.residue.empty())
    s.status = Status::error(StatusCode::invalid_input,
                             std::string("pathlines: the solvent selection \"").append(solvent).append("\" matches no atoms in the structure"));
  return s;
}

}  // namespace tessera::mol::detail
