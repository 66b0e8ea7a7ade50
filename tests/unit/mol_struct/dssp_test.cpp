// DSSP on crambin against the HELIX/SHEET records of the same file (assigned by the depositors).
#include <gtest/gtest.h>

#include "tessera/io/mol/structure.hpp"
#include "tessera/mol/structure/secondary_structure.hpp"
#include "test_paths.hpp"

using namespace tessera;

TEST(Dssp, Crambin_AgreesWithHelixSheetRecords) {
  auto m = io::read_structure(test::shared_data("mol/pdb/1crn.pdb"));
  ASSERT_EQ(m.ss_source, mol::SecondarySource::file);
  auto r = mol::compute_dssp(m);
  ASSERT_EQ(r.per_residue.size(), m.residue_count());
  EXPECT_GT(r.hbonds, 20u);
  // Compare helix / strand / other (turn counts as other: HELIX/SHEET records have no turns).
  auto collapse = [](mol::SecondaryStructure s) {
    return s == mol::SecondaryStructure::turn ? mol::SecondaryStructure::coil : s;
  };
  std::size_t agree = 0;
  std::string ours, file;
  for (std::size_t i = 0; i < m.residue_count(); ++i) {
    agree += collapse(r.per_residue[i]) == collapse(m.residues[i].ss);
    ours += mol::to_char(r.per_residue[i]);
    file += mol::to_char(m.residues[i].ss);
  }
  const double frac = double(agree) / double(m.residue_count());
  RecordProperty("agreement", std::to_string(frac));
  std::printf("file %s\ndssp %s\nagreement %.1f%%\n", file.c_str(), ours.c_str(), 100 * frac);
  EXPECT_GE(frac, 0.78);  // 80.4% measured: records and DSSP differ at helix ends and strand ends
  // Both helices are found in their middle.
  EXPECT_EQ(r.per_residue[12], mol::SecondaryStructure::helix);
  EXPECT_EQ(r.per_residue[26], mol::SecondaryStructure::helix);
  // The two-stranded antiparallel sheet (1-4 with 32-35) is found.
  EXPECT_EQ(r.per_residue[2], mol::SecondaryStructure::strand);
  EXPECT_EQ(r.per_residue[32], mol::SecondaryStructure::strand);
}

TEST(Dssp, NoProtein_AllCoil) {
  auto m = io::read_structure(test::shared_data("mol/traj/tip3p_300K_1ATM.pdb"));
  auto r = mol::compute_dssp(m);
  for (auto s : r.per_residue) EXPECT_EQ(s, mol::SecondaryStructure::coil);
  EXPECT_EQ(r.hbonds, 0u);
}
