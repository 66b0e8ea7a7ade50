// OpenMesh patches cover every shell once, are manifold, keep node identity and write moves back.
#include <gtest/gtest.h>

#include "tessera/fe/topology/topology.hpp"
#include "tessera/fe/topology/topology_patch.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "test_paths.hpp"

using namespace tessera;

TEST(ManifoldPatches, CoverTJointModelsExactlyOnce) {
  for (const char* f : {"pynastran__wingbox_stitched_together-000.bdf", "pynastran__ISat_Dploy_Sm.dat", "pynastran__W1000BOstat.dat"}) {
    SCOPED_TRACE(f);
    fe::FeModel m = io::read_fe_model(test::shared_data(std::string("fe/") + f));
    const auto patches = fe::build_manifold_patches(m).patches;
    std::vector<int> covered(m.shell_count(), 0);
    std::size_t boundary_halfedges = 0;
    for (const auto& p : patches) {
      ASSERT_EQ(p.face_shell.size(), p.mesh.n_faces());
      ASSERT_EQ(p.vertex_node.size(), p.mesh.n_vertices());
      for (auto s : p.face_shell) ++covered[s];
      for (auto e : p.mesh.edges()) boundary_halfedges += p.mesh.is_boundary(e);
      for (auto fh : p.mesh.faces()) {  // faces reference the shell's own nodes
        const auto s = p.face_shell[fh.idx()];
        int k = 0;
        for (auto v : p.mesh.fv_range(fh)) {
          const auto c = m.shell_corners(s);
          EXPECT_NE(std::find(c.begin(), c.begin() + m.shell_corner_count(s), p.vertex_node[v.idx()]), c.begin() + m.shell_corner_count(s));
          ++k;
        }
        EXPECT_EQ(k, m.shell_corner_count(s));
      }
    }
    for (std::size_t s = 0; s < m.shell_count(); ++s) ASSERT_EQ(covered[s], 1) << "shell " << m.shell_id(s);
    // Patch borders include every model boundary edge (plus the cuts at T-joints).
    EXPECT_GE(boundary_halfedges, std::size_t(fe::analyze_topology(m).boundary_edge_count));
  }
}

TEST(ManifoldPatches, MovesComeBackAsNodePositions) {
  fe::FeModel m = io::read_fe_model(test::shared_data("fe/pynastran__a101x.dat"));
  auto patches = fe::build_manifold_patches(m).patches;
  ASSERT_EQ(patches.size(), 1u);
  auto& p = patches[0];
  auto v = *p.mesh.vertices().begin();
  p.mesh.point(v) += fe::PatchMesh::Point(0, 0, 1);
  const auto n = p.vertex_node[v.idx()];
  const auto before = m.node_position(n);
  auto moves = fe::patch_node_moves(p, m);
  ASSERT_TRUE(moves.status.ok()) << moves.status.message;
  ASSERT_EQ(moves.nodes.size(), 1u);
  EXPECT_EQ(m.node_position(n), before) << "computing the moves leaves the model alone";
  auto old = m.apply_node_moves(moves.nodes, moves.positions);
  EXPECT_EQ(m.node_position(n), before + glm::dvec3(0, 0, 1));
  m.apply_node_moves(moves.nodes, old);
  EXPECT_EQ(m.node_position(n), before);
}
