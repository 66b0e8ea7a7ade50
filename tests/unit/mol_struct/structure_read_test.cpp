// Reading real structure files: counts against the data README and MDAnalysis, cross-format
// agreement (PDB vs mmCIF of the same entry), file charges/radii, and located errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include <glm/glm.hpp>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <numeric>
#include <random>

#include "tessera/core/status.hpp"
#include "tessera/io/mol/structure.hpp"
#include "tessera/mol/structure/element.hpp"
#include "test_paths.hpp"

using namespace tessera;
using tessera::test::shared_data;

TEST(StructureRead, Crambin_PdbCountsAndFileSecondaryStructure) {
  auto m = io::read_structure(shared_data("mol/pdb/1crn.pdb"));
  EXPECT_EQ(m.atom_count(), 327u);
  EXPECT_EQ(m.residue_count(), 46u);
  EXPECT_EQ(m.chain_count(), 1u);
  EXPECT_EQ(m.chains[0].name, "A");
  EXPECT_EQ(m.ss_source, mol::SecondarySource::file);
  // HELIX 7-19, 23-30; SHEET 1-4, 32-35 (resid = index + 1 in crambin).
  EXPECT_EQ(m.residues[6].ss, mol::SecondaryStructure::helix);
  EXPECT_EQ(m.residues[18].ss, mol::SecondaryStructure::helix);
  EXPECT_EQ(m.residues[19].ss, mol::SecondaryStructure::coil);
  EXPECT_EQ(m.residues[0].ss, mol::SecondaryStructure::strand);
  EXPECT_EQ(m.residues[34].ss, mol::SecondaryStructure::strand);
  // First atom: ATOM 1 N THR A 1 17.047 14.099 3.625 1.00 13.79 N
  EXPECT_EQ(m.name[0], "N");
  EXPECT_EQ(m.resname(0), "THR");
  EXPECT_EQ(m.element[0], 7);
  EXPECT_NEAR(m.positions[0].x, 17.047f, 1e-4f);
  EXPECT_NEAR(m.positions[0].z, 3.625f, 1e-4f);
  EXPECT_NEAR(m.b_factor[0], 13.79f, 1e-4f);
  EXPECT_FLOAT_EQ(m.radius[0], 1.55f);  // Bondi N
  for (auto c : m.classification) EXPECT_EQ(c, mol::AtomClass::protein);
  EXPECT_TRUE(m.has_cell);
  EXPECT_NEAR(m.cell_lengths.x, 40.96f, 1e-3f);
}

TEST(StructureRead, Crambin_MmcifMatchesPdb) {
  auto p = io::read_structure(shared_data("mol/pdb/1crn.pdb"));
  auto c = io::read_structure(shared_data("mol/pdb/1CRN.cif"));
  ASSERT_EQ(c.atom_count(), p.atom_count());
  EXPECT_EQ(c.residue_count(), p.residue_count());
  EXPECT_EQ(c.ss_source, mol::SecondarySource::file);
  for (std::size_t i = 0; i < p.atom_count(); ++i) {
    EXPECT_EQ(c.name[i], p.name[i]) << i;
    EXPECT_EQ(c.element[i], p.element[i]) << i;
    EXPECT_LT(glm::distance(c.positions[i], p.positions[i]), 1e-3f) << i;
  }
  for (std::size_t r = 0; r < p.residue_count(); ++r) EXPECT_EQ(c.residues[r].ss, p.residues[r].ss) << r;
}

TEST(StructureRead, GroEL_GzCountsAndChains) {
  auto m = io::read_structure(shared_data("mol/pdb/1aon.pdb.gz"));
  EXPECT_EQ(m.atom_count(), 58870u);
  std::set<std::string> names;
  for (const auto& c : m.chains) names.insert(c.name);
  EXPECT_EQ(names.size(), 21u);
  EXPECT_GT(m.bonds.size(), m.atom_count() * 9 / 10);
}

TEST(StructureRead, AdkPsf_TopologyChargesMassesBonds) {
  auto m = io::read_structure(shared_data("mol/traj/adk.psf"));
  EXPECT_EQ(m.atom_count(), 3341u);
  EXPECT_EQ(m.residue_count(), 214u);
  EXPECT_FALSE(m.has_coordinates);
  EXPECT_TRUE(m.has_file_charges);
  EXPECT_EQ(m.bonds.size(), 3365u);  // !NBOND
  EXPECT_NEAR(m.charge[0], -0.30f, 1e-6f);
  EXPECT_NEAR(m.mass[0], 14.007f, 1e-4f);
  EXPECT_EQ(m.element[0], 7);
  EXPECT_EQ(m.element[1], 1);
  EXPECT_EQ(m.chains[0].segid, "4AKE");
  const double q = std::accumulate(m.charge.begin(), m.charge.end(), 0.0);
  EXPECT_NEAR(q, std::round(q), 1e-3);  // integral net charge
}

TEST(StructureRead, AdkGroAndPqr_SameAtomsChargesAndRadii) {
  auto g = io::read_structure(shared_data("mol/traj/adk_oplsaa.gro"));
  auto q = io::read_structure(shared_data("mol/traj/adk_oplsaa.pqr"));
  ASSERT_EQ(g.atom_count(), 47681u);
  ASSERT_EQ(q.atom_count(), 47681u);
  EXPECT_EQ(g.residue_count(), q.residue_count());
  EXPECT_TRUE(q.has_file_radii);
  EXPECT_TRUE(q.has_file_charges);
  EXPECT_TRUE(g.has_cell);
  EXPECT_NEAR(g.cell_lengths.x, 80.017f, 1e-2f);
  for (std::size_t i = 0; i < g.atom_count(); ++i)
    ASSERT_LT(glm::distance(g.positions[i], q.positions[i]), 1e-3f) << i;  // nm*10 vs Å with 3 decimals
  // ATOM 1 N MET s 1 52.020 43.560 31.550 -0.3000 1.5500
  EXPECT_FLOAT_EQ(q.charge[0], -0.3f);
  EXPECT_FLOAT_EQ(q.radius[0], 1.55f);
  std::size_t water = 0, ions = 0;
  for (auto c : g.classification) { water += c == mol::AtomClass::water; ions += c == mol::AtomClass::ion; }
  EXPECT_EQ(water, 11084u * 4);
  EXPECT_EQ(ions, 4u);
  // The PQR carries Bondi radii by element: our table agrees for every real atom.
  for (std::size_t i = 0; i < q.atom_count(); ++i) {
    if (q.element[i] != 0) {
      ASSERT_FLOAT_EQ(mol::vdw_radius(q.element[i]), q.radius[i]) << i << " " << q.name[i];
    }
  }
}

TEST(StructureRead, Tem1Pqr_NetChargeIsIntegral) {
  auto q = io::read_structure(shared_data("mol/traj/tem1/tem1_water.pqr"));
  EXPECT_EQ(q.atom_count(), 29616u);
  const double total = std::accumulate(q.charge.begin(), q.charge.end(), 0.0);
  EXPECT_NEAR(total, 0.0, 2e-3);  // REMARK total charge +0.0000 e
}

TEST(StructureRead, MultiModelPdb_FirstModelAndCount) {
  auto m = io::read_structure(shared_data("mol/pdb/nmr_neopetrosiamide.pdb"));
  EXPECT_EQ(m.atom_count(), 392u);
  EXPECT_EQ(m.model_count, 24);
}

TEST(StructureRead, Errors_AreLocated) {
  EXPECT_THROW(io::read_structure(shared_data("mol/pdb/nope.pdb")), Error);
  EXPECT_THROW(io::read_structure("x.xyz"), Error);
  try {
    io::read_structure_text("t\n2\n    1SOL     OW    1   1.0x0   2.000   3.000\n", io::StructureFormat::gro, "w.gro");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_EQ(e.where().column, 21);
    EXPECT_NE(std::string(e.what()).find("1.0x0"), std::string::npos);
  }
  try {
    io::read_structure_text("t\n2\n    1SOL     OW    1   1.000   2.000   3.000\n", io::StructureFormat::gro, "w.gro");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.where().line, 4);
  }
  try {
    io::read_structure_text("ATOM 1 N MET 1 1.0 2.0 3.0 -0.3\n", io::StructureFormat::pqr, "a.pqr");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.where().line, 1);
  }
  try {
    io::read_structure_text("ATOM 1 N MET 1 1.0 2.0 abc -0.3 1.5\n", io::StructureFormat::pqr, "a.pqr");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.where().column, 24);
  }
  EXPECT_THROW(io::read_structure_text("HEADER\nEND\n", io::StructureFormat::pdb, "e.pdb"), ParseError);
  EXPECT_THROW(io::read_structure_text("PSF\n\n   2 !NATOM\n 1 A 1 ALA N NH1 -0.3 14.0 0\n", io::StructureFormat::psf, "t.psf"),
               ParseError);
}

TEST(StructureRead, AltLocs_FirstOnly) {
  const char* pdb =
      "ATOM      1  N   SER A   1       0.000   0.000   0.000  1.00 10.00           N\n"
      "ATOM      2  CA ASER A   1       1.450   0.000   0.000  0.60 10.00           C\n"
      "ATOM      3  CA BSER A   1       1.460   0.100   0.000  0.40 10.00           C\n"
      "ATOM      4  C   SER A   1       2.000   1.400   0.000  1.00 10.00           C\n"
      "HETATM    5 ZN    ZN A 101       9.000   9.000   9.000  1.00 10.00          ZN\n"
      "CONECT    1    4\n"
      "END\n";
  auto m = io::read_structure_text(pdb, io::StructureFormat::pdb, "alt.pdb");
  ASSERT_EQ(m.atom_count(), 4u);
  EXPECT_NEAR(m.positions[1].x, 1.45f, 1e-5f);
  EXPECT_NEAR(m.occupancy[1], 0.6f, 1e-5f);
  EXPECT_EQ(m.classification[3], mol::AtomClass::ion);
  EXPECT_EQ(m.hetatm[3], 1);
  EXPECT_EQ(m.element[3], 30);
  // CONECT 1-4 (N..C, 2.4 Å: not a distance bond; serial 4 is index 2) kept beside N-CA, CA-C.
  bool conect = false;
  for (auto b : m.bonds) conect |= (b.a == 0 && b.b == 2);
  EXPECT_TRUE(conect);
  EXPECT_EQ(m.bonds.size(), 3u);
}

TEST(StructureRead, WrappedResids_KeepFileOrderAndResidues) {
  // MD files restart resids (9999 -> 0); gemmi would merge the second "HOH 1" into the first.
  const char* pdb =
      "ATOM      1  OH2 HOH W   1       0.000   0.000   0.000  1.00  0.00      WAT  O\n"
      "ATOM      2  OH2 HOH W   2       3.000   0.000   0.000  1.00  0.00      WAT  O\n"
      "ATOM      3  OH2 HOH W   1       6.000   0.000   0.000  1.00  0.00      WAT  O\n"
      "END\n";
  auto m = io::read_structure_text(pdb, io::StructureFormat::pdb, "wrap.pdb");
  ASSERT_EQ(m.atom_count(), 3u);
  EXPECT_EQ(m.residue_count(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(m.serial[i], i + 1);
    EXPECT_FLOAT_EQ(m.positions[i].x, 3.0f * i);
  }
  EXPECT_EQ(m.classification[2], mol::AtomClass::water);
}

namespace {

// What a prefix of a file holds, counted from the text alone: complete lines, and the atom records
// among them (PDB/PQR ATOM/HETATM lines; GRO lines 3..2+N; PSF lines after !NATOM; mmCIF
// ATOM/HETATM rows of the atom_site loop); `partial` is the cut line.
struct Prefix {
  std::size_t complete_lines = 0, atoms = 0;
  std::string partial;
  bool partial_is_atom = false;
};

Prefix count_prefix(const std::string& text, io::StructureFormat fmt) {
  Prefix p;
  std::size_t psf_atoms_left = 0, gro_atoms = 0;
  bool psf_in_atoms = false;
  std::size_t start = 0;
  for (;;) {
    const std::size_t nl = text.find('\n', start);
    const std::string line = text.substr(start, nl == std::string::npos ? std::string::npos : nl - start);
    const std::size_t n = p.complete_lines + 1;  // 1-based number of this line
    bool atom = false;
    switch (fmt) {
      case io::StructureFormat::pdb:
      case io::StructureFormat::pqr:
      case io::StructureFormat::mmcif: atom = line.rfind("ATOM", 0) == 0 || line.rfind("HETATM", 0) == 0; break;
      case io::StructureFormat::gro:
        if (n == 2 && nl != std::string::npos) gro_atoms = std::stoul(line);
        atom = n >= 3 && n < 3 + gro_atoms;
        break;
      case io::StructureFormat::psf:
        if (psf_in_atoms && psf_atoms_left) { atom = true; --psf_atoms_left; }
        if (line.find("!NATOM") != std::string::npos && nl != std::string::npos) { psf_in_atoms = true; psf_atoms_left = std::stoul(line); }
        break;
      default: break;
    }
    if (nl == std::string::npos) {
      p.partial = line;
      p.partial_is_atom = atom;
      return p;
    }
    ++p.complete_lines;
    p.atoms += atom;
    start = nl + 1;
  }
}

// "FILE:LINE:..." -> LINE, or 0 when the message names no line.
std::size_t line_of(const std::string& msg, const std::string& file) {
  if (msg.rfind(file + ":", 0) != 0) return 0;
  const char* q = msg.c_str() + file.size() + 1;
  return std::isdigit(static_cast<unsigned char>(*q)) ? std::strtoul(q, nullptr, 10) : 0;
}

}  // namespace

// Every prefix of a real file either reads exactly the atom records it holds complete (counted from
// the text), or fails naming the file and the line where it was cut. GRO and PSF declare their atom
// count, so any cut inside the atom block fails at the cut line.
TEST(StructureRead, PrefixesReadTheCompleteAtomsOrFailAtTheCutLine) {
  const char* files[] = {"mol/pdb/1crn.pdb", "mol/traj/adk_oplsaa.pqr", "mol/traj/md.gro", "mol/traj/adk.psf", "mol/pdb/1CRN.cif"};
  std::mt19937 rng(11);
  for (const std::string f : files) {
    SCOPED_TRACE(f);
    std::ifstream in(shared_data(f), std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    const auto fmt = io::structure_format_from_path(f);
    const Prefix whole = count_prefix(text, fmt);
    ASSERT_EQ(io::read_structure_text(text, fmt, f).atom_count(), whole.atoms);
    // Cut points: random, and at, just after and mid-way through a line in the middle of the atoms.
    std::vector<std::size_t> cuts;
    const std::size_t mid = text.find('\n', text.size() / 2) + 1;
    for (std::size_t k : {0, 1, 6, 30, 56}) cuts.push_back(mid + k);
    for (int trial = 0; trial < 30; ++trial) cuts.push_back(std::uniform_int_distribution<std::size_t>(0, text.size() - 1)(rng));
    int ok = 0, failed = 0;
    for (std::size_t cut : cuts) {
      const std::string t = text.substr(0, cut);
      const Prefix p = count_prefix(t, fmt);
      SCOPED_TRACE("cut at byte " + std::to_string(cut) + ", line " + std::to_string(p.complete_lines + 1) + " \"" + p.partial.substr(0, 40) + "\"");
      const bool declared = fmt == io::StructureFormat::gro || fmt == io::StructureFormat::psf;
      const bool inside_declared_atoms = declared && p.atoms + (p.partial_is_atom ? 1 : 0) < whole.atoms &&
                                         (p.atoms > 0 || p.partial_is_atom || p.complete_lines >= 1);
      try {
        const auto m = io::read_structure_text(t, fmt, f);
        ++ok;
        m.validate();
        EXPECT_FALSE(inside_declared_atoms) << "a cut inside the declared atoms read " << m.atom_count() << " atoms";
        if (p.partial.empty() || !p.partial_is_atom) {
          EXPECT_EQ(m.atom_count(), p.atoms);
        } else {
          // A cut atom line read without an error must be whole enough to count (PDB columns 31-54
          // complete); dropping it silently would lose an atom.
          EXPECT_EQ(m.atom_count(), p.atoms + 1);
        }
      } catch (const Error& e) {
        ++failed;
        const std::string msg = e.what();
        // issue 9: an empty mmCIF gives "vector::_M_range_check" after the file name today; the
        // library's text will not reach the user.
        ASSERT_EQ(msg.rfind(f + ":", 0), 0u) << msg;
        const std::size_t line = line_of(msg, f);
        if (p.atoms == 0 && !p.partial_is_atom) continue;  // "no atoms": may name no line
        // PDB and PQR records stand alone: only a cut atom line can fail.
        if (fmt == io::StructureFormat::pdb || fmt == io::StructureFormat::pqr) {
          EXPECT_TRUE(p.partial_is_atom) << msg;
        }
        if (fmt == io::StructureFormat::mmcif) {
          // gemmi names the line where the cut atom_site loop starts.
          // issue 9: today the location is printed twice ("1CRN.cif:542: 1CRN.cif:542:1: Wrong number
          // of values in the loop"); it will be one file:line:col and what was expected.
          EXPECT_GT(line, 0u) << msg;
          EXPECT_LE(line, p.complete_lines + 1) << msg;
          continue;
        }
        // The cut line, or the next one when the cut line still held a whole atom record.
        if (line) {
          EXPECT_TRUE(line == p.complete_lines + 1 || (p.partial_is_atom && line == p.complete_lines + 2)) << msg;
        } else {
          EXPECT_FALSE(declared) << "no line in: " << msg;
        }
      } catch (const std::exception& e) {
        ADD_FAILURE() << "non-tessera exception " << e.what();
      }
    }
    if (fmt != io::StructureFormat::gro) {
      EXPECT_GT(ok, 0);  // a GRO cut anywhere misses declared atoms
    }
    EXPECT_GT(failed, 0);
  }
}

// Bytes replaced at random: a Molecule that validates (and holds no more atoms than the text has
// atom-like lines), or an error naming the file. Never another exception.
TEST(StructureRead, CorruptBytesGiveAValidMoleculeOrAnErrorNamingTheFile) {
  const char* files[] = {"mol/pdb/1crn.pdb", "mol/traj/adk_oplsaa.pqr", "mol/traj/md.gro", "mol/traj/adk.psf", "mol/pdb/1CRN.cif"};
  std::mt19937 rng(11);
  for (const std::string f : files) {
    SCOPED_TRACE(f);
    std::ifstream in(shared_data(f), std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const auto fmt = io::structure_format_from_path(f);
    const std::size_t lines = std::size_t(std::count(text.begin(), text.end(), '\n')) + 1;
    int ok = 0, failed = 0;
    for (int trial = 0; trial < 20; ++trial) {
      std::string t = text;
      for (int k = 0; k < 20; ++k) t[std::uniform_int_distribution<std::size_t>(0, t.size() - 1)(rng)] = char(rng());
      try {
        const auto m = io::read_structure_text(t, fmt, f);
        m.validate();
        EXPECT_LE(m.atom_count(), lines);
        ++ok;
      } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()).rfind(f + ":", 0), 0u) << e.what();
        ++failed;
      } catch (const std::exception& e) {
        ADD_FAILURE() << "trial " << trial << ": non-tessera exception " << e.what();
      }
    }
    EXPECT_EQ(ok + failed, 20);
  }
}
