#pragma once
// Per-element constants: symbols, Bondi van der Waals radii, covalent radii, CPK/Jmol colours and
// standard atomic weights. Unknown or out-of-range atomic numbers get neutral fallbacks.
#include <string_view>

#include "tessera/core/color.hpp"

namespace tessera::mol {

constexpr int max_atomic_number = 118;

/// "C", "Fe"; "X" for 0 or out of range.
std::string_view element_symbol(int atomic_number);
/// Case-insensitive symbol ("FE", "fe", "Fe") to atomic number; 0 when unknown.
int element_from_symbol(std::string_view symbol);
/// Guess the element from an atom name and residue name when the file has no element column
/// (GRO, PSF without types): "CA" in a protein is carbon, "CA" in residue "CA" is calcium.
int guess_element(std::string_view atom_name, std::string_view residue_name);

/// CPK colours as used by Jmol; grey-pink for unknown.
Rgba element_color(int atomic_number);
/// Bondi (1964) van der Waals radius in Å, with the usual extensions; 1.8 Å when unknown... (see docs/molecule.md)
float vdw_radius(int atomic_number);
/// Covalent radius in Å (Alvarez 2008 / Cordero et al.); 1.5 Å when unknown.
float covalent_radius(int atomic_number);
/// Standard atomic weight in u; 0 when unknown.
float atomic_mass(int atomic_number);

}  // namespace tessera::mol
