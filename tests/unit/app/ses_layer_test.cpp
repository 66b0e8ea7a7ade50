// The SES layer: settings survive a session, the batches carry one sphere per convex patch, one
// torus per RS-edge and one triangle per RS-face of the drawn components (cavities only when
// asked), colours follow the atoms, a new colour does not build the surface again, and on a
// trajectory each frame is a piecewise update that equals a fresh build.
#include <gtest/gtest.h>

#include <fstream>

#include "tessera/app/layers/registry.hpp"
#include "tessera/app/layers/ses_layer.hpp"
#include "tessera/app/molecule_document.hpp"
#include "tessera/app/workbench.hpp"
#include "tessera/core/status.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;
using nlohmann::json;

namespace {

SesLayer& add_ses(MoleculeDocument& d) { return dynamic_cast<SesLayer&>(d.layers().add(make_molecule_layer("ses", d))); }

}  // namespace

TEST(SesLayer, SettingsRoundTripThroughTheSession) {
  auto dir = test::out_dir("ses_layer");
  std::filesystem::copy_file(test::shared_data("mol/pdb/1crn.pdb"), dir / "1crn.pdb", std::filesystem::copy_options::overwrite_existing);
  json s = {{"format", "tessera-session"}, {"version", 1}, {"workspace", "mol"},
            {"mol", {{"documents", {{{"path", "1crn.pdb"},
                                     {"representations", {{{"type", "ses"}, {"selection", "resid 1 to 20"}, {"color", "chain"},
                                                           {"probe_radius", 1.2}, {"show_cavities", true}, {"motion_threshold", 0.25},
                                                           {"plugin", 7}}}}}}}}}};
  std::ofstream(dir / "ses.json") << s.dump();
  Workbench wb;
  wb.load_session(dir / "ses.json");
  auto& d = dynamic_cast<MoleculeDocument&>(*wb.workspace(WorkspaceKind::mol).documents.at(0));
  auto* l = d.layers().find_as<SesLayer>();
  ASSERT_TRUE(l);
  EXPECT_EQ(l->representation().selection, "resid 1 to 20");
  EXPECT_EQ(l->representation().color, mol::ColorScheme::chain);
  EXPECT_DOUBLE_EQ(l->params().probe_radius, 1.2);
  EXPECT_TRUE(l->representation().show_cavities);
  EXPECT_FLOAT_EQ(l->representation().motion_threshold, 0.25f);
  const json saved = l->save();
  EXPECT_EQ(saved["plugin"], 7);
  EXPECT_EQ(saved["type"], "ses");
  EXPECT_DOUBLE_EQ(saved["probe_radius"].get<double>(), 1.2);
  // A bad value names the key.
  json bad = saved;
  bad["probe_radius"] = -3;
  try {
    l->apply_settings(bad);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("probe_radius"), std::string::npos) << e.what();
  }
}

TEST(SesLayer, BatchesHoldThePatchesOfTheDrawnComponents) {
  Workbench wb;
  auto& d = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/pdb/1crn.pdb")));
  SesLayer& l = add_ses(d);
  l.representation().selection = "all";
  l.touch();
  const LayerBatches& b = l.batches();
  ASSERT_TRUE(l.stats().status.ok()) << l.stats().status.message;
  const auto& rs = l.reduced_surface();
  std::size_t outer_faces = 0, outer_edges = 0;
  for (const auto& f : rs.faces) outer_faces += rs.components[f.component].outer;
  for (const auto& e : rs.edges) outer_edges += rs.components[e.component].outer;
  ASSERT_EQ(b.tori.size(), 1u);
  ASSERT_EQ(b.triangles.size(), 1u);
  EXPECT_EQ(b.tori[0].count(), outer_edges);
  EXPECT_EQ(b.triangles[0].count(), outer_faces);
  EXPECT_LT(outer_faces, rs.faces.size()) << "crambin has a cavity, hidden by default";
  // Bondi radii of the PDB, not the .xyzr's (2371 Å² there): the layer's surface is the library's.
  std::vector<glm::dvec4> spheres;
  for (auto i : l.atoms()) spheres.push_back(glm::dvec4(glm::dvec3(d.molecule().positions[i]), d.molecule().radius[i]));
  EXPECT_DOUBLE_EQ(l.stats().area, mol::build_ses(mol::build_reduced_surface(spheres)).area);
  EXPECT_NEAR(l.stats().area, 2319.1, 0.5);
  // Every triangle vertex lies on the probe sphere and on its atom's sphere.
  const auto& t = b.triangles[0];
  for (std::size_t k = 0; k < t.count(); ++k)
    for (int v = 0; v < 3; ++v)
      EXPECT_NEAR(glm::distance(t.vertices[3 * k + v], glm::vec3(t.probe[k])), t.probe[k].w, 1e-3);
  const std::size_t builds = l.stats().surface_builds;
  l.representation().show_cavities = true;
  l.touch();
  EXPECT_EQ(l.batches().triangles[0].count(), rs.faces.size());
  l.representation().color = mol::ColorScheme::uniform;
  l.representation().uniform_color = pack_rgba(10, 20, 30);
  l.touch();
  for (Rgba c : l.batches().tori[0].colors) EXPECT_EQ(c, pack_rgba(10, 20, 30));
  EXPECT_EQ(l.stats().surface_builds, builds) << "colours and cavities do not build the surface again";
}

TEST(SesLayer, FollowsTheTrajectoryByPiecewiseUpdates) {
  Workbench wb;
  auto& d = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/traj/adk.psf")));
  d.attach_trajectory(test::shared_data("mol/traj/adk_dims.dcd"));
  SesLayer& l = add_ses(d);
  l.representation().selection = "protein";
  l.touch();
  (void)l.batches();
  for (std::size_t f : {1u, 2u, 3u, 50u}) {
    d.player()->set_frame(f);
    (void)l.batches();
    ASSERT_TRUE(l.stats().status.ok()) << l.stats().status.message;
    // The same surface as a fresh build on this frame's positions.
    std::vector<glm::dvec4> spheres;
    const auto pos = d.positions();
    for (auto i : l.atoms()) spheres.push_back(glm::dvec4(glm::dvec3(pos[i]), d.molecule().radius[i]));
    const mol::ReducedSurface fresh = mol::build_reduced_surface(spheres, l.params());
    EXPECT_EQ(l.reduced_surface().faces.size(), fresh.faces.size()) << "frame " << f;
    EXPECT_NEAR(l.stats().area, mol::build_ses(fresh).area, 1e-6 * l.stats().area) << "frame " << f;
  }
  EXPECT_GE(l.stats().piecewise_updates + l.stats().rebuilds, 4u);
}
