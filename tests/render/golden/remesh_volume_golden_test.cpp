// The remesh distance volume layer (docs/remesh_volume_layer.md) on the beer can's bottom plate
// (data/samples/beer_can_mesh.k, part 2) near its rim. The session names the layer only (the
// volume is not saved); the volume is built here with the default parameters, as the Repair
// panel's Show volume does, so the reference follows the volume code: a change in which voxels
// are valid, beyond the rim or invalid shows up as a changed picture (review it, then rewrite the
// reference with TESSERA_UPDATE_GOLDEN=1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "golden.hpp"
#include "golden_content.hpp"
#include "tessera/app/layers/remesh_volume_layer.hpp"
#include "tessera/app/mesh_document.hpp"
#include "tessera/app/workbench.hpp"
#include "tessera/render/context.hpp"
#include "tessera/render/framebuffer.hpp"
#include "tessera/render/renderer.hpp"
#include "test_paths.hpp"

using namespace tessera;

class RemeshVolumeGolden : public ::testing::TestWithParam<render::Backend> {};

TEST_P(RemeshVolumeGolden, BeerCanBottomNearItsRim) {
  const auto backend = GetParam();
  app::Workbench wb;
  wb.load_session(test::source_dir("tests/sessions/beer_can_bottom_volume.json"));
  auto& doc = dynamic_cast<app::MeshDocument&>(*wb.workspace(app::WorkspaceKind::fe).documents.at(0));
  auto* layer = doc.layers().find_as<app::RemeshVolumeLayer>();
  ASSERT_NE(layer, nullptr);
  ASSERT_EQ(layer->volume(), nullptr);  // "recompute" until a volume is built
  const std::int32_t part = doc.model().find_part(2);
  ASSERT_GE(part, 0);
  layer->set_volume(app::prepare_remesh_volume(doc.model(), part, {})(Progress::none()));
  const app::VolumeDiagnosis& g = layer->volume()->diagnosis;
  ASSERT_GT(g.invalid_edge.size(), 0u);
  ASSERT_GT(g.beyond_rim.size(), 0u);
  ASSERT_FALSE(layer->draw_counts().capped());

  auto ctx = render::create_headless_context(backend);
  render::Renderer renderer;
  render::Framebuffer fb(wb.viewport_width, wb.viewport_height);
  wb.render(renderer, fb);
  const Image img = fb.read();
  wb.release_gpu();
  if (!(test::updating_goldens() && backend != render::Backend::egl)) {
    const auto outcome = test::compare_with_golden(img, "beer_can_bottom_volume");
    EXPECT_TRUE(outcome.matched) << "beer_can_bottom_volume on " << render::to_string(backend) << ": " << outcome.message;
  }
  // What the picture must show whatever the reference says: the layer's documented colours, each
  // kind seen near the rim (blue and orange on the plate's two sides, teal past the rim, red
  // where the band ends).
  const auto near = [&](Rgba c) {
    return test::count(img, [c](int r, int gr, int b) {
      return std::abs(r - red(c)) < 70 && std::abs(gr - green(c)) < 70 && std::abs(b - blue(c)) < 70 &&
             std::max({r, gr, b}) - std::min({r, gr, b}) > 90;
    });
  };
  // Orange above the plate (its normal side), blue under it seen past the rim's edge.
  EXPECT_GT(near(app::RemeshVolumeLayer::invalid_color), 1000u);
  EXPECT_GT(near(app::RemeshVolumeLayer::beyond_rim_color), 1000u);
  EXPECT_GT(near(app::RemeshVolumeLayer::positive_color), 1000u);
  EXPECT_GT(near(app::RemeshVolumeLayer::negative_color), 200u);
}

INSTANTIATE_TEST_SUITE_P(Backends, RemeshVolumeGolden, ::testing::Values(render::Backend::egl, render::Backend::osmesa),
                         [](const auto& info) { return std::string(render::to_string(info.param)); });
