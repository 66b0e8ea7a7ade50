// The deviation map layer and its Repair-panel section: node colours from known displacements
// (neutral at or below the lower limit, the ramp's top at the upper one), a session round trip of
// its settings, and the section on ImGui's null backend running the map as a job.
#include <gtest/gtest.h>

#include "../../../src/app/gui/repair_sections.hpp"  // private to the app library
#include "null_imgui.hpp"
#include "tessera/app/layers/deviation_layer.hpp"
#include "tessera/app/layers/registry.hpp"
#include "tessera/app/mesh_document.hpp"
#include "tessera/app/workbench.hpp"
#include "tessera/core/palette.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;

namespace {

MeshDocument& open_w1000(Workbench& wb) {
  return dynamic_cast<MeshDocument&>(wb.open(test::shared_data("fe/pynastran__W1000BOstat.dat")));
}

// Lifts the first `count` nodes used by shells by `dz` (node moves as an edit would make them).
std::vector<std::int32_t> lift(MeshDocument& d, std::size_t count, double dz) {
  auto surface = fe::shell_surface(d.model());
  std::vector<std::int32_t> nodes;
  std::vector<glm::dvec3> to;
  for (std::size_t n = 0; n < surface.used.size() && nodes.size() < count; n += 97)
    if (surface.used[n]) {
      nodes.push_back(std::int32_t(n));
      to.push_back(d.model().node_position(n) + glm::dvec3(0, 0, dz));
    }
  d.model_ptr()->apply_node_moves(nodes, to);
  return nodes;
}

}  // namespace

TEST(DeviationLayer, ColoursNodesByDistanceNeutralBelowTheLowerLimit) {
  Workbench wb;
  auto& d = open_w1000(wb);
  auto& layer = static_cast<DeviationLayer&>(d.layers().add(std::make_unique<DeviationLayer>(d)));
  EXPECT_EQ(layer.reference_label(), "the mesh as loaded");
  EXPECT_TRUE(layer.batches().meshes.empty());  // nothing before the first result
  const auto moved = lift(d, 20, 5.0);
  layer.params().lower = 1.0;
  layer.params().upper = 5.0;
  layer.params().sample_elements = false;
  layer.set_result(layer.compute());
  ASSERT_TRUE(layer.result()->status.ok());
  EXPECT_FALSE(layer.stale());
  const auto& b = layer.batches();
  ASSERT_EQ(b.meshes.size(), 1u);
  const auto& colors = b.meshes[0].vertex_colors;
  ASSERT_EQ(colors.size(), d.model().node_count());
  EXPECT_EQ(b.meshes[0].style.color_source, render::ColorSource::vertex);
  // A lifted node whose neighbours stayed is |dz| = 5 from the loaded surface at most, and more
  // than the lower limit (its neighbours' triangles tilt by less than 90 degrees): on the ramp.
  std::size_t on_ramp = 0;
  for (auto n : moved) {
    const double dist = layer.result()->node_distances[std::size_t(n)];
    EXPECT_LE(dist, 5.0 + 1e-9);
    if (dist > 1.0) {
      ++on_ramp;
      EXPECT_NE(colors[std::size_t(n)], DeviationLayer::neutral);
    }
  }
  EXPECT_GT(on_ramp, 10u);
  std::size_t neutral = 0;
  for (std::size_t n = 0; n < colors.size(); ++n)
    if (layer.result()->node_distances[n] <= 1.0) neutral += colors[n] == DeviationLayer::neutral;
  EXPECT_GT(neutral, d.model().node_count() - 20 * 8);  // unmoved nodes are at 0: neutral
  EXPECT_EQ(layer.color_of(5.0), ramp_color(Ramp::viridis, 1.0));
  EXPECT_EQ(layer.color_of(3.0), ramp_color(Ramp::viridis, 0.5));
  EXPECT_EQ(layer.color_of(0.5), DeviationLayer::neutral);
  // An edit makes the result stale; the panel offers to run again.
  lift(d, 1, 1.0);
  EXPECT_TRUE(layer.stale());
}

TEST(DeviationLayer, SettingsRoundTripThroughTheSession) {
  Workbench wb;
  auto& d = open_w1000(wb);
  auto& layer = static_cast<DeviationLayer&>(d.layers().add(make_mesh_layer("deviation", d)));
  layer.params().lower = 0.25;
  layer.params().samples = 5;
  layer.params().backward = false;
  const auto saved = layer.settings();
  DeviationLayer other(d);
  other.apply_settings(saved);
  EXPECT_EQ(other.params().lower, 0.25);
  EXPECT_FALSE(other.params().upper.has_value());
  EXPECT_EQ(other.params().samples, 5);
  EXPECT_FALSE(other.params().backward);
  EXPECT_THROW(other.apply_settings({{"samples", 0}}), Error);  // range checked, key named
}

TEST(DeviationSection, RunsTheMapAsAJobOnTheNullBackend) {
  test::NullImGui imgui;
  Workbench wb;
  GuiState gui;
  auto& d = open_w1000(wb);
  auto frame = [&] {
    imgui.frame([&] {
      ImGui::SetNextWindowPos(ImVec2(0, 0));
      ImGui::SetNextWindowSize(ImVec2(500, 780));
      ImGui::Begin("Repair");
      draw_deviation_section(gui, wb, d);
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
  frame();
  frame();
  EXPECT_EQ(d.layers().find_as<DeviationLayer>(), nullptr);  // nothing until asked
  click("deviation.snapshot");
  auto* layer = d.layers().find_as<DeviationLayer>();
  ASSERT_NE(layer, nullptr);
  EXPECT_FALSE(gui.items.count("deviation.stats"));
  lift(d, 10, 2.0);
  layer->params().sample_elements = false;
  frame();
  ASSERT_TRUE(gui.items.count("deviation.run"));
  click("deviation.run");
  EXPECT_NE(layer->job, 0);  // submitted to the workbench's job runner
  wb.jobs.wait_all();        // and its completion hands the result to the layer
  frame();
  EXPECT_EQ(layer->job, 0);  // the section noticed the job has gone
  ASSERT_TRUE(layer->result().has_value());
  EXPECT_NEAR(layer->result()->max, 2.0, 1e-9);  // the lifted nodes, measured against the snapshot
  frame();
  EXPECT_TRUE(layer->visible());
  EXPECT_TRUE(gui.items.count("deviation.stats"));
  EXPECT_TRUE(gui.items.count("deviation.legend"));
}
