// The cartoon of real structures: crambin, GroEL-GroES (1AON) and frames of the TEM-1 trajectory.
#include <gtest/gtest.h>

#include "cartoon_fixtures.hpp"
#include "tessera/io/mol/structure.hpp"
#include "tessera/io/traj/open_trajectory.hpp"
#include "tessera/mol/structure/secondary_structure.hpp"
#include "tessera/mol/traj/frame.hpp"
#include "test_paths.hpp"

using namespace tessera;

TEST(CartoonData, Crambin_OnePieceEveryResidue) {
  const auto m = io::read_structure(test::shared_data("mol/pdb/1crn.pdb"));
  const auto r = mol::build_cartoon(m);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.pieces, 1);
  EXPECT_EQ(r.residues_drawn, 46);
  EXPECT_EQ(r.residues_skipped, 0);
  EXPECT_EQ(r.chain_breaks, 0);
  test::expect_sane(r, m);
  EXPECT_EQ(test::inward_triangles(r.geometry), 0);
  // Every residue is drawn by some vertex.
  std::vector<int> seen(m.residue_count());
  for (auto v : r.geometry.vertex_residue) seen[v] = 1;
  int drawn = 0;
  for (int s : seen) drawn += s;
  EXPECT_EQ(drawn, 46);
  // Interpolating, the curve passes through every Cα: a tube ring centred on each.
  mol::CartoonParams p;
  p.interpolate = true;
  const auto all_coil = std::vector<mol::SecondaryStructure>(m.residue_count(), mol::SecondaryStructure::coil);
  const auto ri = mol::build_cartoon(m, {}, all_coil, p);
  ASSERT_TRUE(ri.status.ok());
  EXPECT_EQ(test::open_edges(ri.geometry), 0);
  const auto topo = mol::build_cartoon_topology(m);
  for (std::size_t i = 0; i < topo.residues.size(); ++i) {
    const std::size_t ring = i * std::size_t(p.segments_per_section) * std::size_t(p.tube_sides);
    glm::vec3 centre(0.0f);
    for (int k = 0; k < p.tube_sides; ++k) centre += ri.geometry.positions[ring + std::size_t(k)];
    centre /= float(p.tube_sides);
    EXPECT_LT(glm::length(centre - m.positions[topo.trace[i]]), 1e-3f) << i;
  }
}

TEST(CartoonData, Crambin_DsspDrivenLikeFileDriven) {
  const auto m = io::read_structure(test::shared_data("mol/pdb/1crn.pdb"));
  const auto dssp = mol::compute_dssp(m);
  const auto r = mol::build_cartoon(m, {}, dssp.per_residue);
  ASSERT_TRUE(r.status.ok());
  EXPECT_EQ(r.residues_drawn, 46);
  test::expect_sane(r, m);
  EXPECT_EQ(test::inward_triangles(r.geometry), 0);
}

TEST(CartoonData, GroEL_AllChainsSameResultOnAnyThreadCount) {
  io::StructureReadParams rp;
  rp.detect_bonds = false;
  const auto m = io::read_structure(test::shared_data("mol/pdb/1aon.pdb.gz"), rp);
  mol::CartoonParams one, many;
  one.max_threads = 1;
  many.max_threads = 3;
  const auto a = mol::build_cartoon(m, {}, {}, one);
  const auto b = mol::build_cartoon(m, {}, {}, many);
  ASSERT_TRUE(a.status.ok());
  EXPECT_EQ(a.pieces, b.pieces);
  EXPECT_GE(a.pieces, 21);  // one per chain at least
  EXPECT_GT(a.residues_drawn, 8000);
  EXPECT_EQ(a.flips_corrected, b.flips_corrected);
  EXPECT_EQ(a.geometry.positions, b.geometry.positions);
  EXPECT_EQ(a.geometry.normals, b.geometry.normals);
  EXPECT_EQ(a.geometry.triangles, b.geometry.triangles);
  EXPECT_EQ(a.geometry.vertex_residue, b.geometry.vertex_residue);
  test::expect_sane(a, m);
  RecordProperty("vertices", std::to_string(a.geometry.positions.size()));
  std::printf("1aon: %d pieces, %d breaks, %d drawn, %d skipped, %d flips, %zu vertices, %zu triangles, %d inward\n", a.pieces,
              a.chain_breaks, a.residues_drawn, a.residues_skipped, a.flips_corrected, a.geometry.positions.size(),
              a.geometry.triangles.size() / 3, test::inward_triangles(a.geometry));
}

TEST(CartoonData, Tem1Trajectory_FramesThroughOneTopology) {
  const auto m = io::read_structure(test::shared_data("mol/traj/tem1/tem1_water.pqr"));
  auto traj = io::open_trajectory(test::shared_data("mol/traj/tem1/tem1_water_40ps.xtc"), m.atom_count(), {.use_index_cache = false});
  ASSERT_TRUE(traj);
  ASSERT_GE(traj->frame_count(), 2u);
  const auto topo = mol::build_cartoon_topology(m);
  const auto dssp = mol::compute_dssp(m);
  mol::Frame f0, f1;
  traj->read_frame(0, f0);
  traj->read_frame(traj->frame_count() - 1, f1);
  const auto a = mol::build_cartoon(m, topo, f0.positions, dssp.per_residue);
  const auto b = mol::build_cartoon(m, topo, f1.positions, dssp.per_residue);
  ASSERT_TRUE(a.status.ok()) << a.status.message;
  ASSERT_TRUE(b.status.ok());
  EXPECT_EQ(a.residues_drawn, 263);
  EXPECT_EQ(a.pieces, 1);
  EXPECT_EQ(a.geometry.triangles, b.geometry.triangles);  // same secondary structure, same mesh
  EXPECT_NE(a.geometry.positions, b.geometry.positions);  // moved
  test::expect_sane(b, m);
}
