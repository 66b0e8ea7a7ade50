#include "tessera/app/layers/cartoon_colors.hpp"

#include <algorithm>
#include <limits>

#include "tessera/core/palette.hpp"
#include "tessera/mol/structure/color_scheme.hpp"

namespace tessera::app {

namespace {

bool is_polymer(const mol::Molecule& m, const mol::Residue& r) {
  if (r.atom_count == 0) return false;
  const auto c = m.classification[r.first_atom];
  return c == mol::AtomClass::protein || c == mol::AtomClass::nucleic;
}

// Mean of a per-atom value over each residue, mapped on `ramp` across the polymer residues' range.
std::vector<Rgba> scalar_per_residue(const mol::Molecule& m, std::span<const float> v, Ramp ramp, Rgba fallback) {
  std::vector<Rgba> out(m.residue_count(), fallback);
  if (v.size() != m.atom_count()) return out;
  std::vector<float> mean(m.residue_count(), 0.0f);
  float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
  for (std::size_t r = 0; r < m.residue_count(); ++r) {
    const auto& res = m.residues[r];
    if (res.atom_count == 0) continue;
    double sum = 0;
    for (std::uint32_t a = res.first_atom; a < res.first_atom + res.atom_count; ++a) sum += v[a];
    mean[r] = float(sum / res.atom_count);
    if (is_polymer(m, res)) lo = std::min(lo, mean[r]), hi = std::max(hi, mean[r]);
  }
  if (lo > hi) return out;  // no polymer residue: nothing of the cartoon to colour
  const float span = hi > lo ? hi - lo : 1.0f;
  for (std::size_t r = 0; r < m.residue_count(); ++r) out[r] = ramp_color(ramp, (mean[r] - lo) / span);
  return out;
}

}  // namespace

std::vector<Rgba> cartoon_residue_colors(const mol::Molecule& m, const CartoonRepresentation& rep,
                                         std::span<const mol::SecondaryStructure> ss, std::span<const float> per_atom) {
  const std::size_t n = m.residue_count();
  std::vector<Rgba> out(n, rep.uniform_color);
  switch (rep.color) {
    case CartoonColorBy::secondary_structure:
      for (std::size_t r = 0; r < n; ++r) {
        switch (ss.size() == n ? ss[r] : m.residues[r].ss) {
          case mol::SecondaryStructure::helix: out[r] = rep.helix_color; break;
          case mol::SecondaryStructure::strand: out[r] = rep.sheet_color; break;
          case mol::SecondaryStructure::turn: out[r] = rep.turn_color; break;
          case mol::SecondaryStructure::coil: out[r] = rep.coil_color; break;
        }
      }
      break;
    case CartoonColorBy::rainbow:  // along each chain, over its polymer residues only
      for (const auto& c : m.chains) {
        std::vector<std::uint32_t> run;
        for (std::uint32_t r = c.first_residue; r < c.first_residue + c.residue_count; ++r)
          if (is_polymer(m, m.residues[r])) run.push_back(r);
        for (std::size_t k = 0; k < run.size(); ++k)
          out[run[k]] = ramp_color(Ramp::rainbow, run.size() > 1 ? double(k) / double(run.size() - 1) : 0.0);
      }
      break;
    case CartoonColorBy::chain:  // as the atom representations colour chains
      for (std::size_t r = 0; r < n; ++r) out[r] = categorical_color(m.residues[r].chain);
      break;
    case CartoonColorBy::residue_type: {
      const auto atoms = mol::color_atoms(m, {.scheme = mol::ColorScheme::residue_type});
      for (std::size_t r = 0; r < n; ++r)
        if (m.residues[r].atom_count) out[r] = atoms[m.residues[r].first_atom];
      break;
    }
    case CartoonColorBy::b_factor: return scalar_per_residue(m, m.b_factor, Ramp::blue_white_red, rep.uniform_color);
    case CartoonColorBy::per_atom: return scalar_per_residue(m, per_atom, Ramp::viridis, rep.uniform_color);
    case CartoonColorBy::uniform: break;
  }
  return out;
}

}  // namespace tessera::app
