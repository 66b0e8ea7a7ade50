#include "tessera/mol/cartoon/cartoon_topology.hpp"

#include <algorithm>
#include <string_view>

namespace tessera::mol {

namespace {

struct BackboneAtoms {
  std::int32_t n = -1, ca = -1, c = -1, o = -1, p = -1;
};

// First atom of each name: an alternate location the reader kept beside the first is ignored.
BackboneAtoms find_backbone(const Molecule& mol, const Residue& res) {
  BackboneAtoms b;
  const std::size_t end = std::min<std::size_t>(std::size_t(res.first_atom) + res.atom_count, mol.name.size());
  for (std::size_t a = res.first_atom; a < end; ++a) {
    const std::string_view nm = mol.name[a];
    std::int32_t* slot = nm == "CA" ? &b.ca : nm == "C" ? &b.c : nm == "O" ? &b.o : nm == "N" ? &b.n : nm == "P" ? &b.p : nullptr;
    // OT1 / O1 name the first carboxyl oxygen of a C terminus in some force fields.
    if (!slot && (nm == "OT1" || nm == "O1")) slot = &b.o;
    if (slot && *slot < 0) *slot = std::int32_t(a);
  }
  return b;
}

}  // namespace

CartoonTopology build_cartoon_topology(const Molecule& mol) {
  CartoonTopology t;
  t.atom_count = mol.atom_count();
  t.residue_count = mol.residue_count();
  if (mol.classification.size() != mol.atom_count() || mol.name.size() != mol.atom_count()) return t;
  t.residues.reserve(mol.residue_count());
  t.trace.reserve(mol.residue_count());
  t.carbon.reserve(mol.residue_count());
  t.oxygen.reserve(mol.residue_count());
  bool open = false;  // the last run may take the next residue
  for (std::uint32_t ri = 0; ri < mol.residues.size(); ++ri) {
    const Residue& res = mol.residues[ri];
    if (res.atom_count == 0 || res.first_atom >= mol.atom_count()) {
      open = false;
      continue;
    }
    const AtomClass cls = mol.classification[res.first_atom];
    const BackboneAtoms b = find_backbone(mol, res);
    bool nucleic = false;
    std::int32_t trace = -1;
    if (cls == AtomClass::protein) {
      trace = b.ca;
    } else if (cls == AtomClass::nucleic) {
      trace = b.p;
      nucleic = true;
    } else if (cls == AtomClass::ligand && b.n >= 0 && b.ca >= 0 && b.c >= 0) {
      trace = b.ca;  // a modified amino acid (MSE, ...) continues its chain
    } else {
      open = false;  // water, ion, ligand: not drawn, not counted
      continue;
    }
    if (trace < 0) {
      ++t.residues_skipped;
      open = false;
      continue;
    }
    if (!open || t.runs.back().chain != res.chain || t.runs.back().nucleic != nucleic)
      t.runs.push_back({std::uint32_t(t.residues.size()), 0, res.chain, nucleic});
    open = true;
    ++t.runs.back().count;
    t.residues.push_back(ri);
    t.trace.push_back(std::uint32_t(trace));
    t.carbon.push_back(nucleic ? -1 : b.c);
    t.oxygen.push_back(nucleic ? -1 : b.o);
  }
  return t;
}

}  // namespace tessera::mol
