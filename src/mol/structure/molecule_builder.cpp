#include "tessera/mol/structure/molecule_builder.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "tessera/mol/structure/element.hpp"

namespace tessera::mol {
namespace {

bool in(std::string_view s, std::initializer_list<std::string_view> list) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

// Residue names of amino acids: PDB standard, common modified ones, and the CHARMM, AMBER, OPLS
// and GROMOS force-field variants (protonation states and terminal forms).
bool protein_name(std::string_view r) {
  static const std::initializer_list<std::string_view> names = {
      "ALA", "ARG", "ASN", "ASP", "CYS", "GLN", "GLU", "GLY", "HIS", "ILE", "LEU", "LYS", "MET",
      "PHE", "PRO", "SER", "THR", "TRP", "TYR", "VAL", "MSE", "SEC", "PYL",
      "HSD", "HSE", "HSP", "ALAD", "ARGN", "ASPH", "CYS2", "CYSH", "QLN", "PGLU", "GLUH", "HIS1",
      "HISD", "HISE", "HISH", "LYSH", "ASN1", "CYS1", "HISA", "HISB", "HIS2", "HID", "HIE", "HIP",
      "ORN", "DAB", "LYN", "HYP", "CYM", "CYX", "ASH", "GLH", "ACE", "NME", "ASF", "CME"};
  if (in(r, names)) return true;
  // AMBER terminal residues: N/C prefix on a standard or protonation-state name.
  if (r.size() == 4 && (r[0] == 'N' || r[0] == 'C')) {
    std::string_view base = r.substr(1);
    return in(base, {"ALA", "GLY", "SER", "THR", "LEU", "ILE", "VAL", "ASN", "GLN", "ARG", "HID",
                     "HIE", "HIP", "TRP", "PHE", "TYR", "GLU", "ASP", "LYS", "PRO", "CYS", "CYX",
                     "MET", "ASF"});
  }
  return false;
}

bool nucleic_name(std::string_view r) {
  return in(r, {"ADE", "URA", "CYT", "GUA", "THY", "DA", "DC", "DG", "DT", "DU", "RA", "RU", "RG", "RC",
                "A", "T", "U", "C", "G", "I", "DI", "DA5", "DC5", "DG5", "DT5", "DA3", "DC3", "DG3",
                "DT3", "RA5", "RU5", "RG5", "RC5", "RA3", "RU3", "RG3", "RC3"});
}

bool water_name(std::string_view r) {
  return in(r, {"HOH", "WAT", "H2O", "DOD", "SOL", "TIP", "TIP3", "TIP4", "TIP5", "T3P", "T4P",
                "T5P", "SPC", "SPCE", "SWM4", "TP3", "OH2"});
}

bool ion_name(std::string_view r) {
  return in(r, {"NA", "NA+", "SOD", "K", "K+", "POT", "CL", "CL-", "CLA", "MG", "MG2", "CA", "CAL",
                "ZN", "ZN2", "CS", "CES", "LI", "LIT", "RB", "BR", "IOD", "I", "F", "MN", "FE",
                "FE2", "CO", "NI", "CU", "CU1", "CD", "HG", "SR", "BA", "AL"});
}

bool ion_element(int z) {
  switch (z) {
    case 3: case 9: case 11: case 12: case 13: case 17: case 19: case 20: case 25: case 26:
    case 27: case 28: case 29: case 30: case 35: case 37: case 38: case 48: case 53: case 55:
    case 56: case 80:
      return true;
    default: return false;
  }
}

}  // namespace

AtomClass classify_residue(std::string_view resname, std::size_t atom_count, int first_element) {
  if (protein_name(resname)) return AtomClass::protein;
  if (nucleic_name(resname)) return AtomClass::nucleic;
  if (water_name(resname)) return AtomClass::water;
  if (atom_count == 1 && (ion_name(resname) || ion_element(first_element))) return AtomClass::ion;
  return AtomClass::ligand;
}

void classify_atoms(Molecule& mol) {
  mol.classification.resize(mol.atom_count(), AtomClass::ligand);
  for (const Residue& r : mol.residues) {
    const AtomClass c = classify_residue(r.name, r.atom_count, r.atom_count ? mol.element[r.first_atom] : 0);
    std::fill_n(mol.classification.begin() + r.first_atom, r.atom_count, c);
  }
}

void MoleculeBuilder::reserve(std::size_t n) {
  mol_.positions.reserve(n); mol_.element.reserve(n); mol_.radius.reserve(n); mol_.name.reserve(n);
  mol_.residue.reserve(n); mol_.serial.reserve(n); mol_.b_factor.reserve(n); mol_.occupancy.reserve(n);
  mol_.charge.reserve(n); mol_.mass.reserve(n); mol_.hetatm.reserve(n);
}

void MoleculeBuilder::add_atom(const AtomRecord& a) {
  const bool new_chain = !any_ || a.chain != last_chain_ || a.segid != last_segid_;
  if (new_chain) {
    Chain c;
    c.name = a.chain;
    c.segid = a.segid;
    c.first_residue = std::uint32_t(mol_.residues.size());
    mol_.chains.push_back(std::move(c));
    last_chain_ = a.chain;
    last_segid_ = a.segid;
  }
  bool new_residue = new_chain;
  if (!new_residue) {
    const Residue& r = mol_.residues.back();
    new_residue = r.resid != a.resid || r.insertion_code != a.insertion_code || r.name != a.resname;
  }
  if (new_residue) {
    Residue r;
    r.name = a.resname;
    r.resid = a.resid;
    r.insertion_code = a.insertion_code;
    r.chain = std::uint32_t(mol_.chains.size() - 1);
    r.first_atom = std::uint32_t(mol_.atom_count());
    mol_.residues.push_back(std::move(r));
    ++mol_.chains.back().residue_count;
  }
  any_ = true;
  ++mol_.residues.back().atom_count;
  const int z = a.element >= 0 ? a.element : guess_element(a.name, a.resname);
  mol_.positions.push_back(a.position);
  mol_.element.push_back(std::uint8_t(std::clamp(z, 0, max_atomic_number)));
  mol_.radius.push_back(std::isnan(a.radius) ? vdw_radius(z) : a.radius);
  mol_.name.push_back(a.name);
  mol_.residue.push_back(std::uint32_t(mol_.residues.size() - 1));
  mol_.serial.push_back(a.serial);
  mol_.b_factor.push_back(a.b_factor);
  mol_.occupancy.push_back(a.occupancy);
  mol_.charge.push_back(a.charge);
  mol_.mass.push_back(std::isnan(a.mass) ? atomic_mass(z) : a.mass);
  mol_.hetatm.push_back(a.hetatm ? 1 : 0);
}

Molecule MoleculeBuilder::finish() {
  classify_atoms(mol_);
  Molecule out = std::move(mol_);
  mol_ = Molecule{};
  any_ = false;
  last_chain_.clear();
  last_segid_.clear();
  return out;
}

}  // namespace tessera::mol
