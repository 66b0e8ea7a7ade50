#pragma once
// What the cartoon needs of a molecule's topology, found once per molecule so that a trajectory
// frame costs only the geometry: per traced residue its trace atom (Cα, or P of a nucleotide) and
// C, O for the ribbon orientation, grouped into runs of residues that follow each other in one
// chain. Distances (chain breaks by Cα–Cα) depend on the frame and are left to build_cartoon.
#include <cstdint>
#include <vector>

#include "tessera/mol/structure/molecule.hpp"

namespace tessera::mol {

struct CartoonTopology {
  /// Consecutive traced residues of one chain and one kind: [first, first + count) of `residues`.
  struct Run {
    std::uint32_t first = 0, count = 0;
    std::uint32_t chain = 0;  // index into Molecule::chains
    bool nucleic = false;     // phosphate trace; else protein (Cα)
  };
  std::vector<std::uint32_t> residues;  // traced residues (index into Molecule::residues), chain order
  std::vector<std::uint32_t> trace;     // per traced residue: its CA (protein) or P (nucleic) atom
  std::vector<std::int32_t> carbon;     // per traced residue: its backbone C atom, -1 when none
  std::vector<std::int32_t> oxygen;     // per traced residue: its backbone O atom, -1 when none
  std::vector<Run> runs;
  int residues_skipped = 0;             // polymer residues without a trace atom
  std::size_t atom_count = 0, residue_count = 0;  // of the molecule it was built for
};

/// Protein residues (and ligand residues with N, CA and C: modified amino acids) are traced by
/// their first CA, nucleotides by their first P (the reader keeps the first alternate location);
/// a polymer residue without one is skipped and ends the run. Water, ions and other ligands are
/// not part of the cartoon. Never throws.
CartoonTopology build_cartoon_topology(const Molecule& mol);

}  // namespace tessera::mol
