// Workbench-level behaviour behind the GUI defects of issue 8: attaching trajectories (2),
// overlays and Fit that respect hidden and isolated parts (6), one camera per workspace (10).
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>

#include "tessera/app/layers/registry.hpp"
#include "tessera/app/mesh_document.hpp"
#include "tessera/app/molecule_document.hpp"
#include "tessera/app/panels.hpp"
#include "tessera/core/status.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;

namespace {

bool logged(const Workbench& wb, const std::string& text) {
  for (const auto& e : wb.log.entries())
    if (e.text.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace

// [SECTION] defect 2: attach a trajectory

TEST(AttachTrajectory, OpeningATrajectoryAttachesItToTheStructureItFits) {
  Workbench wb;
  wb.open(test::shared_data("mol/pdb/1crn.pdb"));
  auto& md = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/traj/md.gro")));
  wb.set_current(WorkspaceKind::mol, 0);  // the current structure (1crn, 327 atoms) does not fit
  auto& d = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/traj/md.xtc")));
  EXPECT_EQ(&d, &md);
  ASSERT_TRUE(md.has_trajectory());
  EXPECT_EQ(md.player()->frame_count(), 51u);
  EXPECT_TRUE(logged(wb, "md.xtc: 51 frames"));
  EXPECT_EQ(wb.active_document(), &md);
}

TEST(AttachTrajectory, ClearMessageWhenNoStructureFits) {
  Workbench wb;
  try {
    wb.open(test::shared_data("mol/traj/md.xtc"));
    FAIL() << "attached with no structure open";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("open its structure first"), std::string::npos) << e.what();
  }
  wb.open(test::shared_data("mol/pdb/1crn.pdb"));
  try {
    wb.open(test::shared_data("mol/traj/md.xtc"));
    FAIL() << "attached to a structure of another atom count";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("md.xtc"), std::string::npos) << m;
    EXPECT_NE(m.find("17411 atoms"), std::string::npos) << m;
    EXPECT_NE(m.find("1crn.pdb: 327"), std::string::npos) << m;
  }
  EXPECT_EQ(wb.trajectory_fit(327).molecules, std::vector<std::size_t>{0});
}

TEST(AttachTrajectory, CommandLineOrderStructureThenTrajectoriesThroughJobs) {
  // `tessera md.gro md.xtc`: the GUI opens each file with open_async, in order.
  Workbench wb;
  GuiState gui;
  open_async(wb, gui, test::shared_data("mol/traj/md.gro"));
  open_async(wb, gui, test::shared_data("mol/traj/md.xtc"));
  wb.jobs.wait_all();
  ASSERT_EQ(wb.workspace(WorkspaceKind::mol).documents.size(), 1u);
  auto& d = dynamic_cast<MoleculeDocument&>(*wb.workspace(WorkspaceKind::mol).documents[0]);
  ASSERT_TRUE(d.has_trajectory());
  EXPECT_TRUE(logged(wb, "md.xtc: 51 frames"));
  // Dropped on a given molecule's row: attached to that one, or refused with the counts.
  wb.open(test::shared_data("mol/pdb/1crn.pdb"));
  open_async(wb, gui, test::shared_data("mol/traj/md.xtc"), 1);
  wb.jobs.wait_all();
  EXPECT_TRUE(logged(wb, "trajectory has 17411 atoms, 1crn.pdb 327"));
  EXPECT_TRUE(is_openable("run.xtc") && is_openable("run.dcd") && is_openable("run.trr"));
}

// [SECTION] defect 6: overlays and Fit respect hidden parts

TEST(PartVisibility, IsolatingAPartLeavesNoOverlayOfOtherParts) {
  Workbench wb;
  auto& d = dynamic_cast<MeshDocument&>(wb.open(test::shared_data("fe/pynastran__W1000BOstat.dat")));
  const auto& m = d.model();
  for (const char* t : {"boundary_edges", "nonmanifold_edges", "warp_diagonals"}) d.layers().find(t)->set_visible(true);
  auto segments = [&](const char* type) { return d.layers().find(type)->batches().lines.at(0).segment_count(); };
  const std::size_t warp_all = segments("warp_diagonals"), boundary_all = segments("boundary_edges");
  ASSERT_GT(warp_all, 0u);
  ASSERT_GT(boundary_all, 0u);
  // The part with the most warped quads.
  std::map<std::int64_t, int> warped;
  for (const auto& h : d.require_quality().warped) ++warped[m.part(std::size_t(m.shell_part(std::size_t(h.shell)))).id];
  const auto pid = std::max_element(warped.begin(), warped.end(), [](auto& a, auto& b) { return a.second < b.second; })->first;
  d.set_parts({.hidden = {}, .isolated = {pid}});
  // Every overlay vertex is a node of a shell of the isolated part.
  std::set<std::pair<float, float>> part_nodes;  // (x, y) of the part's nodes, relative to the batch origin
  Bounds expect;
  const glm::dvec3 o = d.origin();
  for (std::size_t s = 0; s < m.shell_count(); ++s) {
    if (m.part(std::size_t(m.shell_part(s))).id != pid) continue;
    const auto c = m.shell_corners(s);
    for (int k = 0; k < m.shell_corner_count(s); ++k) {
      const glm::vec3 p(m.node_position(std::size_t(c[k])) - o);
      part_nodes.insert({p.x, p.y});
      expect.add(m.node_position(std::size_t(c[k])));
    }
  }
  for (const char* t : {"boundary_edges", "nonmanifold_edges", "warp_diagonals", "surface"}) {
    for (const auto& l : d.layers().find(t)->batches().lines)
      for (const auto& p : l.positions) ASSERT_TRUE(part_nodes.count({p.x, p.y})) << t << " draws outside part " << pid;
  }
  EXPECT_EQ(segments("warp_diagonals"), std::size_t(2 * warped[pid]));
  EXPECT_LT(segments("boundary_edges"), boundary_all);
  // Fit frames what is shown; the tree unticks parts hidden by the isolation.
  const Bounds b = d.bounds();
  EXPECT_EQ(b.lo, expect.lo);
  EXPECT_EQ(b.hi, expect.hi);
  wb.fit_view();
  EXPECT_EQ(wb.camera().target, expect.center());
  for (std::size_t p = 0; p < m.part_count(); ++p) EXPECT_EQ(d.part_shown(m.part(p).id), m.part(p).id == pid);
  // Hiding a part removes its diagonals too.
  d.set_parts({.hidden = {pid}, .isolated = {}});
  EXPECT_EQ(segments("warp_diagonals"), warp_all - std::size_t(2 * warped[pid]));
}

// [SECTION] defect 10: a camera per workspace

TEST(WorkspaceCameras, EachWorkspaceKeepsItsOwnCamera) {
  Workbench wb;
  wb.open(test::shared_data("fe/pynastran__W1000BOstat.dat"));
  const Camera fe = wb.camera();
  EXPECT_EQ(fe.target, wb.bounds().center());  // fitted when its first document opens
  wb.open(test::shared_data("mol/pdb/1crn.pdb"));
  EXPECT_EQ(wb.active_kind(), WorkspaceKind::mol);
  const Camera mol = wb.camera();
  EXPECT_EQ(mol.target, wb.bounds().center());
  EXPECT_NE(mol.distance, fe.distance);
  wb.camera().orbit(0.3, 0.1);
  const Camera mol_orbited = wb.camera();
  wb.set_active(WorkspaceKind::fe);
  EXPECT_EQ(wb.camera().target, fe.target);
  EXPECT_EQ(wb.camera().distance, fe.distance);
  wb.set_active(WorkspaceKind::mol);
  EXPECT_EQ(wb.camera().rotation, mol_orbited.rotation);
  EXPECT_EQ(wb.camera().distance, mol.distance);
}

TEST(WorkspaceCameras, ASecondFeFileIsFramedAndAnUnseenWorkspaceIsFittedWhenShown) {
  Workbench wb;
  wb.open(test::shared_data("fe/pynastran__W1000BOstat.dat"));
  wb.open(test::shared_data("fe/cgal__mech-holes-shark.off"));
  EXPECT_EQ(wb.camera().target, wb.bounds().center());  // framed with both documents
  // A session with the FE workspace active: the molecular one is fitted when first shown.
  auto dir = test::out_dir("cameras");
  std::filesystem::copy_file(test::shared_data("mol/pdb/1crn.pdb"), dir / "1crn.pdb", std::filesystem::copy_options::overwrite_existing);
  std::ofstream(dir / "s.json") << R"({"format": "tessera-session", "version": 1, "workspace": "fe",
     "camera": {"target": [1, 2, 3], "distance": 5},
     "mol": {"documents": [{"path": "1crn.pdb"}]}})";
  wb.load_session(dir / "s.json");
  EXPECT_EQ(wb.camera().target, glm::dvec3(1, 2, 3));
  wb.set_active(WorkspaceKind::mol);
  EXPECT_EQ(wb.camera().target, wb.bounds().center());
  wb.camera().zoom(2.0);
  const double zoomed = wb.camera().distance;
  // Saved and loaded: each workspace's camera comes back.
  wb.set_active(WorkspaceKind::fe);
  wb.save_session(dir / "out.json");
  Workbench again;
  again.load_session(dir / "out.json");
  EXPECT_EQ(again.camera().target, glm::dvec3(1, 2, 3));
  again.set_active(WorkspaceKind::mol);
  EXPECT_DOUBLE_EQ(again.camera().distance, zoomed);
}
