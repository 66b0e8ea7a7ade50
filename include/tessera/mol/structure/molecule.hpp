#pragma once
// The molecular structure model (thesis §3.1): a struct of arrays with one entry per atom, plus
// residue and chain tables, bonds and per-residue secondary structure. Coordinates of frame 0 live
// here; trajectories supply further frames as separate position arrays of the same length.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace tessera::mol {

/// What an atom belongs to; decided from its residue name (and element for ions).
enum class AtomClass : std::uint8_t { protein, nucleic, water, ion, ligand };
const char* to_string(AtomClass c);

/// Per-residue secondary structure (DSSP collapsed to four states).
enum class SecondaryStructure : std::uint8_t { coil, helix, strand, turn };
const char* to_string(SecondaryStructure s);
char to_char(SecondaryStructure s);  // 'C', 'H', 'E', 'T'

struct Residue {
  std::string name;          // residue name, e.g. "ALA", "HOH"
  int resid = 0;             // residue sequence number from the file (not an index)
  char insertion_code = ' '; // PDB iCode, ' ' when none
  std::uint32_t chain = 0;   // index into Molecule::chains
  std::uint32_t first_atom = 0, atom_count = 0;  // atoms [first_atom, first_atom+atom_count)
  SecondaryStructure ss = SecondaryStructure::coil;
};

struct Chain {
  std::string name;   // chain ID from the file ("A"), empty when the format has none (GRO, PSF)
  std::string segid;  // segment ID (PSF/PDB cols 73-76), empty when none
  std::uint32_t first_residue = 0, residue_count = 0;
};

struct Bond {
  std::uint32_t a = 0, b = 0;  // atom indices, a < b
};

/// Where secondary structure came from.
enum class SecondarySource : std::uint8_t { none, file, dssp };

/// One structure, atoms ordered as in the file and grouped by residue, residues by chain.
struct Molecule {
  // --- per atom ---
  std::vector<glm::vec3> positions;       // Å, frame 0
  std::vector<std::uint8_t> element;      // atomic number, 0 unknown
  std::vector<float> radius;              // Å: Bondi vdW by element, or from the file (PQR)
  std::vector<std::string> name;          // atom name, trimmed ("CA")
  std::vector<std::uint32_t> residue;     // index into residues
  std::vector<int> serial;                // atom serial number from the file (not an index)
  std::vector<float> b_factor;            // Å², 0 when the format has none
  std::vector<float> occupancy;           // 0..1, 1 when the format has none
  std::vector<float> charge;              // e: partial charge (PQR, PSF) or formal charge (PDB)
  std::vector<float> mass;                // u: from the file (PSF) or standard atomic weight
  std::vector<std::uint8_t> hetatm;       // 1 for HETATM records
  std::vector<AtomClass> classification;  // protein / nucleic / water / ion / ligand

  // --- tables ---
  std::vector<Residue> residues;
  std::vector<Chain> chains;
  std::vector<Bond> bonds;                // unique, a < b
  SecondarySource ss_source = SecondarySource::none;

  // --- file level ---
  std::string title;                      // header/title line when present
  int model_count = 1;                    // MODEL records in the file (frames for multi-model PDB)
  bool has_coordinates = true;            // false for topology-only files (PSF): positions are 0
  bool has_cell = false;                  // unit cell / periodic box known
  glm::vec3 cell_lengths{0.0f};           // Å (a, b, c)
  glm::vec3 cell_angles_deg{90.0f};       // degrees (alpha, beta, gamma)
  bool has_file_charges = false;          // charges came from the file (PQR, PSF, PDB)
  bool has_file_radii = false;            // radii came from the file (PQR)

  std::size_t atom_count() const { return positions.size(); }
  std::size_t residue_count() const { return residues.size(); }
  std::size_t chain_count() const { return chains.size(); }  // contiguous runs (a chain's ligands after TER are a second run)
  std::size_t distinct_chain_count() const;                  // distinct (name, segid) pairs

  // Convenience per-atom views through the residue/chain tables.
  const Residue& residue_of(std::size_t atom) const { return residues[residue[atom]]; }
  const std::string& resname(std::size_t atom) const { return residue_of(atom).name; }
  int resid(std::size_t atom) const { return residue_of(atom).resid; }
  const Chain& chain_of(std::size_t atom) const { return chains[residue_of(atom).chain]; }

  /// Resize every per-atom array to n (new entries get neutral defaults).
  void resize_atoms(std::size_t n);
  /// Throws tessera::Error(invalid_input) when array sizes or table ranges disagree.
  void validate() const;
};

}  // namespace tessera::mol
