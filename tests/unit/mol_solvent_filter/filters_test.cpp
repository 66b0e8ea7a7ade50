// Solvent filters on synthetic molecules with known answers (docs/solvent_filters.md).
#include <gtest/gtest.h>

#include <cmath>

#include "synthetic.hpp"
#include "tessera/mol/solvent/filters.hpp"

namespace tessera::mol {
namespace {

using test::SyntheticBuilder;

std::vector<int> passed_resids(const Molecule& m, const SolventFilterResult& r) {
  std::vector<int> out;
  for (std::size_t k = 0; k < r.molecules.size(); ++k)
    if (r.passed[k]) out.push_back(m.residues[r.molecules[k]].resid);
  return out;
}

SolventFilterResult run(const Molecule& m, const SolventFilterParams& p, const Box* box = nullptr) {
  SolventFilterResult r = filter_solvent(m, m.positions, box, nullptr, p);
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  return r;
}

// Protein atom (resid 1) at the origin with radius 2; water O at x = 4 (surface distance 2),
// water at x = 7 (5), ion (+1) at x = 3.5 (1.5), ion (-1) at x = 20 (18).
SyntheticBuilder scene() {
  SyntheticBuilder b;
  b.protein_atom({0, 0, 0}, 2.0f);
  b.water({4, 0, 0});      // resid 2
  b.water({7, 0, 0});      // resid 3
  b.ion({3.5f, 0, 0}, 1);  // resid 4
  b.ion({20, 0, 0}, -1);   // resid 5
  return b;
}

TEST(SolventMolecules, WaterAndIonResiduesOnly) {
  const SyntheticBuilder b = scene();
  EXPECT_EQ(solvent_molecules(b.mol), (std::vector<std::uint32_t>{1, 2, 3, 4}));
  EXPECT_EQ(solvent_molecules(b.mol, false), (std::vector<std::uint32_t>{1, 2}));
}

TEST(SolventFilter, RadiusIsMaxAtomDistanceFromCentrePlusRadius) {
  const SyntheticBuilder b = scene();
  SolventFilterParams p;
  p.radius = FilterInterval{1.3, 2.0};
  const SolventFilterResult r = run(b.mol, p);
  // Water: centre at O + (0, 0.4, 0); O is 0.4 from it (+1.5 = 1.9), H at sqrt(0.64 + 0.04) (+1.0).
  const double h = std::sqrt(0.8 * 0.8 + 0.2 * 0.2) + 1.0;
  ASSERT_EQ(r.radius.size(), 4u);
  EXPECT_NEAR(r.radius[0], std::max(1.9, h), 1e-5);
  EXPECT_NEAR(r.radius[2], 1.2, 1e-6);  // a lone ion: its own radius
  EXPECT_EQ(passed_resids(b.mol, r), (std::vector<int>{2, 3}));
  EXPECT_EQ(r.value_criterion, FilterCriterion::radius);
  EXPECT_EQ(r.value, r.radius);
}

TEST(SolventFilter, ChargeIsTheSumOfPartialCharges) {
  const SyntheticBuilder b = scene();
  SolventFilterParams p;
  p.charge = FilterInterval{0.5, 2.0};
  const SolventFilterResult r = run(b.mol, p);
  EXPECT_NEAR(r.charge[0], 0.0, 1e-6);
  EXPECT_NEAR(r.charge[2], 1.0, 1e-6);
  EXPECT_NEAR(r.charge[3], -1.0, 1e-6);
  EXPECT_EQ(passed_resids(b.mol, r), (std::vector<int>{4}));
}

TEST(SolventFilter, DistanceToTheProteinVdwSurface) {
  const SyntheticBuilder b = scene();
  SolventFilterParams p;
  p.distance = 2.0;
  const SolventFilterResult r = run(b.mol, p);
  // Water 2: its nearest atom is an H at (3.2, 0.6), not the O at 4.
  EXPECT_NEAR(r.distance[0], std::hypot(3.2, 0.6) - 2.0, 1e-5);
  EXPECT_GT(r.distance[1], 2.0f);  // 4.23, beyond the reach (2 + 2 Å): only "farther" is known
  EXPECT_NEAR(r.distance[2], 1.5, 1e-6);
  EXPECT_GT(r.distance[3], 2.0f);  // beyond the reach: only "farther" is known
  EXPECT_EQ(passed_resids(b.mol, r), (std::vector<int>{2, 4}));
  p.distance = 1.5;  // inclusive
  EXPECT_EQ(passed_resids(b.mol, run(b.mol, p)), (std::vector<int>{2, 4}));
  p.distance = 1.2;
  EXPECT_EQ(passed_resids(b.mol, run(b.mol, p)), (std::vector<int>{}));
  p.distance = 30.0;  // a large distance: cells capped, neighbourhood widened
  EXPECT_EQ(passed_resids(b.mol, run(b.mol, p)), (std::vector<int>{2, 3, 4, 5}));
  EXPECT_NEAR(run(b.mol, p).distance[3], 18.0, 1e-5);
}

TEST(SolventFilter, DistanceMatchesBruteForceOnARandomCloud) {
  SyntheticBuilder b;
  std::uint32_t seed = 7;
  auto rnd = [&] { return float((seed = seed * 1664525u + 1013904223u) >> 8) / float(1 << 24); };
  for (int i = 0; i < 300; ++i) b.protein_atom({rnd() * 20, rnd() * 20, rnd() * 20}, 1.0f + rnd());
  for (int i = 0; i < 400; ++i) b.water({rnd() * 40 - 10, rnd() * 40 - 10, rnd() * 40 - 10});
  SolventFilterParams p;
  p.distance = 2.5;
  const SolventFilterResult r = run(b.mol, p);
  std::size_t expect_passed = 0;
  for (std::size_t m = 0; m < r.molecules.size(); ++m) {
    const Residue& w = b.mol.residues[r.molecules[m]];
    double best = 1e30;
    for (std::uint32_t a = w.first_atom; a < w.first_atom + w.atom_count; ++a)
      for (std::size_t q = 0; q < b.mol.atom_count(); ++q)
        if (b.mol.classification[q] == AtomClass::protein)
          best = std::min(best, double(glm::length(b.mol.positions[a] - b.mol.positions[q])) - b.mol.radius[q]);
    EXPECT_EQ(r.passed[m], best <= 2.5) << "molecule " << m << " at " << best;
    if (best <= 2.5) {
      EXPECT_NEAR(r.distance[m], best, 1e-4);
    }
    expect_passed += best <= 2.5;
  }
  EXPECT_EQ(r.passed_count, expect_passed);
  EXPECT_GT(expect_passed, 20u);
  EXPECT_LT(expect_passed, 380u);
}

TEST(SolventFilter, AndOrCombination) {
  const SyntheticBuilder b = scene();
  SolventFilterParams p;
  p.distance = 2.0;               // passes 2, 4
  p.charge = FilterInterval{-0.1, 0.1};  // passes 2, 3
  EXPECT_EQ(passed_resids(b.mol, run(b.mol, p)), (std::vector<int>{2}));
  p.combine = FilterCombine::any_of;
  EXPECT_EQ(passed_resids(b.mol, run(b.mol, p)), (std::vector<int>{2, 3, 4}));
  p.selection = "resname NA";     // ANDed after the combination
  EXPECT_EQ(passed_resids(b.mol, run(b.mol, p)), (std::vector<int>{4}));
  p.colour_by = FilterCriterion::charge;
  EXPECT_EQ(run(b.mol, p).value, run(b.mol, p).charge);
}

TEST(SolventFilter, NoCriterionPassesAllAndTheSelectionRestricts) {
  const SyntheticBuilder b = scene();
  SolventFilterParams p;
  EXPECT_EQ(run(b.mol, p).passed_count, 4u);
  p.selection = "water and x < 5";
  EXPECT_EQ(passed_resids(b.mol, run(b.mol, p)), (std::vector<int>{2}));
  const auto mask = run(b.mol, p).atom_mask(b.mol);
  EXPECT_EQ(mask, (std::vector<std::uint8_t>{0, 1, 1, 1, 0, 0, 0, 0, 0}));
}

TEST(SolventFilter, PeriodicDistanceAcrossTheBoxEdge) {
  SyntheticBuilder b;
  b.protein_atom({1, 10, 10}, 1.5f);
  b.water({28.5f, 10, 10});  // O 2.5 Å away through the x face of a 30 Å box
  b.water({15, 10, 10});     // 14 Å away either way
  Box box;
  box.present = true;
  box.lengths = {30, 30, 30};
  SolventFilterParams p;
  p.distance = 1.5;
  const SolventFilterResult r = run(b.mol, p, &box);
  EXPECT_NEAR(r.distance[0], std::hypot(1.7, 0.6) - 1.5, 1e-4);  // the H at x = 29.3
  EXPECT_EQ(passed_resids(b.mol, r), (std::vector<int>{2}));
  EXPECT_EQ(run(b.mol, p).passed_count, 0u);  // without the box: 27.5 Å apart
  // Positions outside the cell (unwrapped) are wrapped first.
  SyntheticBuilder c = b;
  c.mol.positions[1] += glm::vec3(-60, 30, 0);
  for (int k = 2; k <= 3; ++k) c.mol.positions[k] += glm::vec3(-60, 30, 0);
  EXPECT_EQ(passed_resids(c.mol, run(c.mol, p, &box)), (std::vector<int>{2}));
}

TEST(SolventFilter, PeriodicDistanceInATriclinicCell) {
  // Rhombic dodecahedron (xy-square), a = 40: the image of the protein atom at the origin shifted
  // by the c vector (20, 20, 28.28) lies 2.0 from the water at (20, 20, 26.28).
  SyntheticBuilder b;
  b.protein_atom({0.5f, 0.5f, 0.5f}, 1.0f);
  b.water({20.5f, 20.5f, 28.2843f + 0.5f - 2.0f});
  Box box;
  box.present = true;
  box.lengths = {40, 40, 40};
  box.angles_deg = {60, 60, 90};
  SolventFilterParams p;
  p.distance = 1.2;
  const SolventFilterResult r = run(b.mol, p, &box);
  EXPECT_NEAR(r.distance[0], 1.0, 1e-3);
  EXPECT_EQ(r.passed_count, 1u);
}

TEST(SolventFilter, SpeedFromThePreviousFrameAcrossAWrap) {
  SyntheticBuilder b = scene();
  Frame prev;
  prev.positions = b.mol.positions;
  prev.time_ps = 10.0;
  Frame cur = prev;
  cur.time_ps = 10.5;
  cur.box.present = true;
  cur.box.lengths = {30, 30, 30};
  prev.box = cur.box;
  cur.positions[1] += glm::vec3(1, 0, 0);   // water 2 O: 1 Å → 2 Å/ps
  cur.positions[4] += glm::vec3(29.9f, 0, 0);  // water 3 O: wrapped, really -0.1 Å → 0.2 Å/ps
  cur.positions[7] += glm::vec3(0, 0, 4);   // ion: 8 Å/ps
  SolventFilterParams p;
  p.speed = FilterInterval{0.0, 3.0};
  const SolventFilterResult r = filter_solvent(b.mol, cur, &prev, p);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_NEAR(r.speed[0], 2.0, 1e-5);
  EXPECT_NEAR(r.speed[1], 0.2, 1e-4);
  EXPECT_NEAR(r.speed[2], 8.0, 1e-5);
  EXPECT_NEAR(r.speed[3], 0.0, 1e-6);
  EXPECT_EQ(passed_resids(b.mol, r), (std::vector<int>{2, 3, 5}));
  // Without the previous frame the speed is unknown and the criterion fails.
  const SolventFilterResult first = filter_solvent(b.mol, cur, nullptr, p);
  EXPECT_TRUE(std::isnan(first.speed[0]));
  EXPECT_EQ(first.passed_count, 0u);
}

TEST(SolventFilterClass, KeepsThePreviousFrameWhilePlaying) {
  SyntheticBuilder b = scene();
  SolventFilterParams p;
  p.speed = FilterInterval{1.0, 100.0};
  SolventFilter filter(b.mol, p);
  Frame f;
  f.positions = b.mol.positions;
  f.index = 0;
  EXPECT_EQ(filter.update(f).passed_count, 0u);  // first frame: speed unknown
  f.index = 1;
  f.time_ps = 2.0;
  f.positions[1] += glm::vec3(0, 4, 0);  // water 2: 2 Å/ps
  EXPECT_EQ(passed_resids(b.mol, filter.update(f)), (std::vector<int>{2}));
  f.index = 2;
  f.time_ps = 4.0;  // nothing moves
  EXPECT_EQ(filter.update(f).passed_count, 0u);
  f.index = 7;  // a jump: no previous frame
  f.time_ps = 14.0;
  f.positions[1] += glm::vec3(0, 4, 0);
  EXPECT_TRUE(std::isnan(filter.update(f).speed[0]));
}

TEST(SolventFilter, BadInputSaysWhat) {
  const SyntheticBuilder b = scene();
  auto message = [&](const SolventFilterParams& p) { return filter_solvent(b.mol, b.mol.positions, nullptr, nullptr, p).status.message; };
  SolventFilterParams p;
  p.radius = FilterInterval{3, 1};
  EXPECT_NE(message(p).find("radius interval"), std::string::npos) << message(p);
  p = {};
  p.distance = -1;
  EXPECT_NE(message(p).find("distance"), std::string::npos);
  p = {};
  p.selection = "protein";
  EXPECT_NE(message(p).find("none of them in a solvent molecule"), std::string::npos) << message(p);
  p.selection = "name (";
  EXPECT_NE(message(p).find("selection"), std::string::npos);
  p = {};
  p.colour_by = FilterCriterion::speed;
  EXPECT_NE(message(p).find("colour_by"), std::string::npos);
  SyntheticBuilder dry;
  dry.protein_atom({0, 0, 0}, 1.0f);
  p = {};
  EXPECT_NE(filter_solvent(dry.mol, dry.mol.positions, nullptr, nullptr, p).status.message.find("no solvent"), std::string::npos);
  SyntheticBuilder no_protein;
  no_protein.water({0, 0, 0});
  p.distance = 3;
  EXPECT_NE(filter_solvent(no_protein.mol, no_protein.mol.positions, nullptr, nullptr, p).status.message.find("protein"), std::string::npos);
  Box tiny;
  tiny.present = true;
  tiny.lengths = {8, 8, 8};
  const SolventFilterResult r = filter_solvent(b.mol, b.mol.positions, &tiny, nullptr, p);
  EXPECT_NE(r.status.message.find("half the cell"), std::string::npos) << r.status.message;
  EXPECT_THROW(SolventFilter(dry.mol, {}), Error);
}

}  // namespace
}  // namespace tessera::mol
