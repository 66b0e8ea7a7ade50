#pragma once
// Per-atom colour schemes of the molecular representations.
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "tessera/core/color.hpp"
#include "tessera/mol/structure/molecule.hpp"

namespace tessera::mol {

enum class ColorScheme { element, chain, residue_type, secondary_structure, b_factor, charge, index, uniform, per_atom };
inline constexpr int color_scheme_count = 9;  // values 0..8, in the order above

const char* to_string(ColorScheme s);
std::optional<ColorScheme> parse_color_scheme(std::string_view name);

struct ColorParams {
  ColorScheme scheme = ColorScheme::element;
  Rgba uniform = pack_rgba(200, 200, 200);  // for ColorScheme::uniform
  std::span<const float> per_atom;          // for ColorScheme::per_atom (e.g. RMSF, Å)
  float range_min = 0, range_max = 0;       // scalar schemes; min == max means the data's range
};

std::vector<Rgba> color_atoms(const Molecule& mol, const ColorParams& params);

}  // namespace tessera::mol
