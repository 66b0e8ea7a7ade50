// The remesh distance volume layer (docs/remesh_volume_layer.md) on a small plate: each kind of
// voxel it draws against a brute-force count over the whole grid through the DistanceVolume API
// (not the layer's block walk), the crossed cells against the dual mesh's cubes, hidden kinds and
// the cap, its settings through a session (the volume itself not saved), and the Repair panel's
// "Show volume" on ImGui's null backend running the volume as a job.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <tuple>

#include "../../../src/app/gui/repair_sections.hpp"  // private to the app library
#include "null_imgui.hpp"
#include "tessera/app/layers/registry.hpp"
#include "tessera/app/layers/remesh_before_layer.hpp"
#include "tessera/app/layers/remesh_volume_layer.hpp"
#include "tessera/app/mesh_document.hpp"
#include "tessera/app/workbench.hpp"
#include "tessera/fe/remesh/dual_mesh.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "fe_test_meshes.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;
using Voxel = std::tuple<int, int, int>;

namespace {

fe::FeModel plate(int nx, int ny) { return test::plate_of_quads(nx, ny, 7); }

fe::VolumeParams half_unit() {
  fe::VolumeParams p;
  p.voxel_size = 0.5;
  return p;
}

// What the layer should show, counted over every voxel and every cell of the grid (and the cells
// one voxel outside it) with distance() and beyond_rim() alone.
struct Expected {
  std::set<Voxel> negative, positive, rim, invalid_edge;
  std::size_t crossed = 0, valid = 0, rim_total = 0;
};

Expected count_independently(const fe::DistanceVolume& vol) {
  Expected e;
  const glm::ivec3 n = vol.dims();
  const double h = vol.voxel_size();
  for (int z = 0; z < n.z; ++z)
    for (int y = 0; y < n.y; ++y)
      for (int x = 0; x < n.x; ++x) {
        const auto d = vol.distance({x, y, z});
        if (!d) continue;
        ++e.valid;
        const bool rim = vol.beyond_rim({x, y, z});
        e.rim_total += rim;
        if (std::abs(*d) >= h) continue;
        (rim ? e.rim : *d < 0 ? e.negative : e.positive).insert({x, y, z});
      }
  for (int z = -1; z < n.z; ++z)
    for (int y = -1; y < n.y; ++y)
      for (int x = -1; x < n.x; ++x) {
        bool neg = false, pos = false;
        std::vector<Voxel> invalid;
        for (int k = 0; k < 8; ++k) {
          const glm::ivec3 v(x + (k & 1), y + ((k >> 1) & 1), z + ((k >> 2) & 1));
          const auto d = vol.distance(v);
          if (!d) invalid.push_back({v.x, v.y, v.z});
          else if (*d < 0) neg = true;
          else pos = true;
        }
        if (!neg || !pos) continue;
        if (invalid.empty()) ++e.crossed;
        e.invalid_edge.insert(invalid.begin(), invalid.end());
      }
  return e;
}

// The voxels of the layer's spheres of one colour, back to indices through the volume's grid.
std::set<Voxel> drawn(RemeshVolumeLayer& layer, const MeshDocument& doc, Rgba color, float radius_factor) {
  const fe::DistanceVolume& vol = layer.volume()->result.volume;
  std::set<Voxel> out;
  for (const SphereData& s : layer.batches().spheres)
    for (std::size_t i = 0; i < s.colors.size(); ++i) {
      if (s.colors[i] != color) continue;
      EXPECT_NEAR(s.center_radius[i].w, radius_factor * vol.voxel_size(), 1e-6);
      const glm::dvec3 g = (s.origin + glm::dvec3(glm::vec3(s.center_radius[i])) - vol.origin()) / vol.voxel_size();
      const glm::ivec3 v(glm::round(g));
      EXPECT_LT(glm::length(g - glm::dvec3(v)), 1e-3) << "a sphere off the voxel grid";
      EXPECT_EQ(s.origin, doc.origin());
      out.insert({v.x, v.y, v.z});
    }
  return out;
}

std::size_t sphere_count(RemeshVolumeLayer& layer) {
  std::size_t n = 0;
  for (const SphereData& s : layer.batches().spheres) n += s.colors.size();
  return n;
}

std::shared_ptr<const RemeshVolume> plate_volume(const MeshDocument& doc) {
  return prepare_remesh_volume(doc.model(), 0, half_unit())(Progress::none());
}

void expect_kinds_as_counted(RemeshVolumeLayer& layer, const MeshDocument& doc, const Expected& e) {
  EXPECT_EQ(drawn(layer, doc, RemeshVolumeLayer::negative_color, RemeshVolumeLayer::sphere_radius), e.negative);
  EXPECT_EQ(drawn(layer, doc, RemeshVolumeLayer::positive_color, RemeshVolumeLayer::sphere_radius), e.positive);
  EXPECT_EQ(drawn(layer, doc, RemeshVolumeLayer::beyond_rim_color, RemeshVolumeLayer::sphere_radius), e.rim);
  EXPECT_EQ(drawn(layer, doc, RemeshVolumeLayer::invalid_color, RemeshVolumeLayer::invalid_radius), e.invalid_edge);
  EXPECT_EQ(sphere_count(layer), e.negative.size() + e.positive.size() + e.rim.size() + e.invalid_edge.size()) << "each voxel once";
}

}  // namespace

TEST(RemeshVolumeLayer, DrawsEachKindOfVoxelAsCountedFromTheVolume) {
  MeshDocument doc(std::make_shared<fe::FeModel>(plate(6, 4)));
  auto& layer = static_cast<RemeshVolumeLayer&>(doc.layers().add(make_mesh_layer("remesh_volume", doc)));
  EXPECT_NE(layer.label().find("recompute"), std::string::npos) << layer.label();
  EXPECT_TRUE(layer.batches().spheres.empty() && layer.batches().lines.empty());  // nothing until a volume is set

  layer.set_volume(plate_volume(doc));
  ASSERT_TRUE(layer.volume()->result.status.ok());
  const fe::DistanceVolume& vol = layer.volume()->result.volume;
  const Expected e = count_independently(vol);
  // The premise: the plate's rim gives every kind (rim_extension 2 voxels, then invalid).
  ASSERT_GT(e.negative.size(), 0u);
  ASSERT_GT(e.positive.size(), 0u);
  ASSERT_GT(e.rim.size(), 0u);
  ASSERT_GT(e.invalid_edge.size(), 0u);
  EXPECT_EQ(e.valid, vol.valid_count());

  expect_kinds_as_counted(layer, doc, e);
  EXPECT_TRUE(layer.batches().lines.empty()) << "cells are off by default";
  const VolumeDiagnosis& g = layer.volume()->diagnosis;
  EXPECT_EQ(g.valid, e.valid);
  EXPECT_EQ(g.beyond_rim_total, e.rim_total);
  EXPECT_EQ(g.memory_bytes, vol.memory_bytes());

  // Cells: 12 edges each, as many as the dual mesh makes cubes with a piece of the surface.
  layer.params().cells = true;
  layer.touch();
  ASSERT_EQ(layer.batches().lines.size(), 1u);
  EXPECT_EQ(layer.batches().lines[0].segment_count(), 12 * e.crossed);
  EXPECT_EQ(int(e.crossed), fe::extract_dual_mesh(vol).cubes);
  EXPECT_EQ(layer.label().find("capped"), std::string::npos) << layer.label();
  EXPECT_NE(layer.label().find("part 7"), std::string::npos) << layer.label();

  // An edit makes it stale; it is still drawn.
  doc.model_ptr()->apply_node_moves(std::vector<std::int32_t>{0}, std::vector<glm::dvec3>{glm::dvec3(0, 0, 0.5)});
  EXPECT_TRUE(layer.stale());
  EXPECT_NE(layer.label().find("recompute"), std::string::npos) << layer.label();
  EXPECT_EQ(sphere_count(layer), e.negative.size() + e.positive.size() + e.rim.size() + e.invalid_edge.size());
}

// A curved part at a fine voxel: many blocks, the band crossing their faces every way, so cells
// whose corners lie in several blocks (or one outside the stored ones) are counted once.
TEST(RemeshVolumeLayer, CountsHoldOnAnOpenTubeOfManyBlocks) {
  MeshDocument doc(std::make_shared<fe::FeModel>(test::open_cylinder(24, 4)));
  auto& layer = static_cast<RemeshVolumeLayer&>(doc.layers().add(make_mesh_layer("remesh_volume", doc)));
  fe::VolumeParams p;
  p.voxel_size = 0.07;
  layer.set_volume(prepare_remesh_volume(doc.model(), 0, p)(Progress::none()));
  ASSERT_TRUE(layer.volume()->result.status.ok());
  const fe::DistanceVolume& vol = layer.volume()->result.volume;
  ASSERT_GT(vol.blocks().size(), 50u);
  const Expected e = count_independently(vol);
  ASSERT_GT(e.invalid_edge.size(), 0u);
  ASSERT_GT(e.rim.size(), 0u);
  expect_kinds_as_counted(layer, doc, e);
  layer.params().cells = true;
  layer.touch();
  EXPECT_EQ(layer.batches().lines.at(0).segment_count(), 12 * e.crossed);
  EXPECT_EQ(int(e.crossed), fe::extract_dual_mesh(vol).cubes);
}

// A volume made by hand, valid voxels on the low faces of a block whose neighbours are not
// stored: the cubes reaching into those neighbours (their lowest corner outside every stored
// block) stop the mesh too, and a volume builder may leave such a band edge.
TEST(RemeshVolumeLayer, DiagnosisSeesCubesReachingOutOfTheStoredBlocks) {
  fe::DistanceVolume vol(glm::dvec3(0.0), 1.0, glm::ivec3(24));
  vol.set({8, 8, 8}, -0.4f);
  vol.set({8, 9, 8}, 0.6f);
  vol.set({9, 8, 8}, 0.3f, true);
  vol.set({12, 12, 12}, 0.2f);  // alone: no sign change, nothing at its edge
  const VolumeDiagnosis g = diagnose_volume(vol);
  const Expected e = count_independently(vol);
  const auto as_set = [](const std::vector<glm::ivec3>& v) {
    std::set<Voxel> s;
    for (const auto& x : v) s.insert({x.x, x.y, x.z});
    EXPECT_EQ(s.size(), v.size()) << "each voxel once";
    return s;
  };
  EXPECT_EQ(as_set(g.near_negative), e.negative);
  EXPECT_EQ(as_set(g.near_positive), e.positive);
  EXPECT_EQ(as_set(g.beyond_rim), e.rim);
  EXPECT_EQ(as_set(g.invalid_edge), e.invalid_edge);
  EXPECT_EQ(g.crossed_cells.size(), e.crossed);
  EXPECT_EQ(g.valid, 4u);
  EXPECT_EQ(g.beyond_rim_total, 1u);
  // The cubes round the pair (8, 8..9, 8) whose lowest corner is at x = 7, y = 7 or z = 7 lie in
  // blocks that hold nothing; their invalid corners count as well.
  EXPECT_TRUE(e.invalid_edge.count({7, 8, 7}));
  // Six cubes hold the negative voxel and a positive one; their 24 corners less the three valid.
  EXPECT_EQ(e.invalid_edge.size(), 21u);
}

TEST(RemeshVolumeLayer, HiddenKindsProduceNothingAndTheCapThinsEvenly) {
  MeshDocument doc(std::make_shared<fe::FeModel>(plate(6, 4)));
  auto& layer = static_cast<RemeshVolumeLayer&>(doc.layers().add(make_mesh_layer("remesh_volume", doc)));
  layer.set_volume(plate_volume(doc));
  const VolumeDiagnosis& g = layer.volume()->diagnosis;
  const std::size_t all = g.near_negative.size() + g.near_positive.size() + g.beyond_rim.size() + g.invalid_edge.size();
  const auto colours = [&] {
    std::set<Rgba> c;
    for (const SphereData& s : layer.batches().spheres) c.insert(s.colors.begin(), s.colors.end());
    return c;
  };
  layer.params().near_voxels = false;
  layer.touch();
  EXPECT_EQ(colours(), (std::set<Rgba>{RemeshVolumeLayer::beyond_rim_color, RemeshVolumeLayer::invalid_color}));
  layer.params().beyond_rim = false;
  layer.touch();
  EXPECT_EQ(colours(), (std::set<Rgba>{RemeshVolumeLayer::invalid_color}));
  layer.params().invalid_edge = false;
  layer.touch();
  EXPECT_TRUE(layer.batches().spheres.empty());
  EXPECT_TRUE(layer.batches().lines.empty());
  layer.params().near_voxels = true;
  layer.touch();
  EXPECT_EQ(colours(), (std::set<Rgba>{RemeshVolumeLayer::negative_color, RemeshVolumeLayer::positive_color}));

  // The cap: invalid voxels first, the rest thinned to what is left; the label says so.
  layer.params() = {};
  layer.params().max_spheres = int(g.invalid_edge.size()) + 10;
  layer.touch();
  EXPECT_EQ(sphere_count(layer), g.invalid_edge.size() + 10);
  EXPECT_EQ(drawn(layer, doc, RemeshVolumeLayer::invalid_color, RemeshVolumeLayer::invalid_radius).size(), g.invalid_edge.size());
  const VolumeDrawCounts counts = layer.draw_counts();  // what the label says, per kind, as drawn
  EXPECT_EQ(counts.spheres(), g.invalid_edge.size() + 10);
  EXPECT_EQ(counts.near_negative, drawn(layer, doc, RemeshVolumeLayer::negative_color, RemeshVolumeLayer::sphere_radius).size());
  EXPECT_EQ(counts.near_positive, drawn(layer, doc, RemeshVolumeLayer::positive_color, RemeshVolumeLayer::sphere_radius).size());
  EXPECT_EQ(counts.beyond_rim, drawn(layer, doc, RemeshVolumeLayer::beyond_rim_color, RemeshVolumeLayer::sphere_radius).size());
  EXPECT_GT(counts.near_negative + counts.near_positive, 0u) << "thinned evenly, not cut after the first kind";
  EXPECT_NE(layer.label().find("capped: " + std::to_string(all) + " voxels"), std::string::npos) << layer.label();
  layer.params().max_spheres = 3;
  layer.touch();
  EXPECT_EQ(sphere_count(layer), 3u);
  layer.params() = {};
  layer.params().cells = true;
  layer.params().max_cells = 2;
  layer.touch();
  EXPECT_EQ(layer.batches().lines.at(0).segment_count(), 24u);
  EXPECT_NE(layer.label().find("capped"), std::string::npos) << layer.label();
}

TEST(RemeshVolumeLayer, SettingsRoundTripThroughASessionButNotTheVolume) {
  const auto dir = test::out_dir("remesh_volume_layer");
  io::write_fe_model(plate(6, 4), dir / "plate.k");
  Workbench wb;
  auto& d = dynamic_cast<MeshDocument&>(wb.open(dir / "plate.k"));
  auto& layer = static_cast<RemeshVolumeLayer&>(d.layers().add(make_mesh_layer("remesh_volume", d)));
  layer.set_volume(plate_volume(d));
  layer.params().near_voxels = false;
  layer.params().cells = true;
  layer.params().max_spheres = 1234;
  wb.save_session(dir / "volume.json");

  // A key of a later version beside the layer's.
  nlohmann::json s = nlohmann::json::parse(io::read_file(dir / "volume.json"));
  auto& entry = s["fe"]["documents"][0];
  EXPECT_EQ(entry["volume_max_spheres"], 1234);
  EXPECT_EQ(entry["volume_near_voxels"], false);
  entry["volume_future_key"] = 7;
  io::write_file_atomic(dir / "volume_future.json", s.dump(2));

  Workbench again;
  again.load_session(dir / "volume_future.json");
  auto& e = dynamic_cast<MeshDocument&>(*again.workspace(WorkspaceKind::fe).documents.at(0));
  auto* back = e.layers().find_as<RemeshVolumeLayer>();
  ASSERT_NE(back, nullptr);
  EXPECT_FALSE(back->params().near_voxels);
  EXPECT_TRUE(back->params().cells);
  EXPECT_TRUE(back->params().beyond_rim);
  EXPECT_EQ(back->params().max_spheres, 1234);
  EXPECT_EQ(back->volume(), nullptr) << "the volume is not saved";
  EXPECT_NE(back->label().find("recompute"), std::string::npos) << back->label();
  EXPECT_TRUE(back->batches().spheres.empty());
  again.save_session(dir / "volume_again.json");
  EXPECT_EQ(nlohmann::json::parse(io::read_file(dir / "volume_again.json"))["fe"]["documents"][0]["volume_future_key"], 7)
      << "unknown keys kept";

  // Values are validated, the key named, the layer unchanged.
  for (const nlohmann::json& bad : {nlohmann::json{{"volume_max_spheres", 0}}, nlohmann::json{{"volume_cells", "yes"}}}) {
    try {
      back->apply_settings(bad);
      ADD_FAILURE() << bad.dump() << " accepted";
    } catch (const Error& err) {
      EXPECT_NE(std::string(err.what()).find(bad.begin().key()), std::string::npos) << err.what();
    }
  }
  EXPECT_EQ(back->params().max_spheres, 1234);
  EXPECT_TRUE(back->params().cells);
}

TEST(RemeshVolumeSection, ShowVolumeRunsAJobAndShowsTheLayer) {
  test::NullImGui imgui;
  ImGui::GetIO().DisplaySize = ImVec2(1280, 3000);  // the whole section, Show volume included
  Workbench wb;
  GuiState gui;
  auto& d = static_cast<MeshDocument&>(wb.add_document(std::make_unique<MeshDocument>(std::make_shared<fe::FeModel>(plate(6, 4)))));
  auto frame = [&] {
    imgui.frame([&] {
      ImGui::SetNextWindowPos(ImVec2(0, 0));
      ImGui::SetNextWindowSize(ImVec2(600, 2900));
      ImGui::Begin("Repair");
      draw_remesh_section(gui, wb, d);
      ImGui::End();
    });
  };
  auto click = [&](const std::string& key) {
    ASSERT_TRUE(gui.items.count(key)) << key;
    const auto r = gui.items.at(key);
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = ImVec2((r.x0 + r.x1) / 2, (r.y0 + r.y1) / 2);
    frame();
    frame();
    io.MouseDown[0] = true;
    frame();
    io.MouseDown[0] = false;
    frame();
  };
  d.set_selection({"selection", {}, {3}, {}});  // an element of the plate: its part is the one shown
  frame();
  frame();
  EXPECT_EQ(d.layers().find_as<RemeshVolumeLayer>(), nullptr);  // nothing until asked
  click("repair.remesh.volume");
  wb.jobs.wait_all();
  frame();
  auto* layer = d.layers().find_as<RemeshVolumeLayer>();
  ASSERT_NE(layer, nullptr);
  ASSERT_NE(layer->volume(), nullptr);
  EXPECT_TRUE(layer->visible());
  EXPECT_EQ(layer->volume()->part_id, 7);
  EXPECT_NE(layer->volume()->params.voxel_size, std::optional<double>(0.5));  // the section's parameters: the median edge
  EXPECT_NEAR(layer->volume()->result.volume.voxel_size(), 1.0, 1e-9);
  frame();
  EXPECT_TRUE(gui.items.count("repair.remesh.volume.figures"));
  bool logged = false;
  for (const auto& l : wb.log.entries()) logged |= l.text.find("Volume of part 7: " + std::to_string(layer->volume()->diagnosis.valid) + " valid voxels") != std::string::npos;
  EXPECT_TRUE(logged);
}

// The part before a remesh as a wireframe layer: each element edge once, in the layer's colour,
// registered for sessions, and empty (with a label that says so) until a remesh gives it a part.
TEST(RemeshBeforeLayer, TheOldPartsEdgesEachOnce) {
  const fe::FeModel old = plate(6, 4);
  MeshDocument doc(std::make_shared<fe::FeModel>(old));
  RemeshBeforeLayer layer(doc);
  EXPECT_NE(layer.label().find("none yet"), std::string::npos);
  EXPECT_TRUE(layer.batches().lines.empty());
  std::vector<std::int32_t> shells(old.shell_count());
  for (std::size_t s = 0; s < shells.size(); ++s) shells[s] = std::int32_t(s);
  layer.set_part(old, shells, 7);
  // A 6 x 4 grid of quads has 6 x 5 + 7 x 4 = 58 edges.
  ASSERT_EQ(layer.batches().lines.size(), 1u);
  const LineData& l = layer.batches().lines[0];
  EXPECT_EQ(l.segment_count(), 58u);
  EXPECT_EQ(layer.edge_count(), 58u);
  for (std::size_t i = 0; i < l.segment_count(); ++i) {
    EXPECT_EQ(l.colors[i], RemeshBeforeLayer::edge_color);
    const glm::dvec3 a = l.origin + glm::dvec3(l.positions[2 * i]), b = l.origin + glm::dvec3(l.positions[2 * i + 1]);
    EXPECT_NEAR(glm::length(b - a), 1.0, 1e-6) << "unit quads";
    EXPECT_NEAR(a.z, 0.37, 1e-6);
  }
  EXPECT_NE(layer.label().find("part 7"), std::string::npos) << layer.label();
  const auto& types = mesh_layer_types();
  EXPECT_TRUE(std::any_of(types.begin(), types.end(), [](const LayerTypeInfo& t) { return std::string(t.type) == "remesh_before"; }))
      << "a session can name it";
}
