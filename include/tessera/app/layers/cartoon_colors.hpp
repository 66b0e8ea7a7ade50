#pragma once
// One colour per residue for the cartoon (its vertices take their residue's through
// CartoonGeometry::vertex_residue). Scalar schemes average a residue's atoms and span the range
// of the polymer residues, so waters and ions do not stretch the ramp.
#include <span>
#include <vector>

#include "tessera/app/cartoon_representation.hpp"
#include "tessera/mol/structure/molecule.hpp"

namespace tessera::app {

/// Per residue of `mol`. `ss`: one per residue (empty: mol.residues[].ss); `per_atom`: values for
/// CartoonColorBy::per_atom (e.g. RMSF, Å), one per atom; empty or another length gives uniform.
std::vector<Rgba> cartoon_residue_colors(const mol::Molecule& mol, const CartoonRepresentation& rep,
                                         std::span<const mol::SecondaryStructure> ss = {},
                                         std::span<const float> per_atom = {});

}  // namespace tessera::app
