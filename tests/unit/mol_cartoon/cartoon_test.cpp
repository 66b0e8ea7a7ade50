// The cartoon geometry on synthetic backbones: orientation and its flip correction, chain breaks,
// joints without gaps, cross-sections per secondary structure, and input it must survive.
#include <gtest/gtest.h>

#include "cartoon_fixtures.hpp"

using namespace tessera;
using mol::SecondaryStructure;

namespace {

// A β-strand: Cα pleated along x, C=O alternating ±y (in the sheet plane) as in a real strand.
std::vector<test::SyntheticResidue> strand(int n) {
  std::vector<test::SyntheticResidue> r(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    r[std::size_t(i)].ca = {3.3f * float(i), 0.0f, i % 2 ? 0.9f : -0.9f};
    r[std::size_t(i)].co = {0.1f, i % 2 ? -1.0f : 1.0f, 0.0f};
  }
  return r;
}

std::vector<SecondaryStructure> all(std::size_t n, SecondaryStructure s) { return std::vector<SecondaryStructure>(n, s); }

// The ribbon's width direction per ring, from the strand box's layout (ring vertex 0 at +x/2,
// vertex 5 at -x/2 of the profile), for the first run of a piece (rings of 8 vertices from 0).
std::vector<glm::vec3> strand_widths(const mol::CartoonGeometry& g, std::size_t rings) {
  std::vector<glm::vec3> u;
  for (std::size_t j = 0; j < rings; ++j) u.push_back(glm::normalize(g.positions[j * 8 + 0] - g.positions[j * 8 + 5]));
  return u;
}

}  // namespace

TEST(Cartoon, FlipCorrection_SyntheticStrandWithAlternatingCO) {
  const int n = 12;
  const auto m = test::make_chain(strand(n));
  const auto ss = all(m.residue_count(), SecondaryStructure::strand);
  mol::CartoonParams p;
  auto r = mol::build_cartoon(m, {}, ss, p);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.flips_corrected, n / 2);  // every other C=O turned back
  EXPECT_EQ(r.pieces, 1);
  test::expect_sane(r, m);
  // The strand run: residues 0..n-2 (the last carries the arrow), rings shared within it.
  const std::size_t rings = std::size_t(p.segments_per_section) * std::size_t(n - 2) + std::size_t(p.segments_per_section / 2) + 1;
  auto u = strand_widths(r.geometry, rings);
  for (std::size_t j = 1; j < u.size(); ++j) EXPECT_GT(glm::dot(u[j], u[j - 1]), 0.0f) << j;  // never over 90° per step
  for (const auto& w : u) EXPECT_GT(std::abs(w.y), 0.95f);  // the ribbon lies in the sheet plane (C=O along ±y)

  p.flip_correction = false;
  r = mol::build_cartoon(m, {}, ss, p);
  EXPECT_EQ(r.flips_corrected, 0);
  u = strand_widths(r.geometry, rings);
  int reversals = 0;  // the width turning from +y to -y or back
  for (std::size_t j = 1; j < u.size(); ++j) reversals += (u[j].y < 0) != (u[j - 1].y < 0);
  EXPECT_GE(reversals, n - 3);  // uncorrected, the ribbon turns over between every two residues
}

TEST(Cartoon, StrandArrowHead_OnTheLastResidue) {
  const int n = 8;
  const auto m = test::make_chain(strand(n));
  mol::CartoonParams p;
  const auto r = mol::build_cartoon(m, {}, all(m.residue_count(), SecondaryStructure::strand), p);
  ASSERT_TRUE(r.status.ok());
  const auto& g = r.geometry;
  // The widest point is the arrow's base, arrow_width across (the ribbon spans ±y), on the last residue.
  float widest = 0;
  std::uint32_t widest_residue = 0;
  for (std::size_t v = 0; v < g.positions.size(); ++v)
    if (std::abs(g.positions[v].y) > widest) widest = std::abs(g.positions[v].y), widest_residue = g.vertex_residue[v];
  EXPECT_NEAR(widest, 0.5f * p.arrow_width, 0.05f);
  EXPECT_EQ(widest_residue, std::uint32_t(n - 1));
  // It ends in a point at the last Cα (the piece's end).
  const glm::vec3 tip = m.positions[m.residues.back().first_atom + 1];
  float nearest = 1e9f;
  for (const auto& q : g.positions) nearest = std::min(nearest, glm::length(q - tip));
  EXPECT_LT(nearest, 0.5f * p.sheet_thickness + 1e-4f);
  EXPECT_EQ(test::inward_triangles(g), 0);
}

TEST(Cartoon, ChainBreaks_MissingResidueAndStretchedCa) {
  const int n = 10;
  auto res = strand(n);
  for (auto& x : res) x.ca.z = 0;  // straight, 3.3 Å apart
  res[5].has_ca = false;
  auto m = test::make_chain(res);
  auto r = mol::build_cartoon(m);
  ASSERT_TRUE(r.status.ok());
  EXPECT_EQ(r.pieces, 2);
  EXPECT_EQ(r.chain_breaks, 1);
  EXPECT_EQ(r.residues_skipped, 1);
  EXPECT_EQ(r.residues_drawn, 9);
  for (auto v : r.geometry.vertex_residue) EXPECT_NE(v, 5u);

  res[5].has_ca = true;
  for (int i = 6; i < n; ++i) res[std::size_t(i)].ca.x += 1.0f;  // Cα 5–6 4.3 Å apart, over 4.2
  m = test::make_chain(res);
  r = mol::build_cartoon(m);
  EXPECT_EQ(r.pieces, 2);
  EXPECT_EQ(r.chain_breaks, 1);
  EXPECT_EQ(r.residues_skipped, 0);
  EXPECT_EQ(r.residues_drawn, 10);
  mol::CartoonParams p;
  p.break_distance = 4.5f;
  r = mol::build_cartoon(m, {}, {}, p);
  EXPECT_EQ(r.pieces, 1);
  EXPECT_EQ(r.chain_breaks, 0);

  // A break that leaves one residue alone: it makes no curve and is skipped.
  res[7].has_ca = false;
  m = test::make_chain(res);
  r = mol::build_cartoon(m);  // pieces 0-5, {6}, 8-9
  EXPECT_EQ(r.pieces, 2);
  EXPECT_EQ(r.chain_breaks, 2);
  EXPECT_EQ(r.residues_skipped, 2);
  EXPECT_EQ(r.residues_drawn, 8);

  // Two chains are two pieces, not a break.
  res = strand(6);
  for (std::size_t i = 3; i < 6; ++i) res[i].chain = "B";
  m = test::make_chain(res);
  r = mol::build_cartoon(m);
  EXPECT_EQ(r.pieces, 2);
  EXPECT_EQ(r.chain_breaks, 0);
}

// Within a run of one cross-section consecutive segments share their joint ring: the vertex count
// is exactly one ring per sample plus the two caps, and the surface is closed (no edge open, welded
// by position), in every cross-section and across their changes.
TEST(Cartoon, Joints_SharedRingsClosedSurface) {
  const int n = 20;
  std::vector<test::SyntheticResidue> res(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    res[std::size_t(i)].ca = test::helix_point(float(i));
    res[std::size_t(i)].co = {0.2f * std::cos(float(i)), 0.1f, 1.0f};  // roughly along the axis, as in a helix
  }
  const auto m = test::make_chain(res);
  mol::CartoonParams p;
  const std::size_t samples = std::size_t((n - 1) * p.segments_per_section + 1);

  auto r = mol::build_cartoon(m, {}, all(m.residue_count(), SecondaryStructure::coil), p);
  ASSERT_TRUE(r.status.ok());
  EXPECT_EQ(r.geometry.positions.size(), samples * std::size_t(p.tube_sides) + 2u * std::size_t(p.tube_sides));
  EXPECT_EQ(r.geometry.triangles.size() / 3, (samples - 1) * 2 * std::size_t(p.tube_sides) + 2u * std::size_t(p.tube_sides - 2));
  EXPECT_EQ(test::open_edges(r.geometry), 0);
  EXPECT_EQ(test::inward_triangles(r.geometry), 0);
  test::expect_sane(r, m);

  r = mol::build_cartoon(m, {}, all(m.residue_count(), SecondaryStructure::helix), p);
  EXPECT_EQ(r.geometry.positions.size(), samples * 6 + 2 * 6);
  EXPECT_EQ(test::open_edges(r.geometry), 0);
  EXPECT_EQ(test::inward_triangles(r.geometry), 0);

  // coil, helix, turn, helix, coil: five runs, each closed; the joints between runs lie on one sample.
  std::vector<SecondaryStructure> ss = all(m.residue_count(), SecondaryStructure::helix);
  for (int i : {0, 1, 2, 9, 10, 17, 18, 19}) ss[std::size_t(i)] = i == 9 || i == 10 ? SecondaryStructure::turn : SecondaryStructure::coil;
  r = mol::build_cartoon(m, {}, ss, p);
  EXPECT_EQ(test::open_edges(r.geometry), 0);
  EXPECT_EQ(test::inward_triangles(r.geometry), 0);
  test::expect_sane(r, m);
  for (std::size_t v = 0; v < r.geometry.positions.size(); ++v) {  // vertices carry their residue's section
    const auto s = ss[r.geometry.vertex_residue[v]];
    EXPECT_TRUE(s == SecondaryStructure::helix || s == SecondaryStructure::coil || s == SecondaryStructure::turn);
  }
}

TEST(Cartoon, PositionsOfAFrame_MoveTheGeometry) {
  const auto m = test::make_chain(strand(6));
  std::vector<glm::vec3> moved = m.positions;
  for (auto& q : moved) q += glm::vec3(10, 0, 0);
  const auto topo = mol::build_cartoon_topology(m);
  const auto a = mol::build_cartoon(m, topo);
  const auto b = mol::build_cartoon(m, topo, moved);
  ASSERT_TRUE(b.status.ok());
  ASSERT_EQ(a.geometry.positions.size(), b.geometry.positions.size());
  for (std::size_t v = 0; v < a.geometry.positions.size(); ++v)
    EXPECT_LT(glm::length(b.geometry.positions[v] - a.geometry.positions[v] - glm::vec3(10, 0, 0)), 1e-3f);
  EXPECT_EQ(a.geometry.triangles, b.geometry.triangles);
}

// --- input it must survive ---------------------------------------------------------------------

TEST(CartoonBadInput, PositionsOfTheWrongLength_InvalidInput) {
  const auto m = test::make_chain(strand(5));
  std::vector<glm::vec3> short_frame(m.atom_count() - 1);
  auto r = mol::build_cartoon(m, short_frame);
  EXPECT_EQ(r.status.code, StatusCode::invalid_input);
  EXPECT_TRUE(r.geometry.positions.empty());
  EXPECT_EQ(r.pieces, 0);
  std::vector<SecondaryStructure> ss(2);
  EXPECT_EQ(mol::build_cartoon(m, {}, ss).status.code, StatusCode::invalid_input);
  const auto other = test::make_chain(strand(7));
  EXPECT_EQ(mol::build_cartoon(m, mol::build_cartoon_topology(other)).status.code, StatusCode::invalid_input);
  mol::CartoonParams p;
  p.segments_per_section = 0;
  EXPECT_EQ(mol::build_cartoon(m, {}, {}, p).status.code, StatusCode::invalid_input);
}

TEST(CartoonBadInput, CaOnlyModel_OrientedByTheCurve) {
  std::vector<glm::vec3> cas;
  for (int i = 0; i < 14; ++i) cas.push_back(test::helix_point(float(i)));
  const auto m = test::make_ca_only(cas);
  const auto r = mol::build_cartoon(m, {}, all(m.residue_count(), SecondaryStructure::helix));
  ASSERT_TRUE(r.status.ok());
  EXPECT_EQ(r.pieces, 1);
  EXPECT_EQ(r.residues_drawn, 14);
  EXPECT_EQ(test::open_edges(r.geometry), 0);
  test::expect_sane(r, m);
  // The ribbon's width runs near the helix axis (z), as C=O would have it.
  const auto& g = r.geometry;
  const std::size_t mid = g.positions.size() / 2 / 6 * 6;
  const glm::vec3 width = glm::normalize(g.positions[mid] - g.positions[mid + 3]);  // helix ring vertices 0 and 3
  EXPECT_GT(std::abs(width.z), 0.5f);

  const auto straight = test::make_ca_only(test::straight_points(5));  // no curvature at all: any orientation, no NaN
  const auto rs = mol::build_cartoon(straight, {}, all(5, SecondaryStructure::strand));
  ASSERT_TRUE(rs.status.ok());
  test::expect_sane(rs, straight);
}

TEST(CartoonBadInput, MissingBackboneOneResidueLigandsWater_NeverACrash) {
  // Residues with side-chain atoms only: skipped.
  mol::MoleculeBuilder b;
  for (int i = 0; i < 3; ++i) {
    mol::AtomRecord a;
    a.name = "CB";
    a.resname = "ALA";
    a.chain = "A";
    a.resid = i + 1;
    a.position = {float(i), 0, 0};
    b.add_atom(a);
  }
  auto m = b.finish();
  auto r = mol::build_cartoon(m);
  EXPECT_TRUE(r.status.ok());
  EXPECT_EQ(r.residues_skipped, 3);
  EXPECT_EQ(r.pieces, 0);
  EXPECT_TRUE(r.geometry.positions.empty());

  // A one-residue chain.
  m = test::make_chain(strand(1));
  r = mol::build_cartoon(m);
  EXPECT_TRUE(r.status.ok());
  EXPECT_EQ(r.residues_skipped, 1);
  EXPECT_EQ(r.residues_drawn, 0);

  // Water and ligands only: nothing drawn, nothing counted.
  std::vector<test::SyntheticResidue> het(4);
  for (std::size_t i = 0; i < het.size(); ++i) {
    het[i].resname = i < 2 ? "HOH" : "HEM";
    het[i].ca = {4.0f * float(i), 0, 0};
    het[i].has_ca = false;  // N, CX, C, O: not an amino acid's backbone
  }
  m = test::make_chain(het);
  r = mol::build_cartoon(m);
  EXPECT_TRUE(r.status.ok());
  EXPECT_EQ(r.pieces, 0);
  EXPECT_EQ(r.residues_skipped, 0);

  // An empty molecule.
  r = mol::build_cartoon(mol::Molecule{});
  EXPECT_TRUE(r.status.ok());
  EXPECT_EQ(r.pieces, 0);

  // A modified amino acid (ligand with N, CA, C) continues its chain.
  auto chain = strand(5);
  chain[2].resname = "MSE";
  m = test::make_chain(chain);
  r = mol::build_cartoon(m);
  EXPECT_EQ(r.pieces, 1);
  EXPECT_EQ(r.residues_drawn, 5);

  // Coincident Cα (a broken model): no NaN.
  chain = strand(5);
  chain[2].ca = chain[1].ca;
  m = test::make_chain(chain);
  r = mol::build_cartoon(m, {}, all(5, SecondaryStructure::helix));
  ASSERT_TRUE(r.status.ok());
  test::expect_sane(r, m);
}

TEST(CartoonBadInput, NucleicAcid_PhosphateTube) {
  mol::MoleculeBuilder b;
  for (int i = 0; i < 8; ++i) {
    const float a = float(i) * 36.0f * std::numbers::pi_v<float> / 180.0f;  // B-DNA: 36° and 3.4 Å per step, P at 8.9 Å
    for (const char* nm : {"P", "C4'", "N1"}) {
      mol::AtomRecord r;
      r.name = nm;
      r.resname = "DA";
      r.chain = "B";
      r.resid = i + 1;
      const float rad = nm[0] == 'P' ? 8.9f : 5.0f;
      r.position = {rad * std::cos(a), rad * std::sin(a), 3.4f * float(i)};
      b.add_atom(r);
    }
  }
  const auto m = b.finish();
  ASSERT_EQ(m.classification[0], mol::AtomClass::nucleic);
  mol::CartoonParams p;
  const auto r = mol::build_cartoon(m, {}, {}, p);
  ASSERT_TRUE(r.status.ok());
  EXPECT_EQ(r.pieces, 1);
  EXPECT_EQ(r.residues_drawn, 8);  // P–P 6.5 Å: under nucleic_break_distance, over break_distance
  EXPECT_EQ(r.chain_breaks, 0);
  EXPECT_EQ(test::open_edges(r.geometry), 0);
  test::expect_sane(r, m);
  // A tube of nucleic_radius about the phosphate trace.
  const glm::vec3 p3 = m.positions[3 * 3];
  float nearest = 1e9f;
  for (const auto& q : r.geometry.positions) nearest = std::min(nearest, glm::length(q - p3));
  EXPECT_LT(nearest, p.nucleic_radius + 0.7f);
}
