#include "tessera/mol/structure/color_scheme.hpp"

#include <algorithm>
#include <string>

#include "tessera/core/palette.hpp"
#include "tessera/mol/structure/element.hpp"

namespace tessera::mol {

const char* to_string(ColorScheme s) {
  switch (s) {
    case ColorScheme::element: return "element";
    case ColorScheme::chain: return "chain";
    case ColorScheme::residue_type: return "residue_type";
    case ColorScheme::secondary_structure: return "secondary_structure";
    case ColorScheme::b_factor: return "b_factor";
    case ColorScheme::charge: return "charge";
    case ColorScheme::index: return "index";
    case ColorScheme::uniform: return "uniform";
    case ColorScheme::per_atom: return "per_atom";
  }
  return "element";
}

std::optional<ColorScheme> parse_color_scheme(std::string_view n) {
  for (auto s : {ColorScheme::element, ColorScheme::chain, ColorScheme::residue_type, ColorScheme::secondary_structure,
                 ColorScheme::b_factor, ColorScheme::charge, ColorScheme::index, ColorScheme::uniform, ColorScheme::per_atom})
    if (n == to_string(s)) return s;
  return std::nullopt;
}

namespace {

// Residue classes as biochemists colour them: hydrophobic, polar, acidic, basic.
Rgba residue_type_color(const std::string& r) {
  static const std::string hydrophobic = " ALA VAL LEU ILE MET PHE TRP PRO GLY CYS ";
  static const std::string polar = " SER THR ASN GLN TYR HIS HID HIE HIP ";
  static const std::string acidic = " ASP GLU ";
  static const std::string basic = " LYS ARG ";
  std::string key = " " + r + " ";
  if (hydrophobic.find(key) != std::string::npos) return pack_rgba(230, 230, 230);
  if (polar.find(key) != std::string::npos) return pack_rgba(60, 200, 60);
  if (acidic.find(key) != std::string::npos) return pack_rgba(230, 40, 40);
  if (basic.find(key) != std::string::npos) return pack_rgba(40, 90, 230);
  return pack_rgba(200, 160, 100);
}

std::vector<Rgba> scalar_colors(std::span<const float> v, float lo, float hi, Ramp ramp, bool symmetric) {
  if (lo == hi && !v.empty()) {
    auto [a, b] = std::minmax_element(v.begin(), v.end());
    lo = *a;
    hi = *b;
    if (symmetric) { hi = std::max(std::abs(lo), std::abs(hi)); lo = -hi; }
  }
  float span = hi > lo ? hi - lo : 1.0f;
  std::vector<Rgba> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = ramp_color(ramp, (v[i] - lo) / span);
  return out;
}

}  // namespace

std::vector<Rgba> color_atoms(const Molecule& mol, const ColorParams& p) {
  const std::size_t n = mol.atom_count();
  std::vector<Rgba> out(n, p.uniform);
  switch (p.scheme) {
    case ColorScheme::element:
      for (std::size_t i = 0; i < n; ++i) out[i] = element_color(mol.element[i]);
      break;
    case ColorScheme::chain:
      for (std::size_t i = 0; i < n; ++i) out[i] = categorical_color(mol.residue_of(i).chain);
      break;
    case ColorScheme::residue_type:
      for (std::size_t i = 0; i < n; ++i) out[i] = residue_type_color(mol.resname(i));
      break;
    case ColorScheme::secondary_structure:
      for (std::size_t i = 0; i < n; ++i) {
        switch (mol.residue_of(i).ss) {
          case SecondaryStructure::helix: out[i] = pack_rgba(230, 50, 120); break;
          case SecondaryStructure::strand: out[i] = pack_rgba(250, 200, 0); break;
          case SecondaryStructure::turn: out[i] = pack_rgba(90, 160, 230); break;
          case SecondaryStructure::coil: out[i] = pack_rgba(230, 230, 230); break;
        }
      }
      break;
    case ColorScheme::b_factor: return scalar_colors(mol.b_factor, p.range_min, p.range_max, Ramp::blue_white_red, false);
    case ColorScheme::charge: return scalar_colors(mol.charge, p.range_min, p.range_max, Ramp::blue_white_red, true);
    case ColorScheme::per_atom:
      if (p.per_atom.size() == n) return scalar_colors(p.per_atom, p.range_min, p.range_max, Ramp::viridis, false);
      break;
    case ColorScheme::index:
      for (std::size_t i = 0; i < n; ++i) out[i] = ramp_color(Ramp::rainbow, n > 1 ? double(i) / double(n - 1) : 0.0);
      break;
    case ColorScheme::uniform: break;
  }
  return out;
}

}  // namespace tessera::mol
