// Documents hold layers: they can be added, hidden, reordered and removed; each saves its own
// settings, and a session round trip gives back the same stack (keys this version does not know
// included). Layer batches are rebuilt only when what they come from moves.
#include <gtest/gtest.h>

#include <fstream>

#include "tessera/app/layers/atom_layer.hpp"
#include "tessera/app/layers/quality_layer.hpp"
#include "tessera/app/layers/registry.hpp"
#include "tessera/app/layers/surface_layer.hpp"
#include "tessera/app/mesh_document.hpp"
#include "tessera/app/molecule_document.hpp"
#include "tessera/app/workbench.hpp"
#include "tessera/core/status.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;
using nlohmann::json;

namespace {

std::vector<std::string> types(const LayerStack& s) {
  std::vector<std::string> v;
  for (std::size_t i = 0; i < s.size(); ++i) v.push_back(s[i].type());
  return v;
}

MeshDocument& open_w1000(Workbench& wb) {
  return dynamic_cast<MeshDocument&>(wb.open(test::shared_data("fe/pynastran__W1000BOstat.dat")));
}

}  // namespace

TEST(Layers, AddHideReorderRemove) {
  Workbench wb;
  auto& d = open_w1000(wb);
  auto& layers = d.layers();
  EXPECT_EQ(types(layers), (std::vector<std::string>{"surface", "quality", "boundary_edges", "nonmanifold_edges", "warp_diagonals"}));
  const auto rev = layers.revision();
  Layer* warp = layers.find("warp_diagonals");
  ASSERT_TRUE(warp);
  EXPECT_FALSE(warp->visible());
  warp->set_visible(true);
  EXPECT_NE(layers.revision(), rev);
  layers.move(4, 1);
  EXPECT_EQ(types(layers), (std::vector<std::string>{"surface", "warp_diagonals", "quality", "boundary_edges", "nonmanifold_edges"}));
  layers.remove(3);
  EXPECT_EQ(layers.find("boundary_edges"), nullptr);
  layers.add(make_mesh_layer("boundary_edges", d));
  EXPECT_EQ(types(layers).back(), "boundary_edges");
  // The session says the same: order, presence, visibility.
  const json s = d.settings();
  ASSERT_EQ(s["layers"].size(), 5u);
  EXPECT_EQ(s["layers"][1]["type"], "warp_diagonals");
  EXPECT_EQ(s["layers"][1]["visible"], true);
  EXPECT_EQ(s["warp_diagonals"], true);
  EXPECT_EQ(s["boundary_edges"], true);  // an added layer is shown
  EXPECT_THROW(make_mesh_layer("no_such_layer", d), Error);
}

TEST(Layers, HiddenLayerStillBuildsButIsNotSavedAsShown) {
  Workbench wb;
  auto& d = open_w1000(wb);
  Layer& warp = *d.layers().find("warp_diagonals");
  EXPECT_GT(warp.batches().lines.at(0).segment_count(), 0u);  // W1000 has quads warped beyond 15 deg
  EXPECT_EQ(d.settings()["warp_diagonals"], false);
}

TEST(Layers, MeshSettingsRoundTripThroughTheSession) {
  auto dir = test::out_dir("layers");
  Workbench wb;
  auto& d = open_w1000(wb);
  auto& rep = d.surface().representation();
  rep.smooth = true;
  rep.edge_color = pack_rgba(1, 2, 3, 4);
  rep.edge_width_px = 2.5f;
  rep.color_by = MeshColorBy::uniform;
  d.surface().touch();
  d.quality_colors().params().metric = fe::Metric::aspect;
  d.quality_colors().params().range_lo = 1.0;
  d.quality_colors().params().range_hi = 3.0;
  d.quality_colors().set_visible(true);
  d.layers().find("nonmanifold_edges")->set_visible(true);
  d.layers().move(2, 4);  // boundary edges on top
  d.set_parts({.hidden = {3}, .isolated = {}});
  wb.save_session(dir / "mesh.json");

  Workbench again;
  again.load_session(dir / "mesh.json");
  auto& e = dynamic_cast<MeshDocument&>(*again.workspace(WorkspaceKind::fe).documents.at(0));
  EXPECT_EQ(types(e.layers()), types(d.layers()));
  for (std::size_t i = 0; i < d.layers().size(); ++i) {
    EXPECT_EQ(e.layers()[i].visible(), d.layers()[i].visible()) << d.layers()[i].type();
    EXPECT_EQ(e.layers()[i].settings(), d.layers()[i].settings()) << d.layers()[i].type();
  }
  EXPECT_TRUE(e.surface().representation().smooth);
  EXPECT_EQ(e.surface().representation().edge_color, pack_rgba(1, 2, 3, 4));
  EXPECT_EQ(e.quality_colors().params().metric, fe::Metric::aspect);
  EXPECT_EQ(e.parts().hidden, std::vector<std::int64_t>{3});
}

TEST(Layers, AtomLayersRoundTripAndKeepUnknownKeys) {
  auto dir = test::out_dir("layers");
  std::filesystem::copy_file(test::shared_data("mol/pdb/1crn.pdb"), dir / "1crn.pdb", std::filesystem::copy_options::overwrite_existing);
  json s = {{"format", "tessera-session"}, {"version", 1}, {"workspace", "mol"},
            {"mol", {{"documents", {{{"path", "1crn.pdb"},
                                     {"representations", {{{"type", "stick"}, {"selection", "protein"}, {"plugin", {{"x", 1}}},
                                                           {"uniform_color", {10, 20, 30, 255}}, {"color", "uniform"}},
                                                          {{"type", "lines"}, {"selection", "all"}, {"visible", false}}}}}}}}}};
  std::ofstream(dir / "mol.json") << s.dump();
  Workbench wb;
  wb.load_session(dir / "mol.json");
  auto& d = dynamic_cast<MoleculeDocument&>(*wb.workspace(WorkspaceKind::mol).documents.at(0));
  ASSERT_EQ(d.atom_layers().size(), 2u);
  EXPECT_EQ(d.atom_layers()[0]->representation().style, AtomStyle::stick);
  EXPECT_EQ(d.atom_layers()[0]->representation().uniform_color, pack_rgba(10, 20, 30, 255));
  EXPECT_FALSE(d.atom_layers()[1]->visible());
  d.layers().move(1, 0);
  wb.save_session(dir / "mol_out.json");
  std::ifstream in(dir / "mol_out.json");
  const json out = json::parse(in);
  const json& reps = out["mol"]["documents"][0]["representations"];
  ASSERT_EQ(reps.size(), 2u);
  EXPECT_EQ(reps[0]["type"], "lines");
  EXPECT_EQ(reps[0]["visible"], false);
  EXPECT_EQ(reps[1]["plugin"]["x"], 1);  // unknown key of that layer kept
  EXPECT_EQ(reps[1]["uniform_color"], json({10, 20, 30, 255}));
}

TEST(Layers, BatchesRebuildOnlyWhenTheirSourceMoves) {
  Workbench wb;
  auto& d = open_w1000(wb);
  Layer& surface = d.surface();
  const auto* first = surface.batches().meshes.at(0).triangle_colors.data();
  EXPECT_EQ(surface.batches().meshes.at(0).triangle_colors.data(), first);  // not rebuilt
  const auto geometry = d.cache_counts().geometry;
  d.quality_colors().set_visible(true);  // colours change, geometry does not
  const auto& colors = surface.batches().meshes.at(0).triangle_colors;
  EXPECT_EQ(d.cache_counts().geometry, geometry);
  const auto expect = d.quality_colors().element_colors();
  const auto& shells = d.require_geometry().triangle_shells;
  for (std::size_t t = 0; t < colors.size(); t += 101) EXPECT_EQ(colors[t], expect[std::size_t(shells[t])]);
}
