// The cartoon layer: its settings survive a session, it builds its geometry again only when the
// frame or the geometry settings move (a colour only recolours), DSSP per frame is cached by
// frame index, residue colours follow the chosen scheme, and the vertices take their residue's.
#include <gtest/gtest.h>

#include <fstream>

#include "tessera/app/layers/cartoon_colors.hpp"
#include "tessera/app/layers/cartoon_layer.hpp"
#include "tessera/app/layers/registry.hpp"
#include "tessera/app/molecule_document.hpp"
#include "tessera/app/workbench.hpp"
#include "tessera/core/palette.hpp"
#include "tessera/core/status.hpp"
#include "tessera/mol/structure/secondary_structure.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;
using nlohmann::json;

namespace {

MoleculeDocument& open_tem1(Workbench& wb) {
  auto& d = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/traj/tem1/tem1_water.pqr")));
  d.attach_trajectory(test::shared_data("mol/traj/tem1/tem1_water_40ps.xtc"));
  return d;
}

CartoonLayer& add_cartoon(MoleculeDocument& d) {
  return dynamic_cast<CartoonLayer&>(d.layers().add(make_molecule_layer("cartoon", d)));
}

}  // namespace

TEST(CartoonLayer, SettingsRoundTripThroughTheSessionAndKeepUnknownKeys) {
  auto dir = test::out_dir("cartoon_layer");
  std::filesystem::copy_file(test::shared_data("mol/pdb/1crn.pdb"), dir / "1crn.pdb", std::filesystem::copy_options::overwrite_existing);
  json s = {{"format", "tessera-session"}, {"version", 1}, {"workspace", "mol"},
            {"mol", {{"documents", {{{"path", "1crn.pdb"},
                                     {"representations", {{{"type", "cartoon"}, {"color", "chain"}, {"segments_per_section", 5},
                                                           {"tube_sides", 6}, {"helix_color", {1, 2, 3, 255}}, {"recompute_per_frame", true},
                                                           {"flip_correction", false}, {"plugin", {{"x", 1}}}},
                                                          {{"type", "spacefill"}, {"visible", false}}}}}}}}}};
  std::ofstream(dir / "cartoon.json") << s.dump();
  Workbench wb;
  wb.load_session(dir / "cartoon.json");
  auto& d = dynamic_cast<MoleculeDocument&>(*wb.workspace(WorkspaceKind::mol).documents.at(0));
  auto* c = d.layers().find_as<CartoonLayer>();
  ASSERT_TRUE(c);
  EXPECT_EQ(c->representation().color, CartoonColorBy::chain);
  EXPECT_EQ(c->representation().helix_color, pack_rgba(1, 2, 3, 255));
  EXPECT_TRUE(c->representation().recompute_per_frame);
  EXPECT_EQ(c->params().segments_per_section, 5);
  EXPECT_EQ(c->params().tube_sides, 6);
  EXPECT_FALSE(c->params().flip_correction);
  EXPECT_EQ(c->label(), "cartoon: chain");
  c->params().coil_radius = 0.7f;
  c->set_visible(false);
  d.layers().move(1, 0);
  wb.save_session(dir / "cartoon_out.json");
  std::ifstream in(dir / "cartoon_out.json");
  const json out = json::parse(in);
  const json& reps = out["mol"]["documents"][0]["representations"];
  ASSERT_EQ(reps.size(), 2u);
  EXPECT_EQ(reps[1]["type"], "cartoon");
  EXPECT_EQ(reps[1]["visible"], false);
  EXPECT_EQ(reps[1]["segments_per_section"], 5);
  EXPECT_NEAR(reps[1]["coil_radius"].get<double>(), 0.7, 1e-6);
  EXPECT_EQ(reps[1]["color"], "chain");
  EXPECT_EQ(reps[1]["plugin"]["x"], 1);  // a key this version does not know survives
  // And back: the saved entry gives the same layer.
  Workbench again;
  again.load_session(dir / "cartoon_out.json");
  auto& d2 = dynamic_cast<MoleculeDocument&>(*again.workspace(WorkspaceKind::mol).documents.at(0));
  auto* c2 = d2.layers().find_as<CartoonLayer>();
  ASSERT_TRUE(c2);
  EXPECT_EQ(c2->settings(), c->settings());
}

TEST(CartoonLayer, BadValuesAreRefusedNamingTheKey) {
  Workbench wb;
  auto& d = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/pdb/1crn.pdb")));
  auto& c = add_cartoon(d);
  try {
    c.apply_settings({{"segments_per_section", 0}});
    ADD_FAILURE() << "accepted 0 segments";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("\"segments_per_section\""), std::string::npos) << e.what();
  }
  EXPECT_THROW(c.apply_settings({{"color", "plaid"}}), Error);
  EXPECT_EQ(c.params().segments_per_section, 12);  // a refused entry changes nothing
  EXPECT_EQ(c.representation().color, CartoonColorBy::secondary_structure);
}

TEST(CartoonLayer, GeometryIsBuiltAgainOnlyForANewFrameOrGeometrySettings) {
  Workbench wb;
  auto& d = open_tem1(wb);
  auto& c = add_cartoon(d);
  (void)c.batches();
  EXPECT_EQ(c.stats().geometry_builds, 1u);
  EXPECT_TRUE(c.stats().status.ok()) << c.stats().status.message;
  (void)c.batches();
  (void)c.batches();
  EXPECT_EQ(c.stats().geometry_builds, 1u) << "drawing again builds nothing";
  c.representation().color = CartoonColorBy::rainbow;
  c.touch();
  (void)c.batches();
  EXPECT_EQ(c.stats().geometry_builds, 1u) << "a colour only recolours";
  d.layers().find("spacefill")->set_visible(false);  // other layers' settings do not reach it...
  d.layers().find("spacefill")->set_visible(true);
  (void)c.batches();
  EXPECT_EQ(c.stats().geometry_builds, 1u);
  d.player()->set_frame(100);  // ...a new frame does
  (void)c.batches();
  EXPECT_EQ(c.stats().geometry_builds, 2u);
  c.params().segments_per_section = 4;  // level of detail
  c.touch();
  (void)c.batches();
  EXPECT_EQ(c.stats().geometry_builds, 3u);
}

TEST(CartoonLayer, SecondaryStructurePerFrameIsDsspOfThatFrameCachedByFrame) {
  Workbench wb;
  auto& d = open_tem1(wb);
  auto& c = add_cartoon(d);
  EXPECT_TRUE(c.secondary_structure().empty()) << "off by default: the structure's own";
  c.representation().recompute_per_frame = true;
  c.touch();
  d.player()->set_frame(100);
  const auto at100 = c.secondary_structure();
  const auto expect = mol::compute_dssp(d.molecule(), d.positions());
  ASSERT_EQ(at100.size(), d.molecule().residue_count());
  EXPECT_TRUE(std::equal(at100.begin(), at100.end(), expect.per_residue.begin()));
  std::size_t helix = 0, strand = 0;
  for (auto s : at100) helix += s == mol::SecondaryStructure::helix, strand += s == mol::SecondaryStructure::strand;
  EXPECT_GT(helix, 60u);  // TEM-1: a class A beta-lactamase, helices and a five-stranded sheet
  EXPECT_GT(strand, 20u);
  EXPECT_EQ(c.secondary_structure_cache().compute_count(), 1u);
  d.player()->set_frame(101);
  (void)c.secondary_structure();
  d.player()->set_frame(100);
  (void)c.secondary_structure();
  (void)c.batches();
  EXPECT_EQ(c.secondary_structure_cache().compute_count(), 2u) << "frame 100 again comes from the cache";
  d.player()->set_make_whole(true);  // other distances: computed anew
  (void)c.secondary_structure();
  EXPECT_EQ(c.secondary_structure_cache().compute_count(), 3u);
}

TEST(FrameLru, KeepsTheMostRecentFrames) {
  FrameLru<int> lru(2);
  int calls = 0;
  auto f = [&](std::size_t i) { return lru.require(i, [&] { ++calls; return int(i) * 10; }); };
  EXPECT_EQ(f(1), 10);
  EXPECT_EQ(f(2), 20);
  EXPECT_EQ(f(1), 10);  // cached, now the most recent
  EXPECT_EQ(f(3), 30);  // drops 2
  EXPECT_EQ(calls, 3);
  f(1);
  EXPECT_EQ(calls, 3);
  f(2);
  EXPECT_EQ(calls, 4);
  EXPECT_EQ(lru.size(), 2u);
}

TEST(CartoonColors, EachSchemeGivesTheResidueItsColour) {
  Workbench wb;
  auto& d = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/pdb/1crn.pdb")));
  const auto& m = d.molecule();
  CartoonRepresentation rep;
  auto by_ss = cartoon_residue_colors(m, rep);
  ASSERT_EQ(by_ss.size(), m.residue_count());
  for (std::size_t r = 0; r < m.residue_count(); ++r) {
    const auto ss = m.residues[r].ss;
    EXPECT_EQ(by_ss[r], ss == mol::SecondaryStructure::helix    ? rep.helix_color
                        : ss == mol::SecondaryStructure::strand ? rep.sheet_color
                        : ss == mol::SecondaryStructure::turn   ? rep.turn_color
                                                                : rep.coil_color);
  }
  // Given secondary structure wins over the file's.
  std::vector<mol::SecondaryStructure> all_helix(m.residue_count(), mol::SecondaryStructure::helix);
  for (auto c : cartoon_residue_colors(m, rep, all_helix)) EXPECT_EQ(c, rep.helix_color);
  rep.color = CartoonColorBy::rainbow;  // one chain of 46: red end to violet end
  auto rainbow = cartoon_residue_colors(m, rep);
  EXPECT_EQ(rainbow.front(), ramp_color(Ramp::rainbow, 0.0));
  EXPECT_EQ(rainbow.back(), ramp_color(Ramp::rainbow, 1.0));
  rep.color = CartoonColorBy::per_atom;  // mean over the residue's atoms, on the polymer's range
  std::vector<float> v(m.atom_count(), 0.0f);
  for (std::uint32_t a = m.residues[10].first_atom; a < m.residues[10].first_atom + m.residues[10].atom_count; ++a) v[a] = 2.0f;
  auto values = cartoon_residue_colors(m, rep, {}, v);
  EXPECT_EQ(values[10], ramp_color(Ramp::viridis, 1.0));
  EXPECT_EQ(values[0], ramp_color(Ramp::viridis, 0.0));
  for (auto c : cartoon_residue_colors(m, rep, {}, std::span<const float>(v).first(3))) EXPECT_EQ(c, rep.uniform_color);
  rep.color = CartoonColorBy::chain;
  for (auto c : cartoon_residue_colors(m, rep)) EXPECT_EQ(c, categorical_color(0));
}

TEST(CartoonLayer, RainbowSpansTheProteinNotTheWater) {
  Workbench wb;
  auto& d = open_tem1(wb);
  const auto& m = d.molecule();
  CartoonRepresentation rep;
  rep.color = CartoonColorBy::rainbow;
  const auto colors = cartoon_residue_colors(m, rep);
  std::size_t last_protein = 0;
  for (std::size_t r = 0; r < m.residue_count(); ++r)
    if (m.residues[r].atom_count && m.classification[m.residues[r].first_atom] == mol::AtomClass::protein) last_protein = r;
  EXPECT_EQ(colors[last_protein], ramp_color(Ramp::rainbow, 1.0));
}

TEST(CartoonLayer, AloneItFramesThePolymerNotTheWaterBox) {
  Workbench wb;
  auto& d = open_tem1(wb);
  const Bounds all = d.bounds();
  d.layers().find("spacefill")->set_visible(false);
  add_cartoon(d);
  const Bounds polymer = d.bounds();
  EXPECT_LT(glm::length(polymer.size()), 0.8 * glm::length(all.size()));
}

TEST(CartoonLayer, VerticesTakeTheirResiduesColour) {
  Workbench wb;
  auto& d = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/pdb/1crn.pdb")));
  auto& c = add_cartoon(d);
  const auto& b = c.batches();
  const auto g = mol::build_cartoon(d.molecule());
  ASSERT_FALSE(g.geometry.triangles.empty());
  ASSERT_EQ(b.meshes.size(), 1u);
  const MeshData& mesh = b.meshes[0];
  ASSERT_EQ(mesh.positions.size(), g.geometry.positions.size());
  EXPECT_EQ(mesh.style.color_source, render::ColorSource::vertex);
  const auto colors = cartoon_residue_colors(d.molecule(), c.representation());
  const glm::vec3 o(mesh.origin);
  for (std::size_t v = 0; v < mesh.positions.size(); v += 7) {
    EXPECT_EQ(mesh.vertex_colors[v], colors[g.geometry.vertex_residue[v]]);
    EXPECT_LT(glm::length(mesh.positions[v] + o - g.geometry.positions[v]), 1e-3f);
  }
  EXPECT_EQ(c.stats().triangle_count, g.geometry.triangles.size() / 3);
  EXPECT_GT(c.stats().residues_drawn, 40);
  EXPECT_EQ(c.stats().pieces, 1);  // one chain, no break
}
