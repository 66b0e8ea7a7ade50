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

// A trajectory frame is other positions of the same atoms: DSSP reads those, not mol.positions.
// A rigid motion keeps every H-bond (same codes); stretching the backbone apart breaks them all.
TEST(Dssp, FramePositions_AreTheOnesRead) {
  auto m = io::read_structure(test::shared_data("mol/pdb/1crn.pdb"));
  const auto base = mol::compute_dssp(m);
  std::vector<glm::vec3> moved(m.positions);
  for (auto& p : moved) p = glm::vec3(-p.y, p.x, p.z) + glm::vec3(40.0f, -7.0f, 3.0f);  // 90 deg about z, shifted
  const auto rigid = mol::compute_dssp(m, moved);
  EXPECT_TRUE(rigid.status.ok());
  EXPECT_EQ(rigid.dssp_code, base.dssp_code);
  EXPECT_EQ(rigid.hbonds, base.hbonds);
  std::vector<glm::vec3> stretched(m.positions);
  for (auto& p : stretched) p *= 3.0f;
  const auto apart = mol::compute_dssp(m, stretched);
  EXPECT_EQ(apart.hbonds, 0u);
  for (auto s : apart.per_residue) EXPECT_EQ(s, mol::SecondaryStructure::coil);
  EXPECT_EQ(mol::compute_dssp(m, std::span<const glm::vec3>(moved).first(10)).status.code, StatusCode::invalid_input);
}
