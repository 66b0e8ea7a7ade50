#pragma once
// Secondary structure by the DSSP hydrogen-bond energy method (Kabsch & Sander 1983), collapsed
// to helix / strand / turn / coil per residue.
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "tessera/core/params.hpp"
#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/mol/structure/molecule.hpp"

namespace tessera::mol {

struct DsspParams {
  float hbond_energy_cutoff = -0.5f;  // kcal/mol; E below this is an H-bond (DSSP default)
  float ca_cutoff = 9.0f;             // Å; residue pairs with Cα farther apart are not tested
  bool minor_helix_as_helix = true;   // report 3-10 (G) and pi (I) helices as helix, else turn
};

inline const FieldTable<DsspParams> dssp_fields{"dssp", "Secondary structure by DSSP (Kabsch & Sander 1983)", {
    field<&DsspParams::hbond_energy_cutoff>("hbond_energy_cutoff", range(-10.0, 0.0), "kcal/mol", "an energy below this is an H-bond"),
    field<&DsspParams::ca_cutoff>("ca_cutoff", range(0.0, 50.0), "Å", "residue pairs with C-alpha farther apart are not tested"),
    field<&DsspParams::minor_helix_as_helix>("minor_helix_as_helix", "", "3-10 (G) and pi (I) helices count as helix, else turn"),
}};

struct DsspResult {
  std::vector<SecondaryStructure> per_residue;  // one per Molecule::residues entry
  std::vector<char> dssp_code;                  // full DSSP letters H G I E B T S ' '
  std::size_t hbonds = 0;                       // backbone H-bonds found
  Status status;
};

/// Compute DSSP on the protein residues of mol (others are coil); does not modify mol.
DsspResult compute_dssp(const Molecule& mol, const DsspParams& params = {},
                        Progress& progress = Progress::none());
/// The same on other positions of mol's atoms (a trajectory frame; one per atom, empty =
/// mol.positions); positions of the wrong length give status invalid_input and no residues.
DsspResult compute_dssp(const Molecule& mol, std::span<const glm::vec3> positions, const DsspParams& params = {},
                        Progress& progress = Progress::none());

/// Compute and store into mol.residues[].ss, setting ss_source = dssp.
DsspResult assign_secondary_structure(Molecule& mol, const DsspParams& params = {},
                                      Progress& progress = Progress::none());

}  // namespace tessera::mol
