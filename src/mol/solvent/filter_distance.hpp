#pragma once
// Private to the solvent filters: distance of solvent molecules to the protein's vdW surface.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "tessera/mol/structure/molecule.hpp"
#include "tessera/mol/traj/frame.hpp"

namespace tessera::mol::detail {

/// Per molecule (residue indices in `molecules`), min over its atoms and the protein atoms of
/// |x - p| - r_p (minimum image when box is present), or +inf when no protein atom lies within
/// max_distance + r_p. Uniform grid over the protein atoms (and their periodic images near the
/// cell), cell size min(reach, 6 Å) so large distances widen the neighbourhood, not the cells.
/// The caller has checked that a protein atom exists and that the reach fits the cell.
std::vector<float> surface_distance(const Molecule& mol, std::span<const glm::vec3> positions, const Box* box,
                                    std::span<const std::uint32_t> molecules, double max_distance, int max_threads);

/// Largest radius among the protein atoms, 0 when there is none (the count is returned too).
float protein_max_radius(const Molecule& mol, std::size_t* count = nullptr);

}  // namespace tessera::mol::detail
