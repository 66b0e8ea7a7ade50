// Grid bond detection equals brute force; the chemistry of crambin comes out right.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "tessera/core/spatial_grid.hpp"
#include "tessera/io/mol/structure.hpp"
#include "tessera/mol/structure/bonds.hpp"
#include "tessera/mol/structure/element.hpp"
#include "test_paths.hpp"

using namespace tessera;

TEST(SpatialGrid, NeighboursMatchBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-20.0f, 20.0f);
  std::vector<glm::vec3> pts(3000);
  for (auto& p : pts) p = {u(rng), u(rng), u(rng) * 0.1f};  // flat cloud: uneven cell occupancy
  pts.push_back(glm::vec3(NAN));                            // ignored
  SpatialGrid grid(pts, 1.5f);
  for (int q = 0; q < 200; ++q) {
    glm::vec3 c(u(rng), u(rng), u(rng) * 0.1f);
    const float r = 0.5f + float(q % 7);
    std::set<std::uint32_t> got, want;
    grid.for_each_within(c, r, [&](std::uint32_t i, float) { got.insert(i); });
    for (std::uint32_t i = 0; i + 1 < pts.size(); ++i)
      if (glm::distance(pts[i], c) <= r) want.insert(i);
    ASSERT_EQ(got, want) << q;
    EXPECT_EQ(grid.any_within(c, r), !want.empty());
  }
}

TEST(Bonds, Crambin_GridEqualsBruteForceAndChemistry) {
  io::StructureReadParams p;
  p.detect_bonds = false;
  auto m = io::read_structure(test::shared_data("mol/pdb/1crn.pdb"), p);
  auto conect = m.bonds;  // the 3 disulfides from CONECT
  EXPECT_EQ(conect.size(), 3u);
  mol::BondParams bp;
  bp.keep_existing = false;
  mol::detect_bonds(m, bp);
  std::set<std::pair<std::uint32_t, std::uint32_t>> grid, brute;
  for (auto b : m.bonds) grid.insert({b.a, b.b});
  for (std::uint32_t i = 0; i < m.atom_count(); ++i)
    for (std::uint32_t j = i + 1; j < m.atom_count(); ++j) {
      const float cut = mol::covalent_radius(m.element[i]) + mol::covalent_radius(m.element[j]) + bp.tolerance;
      const float d = glm::distance(m.positions[i], m.positions[j]);
      if (d <= cut && d >= bp.min_distance) brute.insert({i, j});
    }
  EXPECT_EQ(grid, brute);
  // Disulfides SG-SG (2.0 Å) are found by distance too, and every peptide bond C(i)-N(i+1).
  for (auto b : conect) EXPECT_TRUE(grid.count({b.a, b.b}));
  auto atom = [&](std::size_t r, const char* n) {
    for (auto a = m.residues[r].first_atom; a < m.residues[r].first_atom + m.residues[r].atom_count; ++a)
      if (m.name[a] == n) return a;
    return std::uint32_t(-1);
  };
  for (std::size_t r = 0; r + 1 < m.residue_count(); ++r) EXPECT_TRUE(grid.count({atom(r, "C"), atom(r + 1, "N")})) << r;
  // One connected heavy-atom chain is a tree plus one closing bond per ring and per disulfide.
  // Crambin's sequence (SEQRES) has 5 Pro, 1 Phe, 2 Tyr: 8 rings; 3 SSBOND: 327 - 1 + 8 + 3 = 337.
  EXPECT_EQ(m.bonds.size(), 337u);
  for (auto b : m.bonds) EXPECT_LT(glm::distance(m.positions[b.a], m.positions[b.b]), 2.1f);
}
