// Hyperstreamline tubelets (docs/tubelets.md) on a synthetic helix whose e1 follows the tangent and
// whose elliptical section (l2 : l3 = 3 : 1) turns once about it, seen from the iso view:
// coloured by principal direction (|e1| as RGB) and by Westin's measures (the tensor shape runs
// linear -> planar -> spherical along the helix). The references follow the tubelet geometry and
// the sphere tracing: a changed picture is a changed algorithm (review it, then rewrite the
// reference with TESSERA_UPDATE_GOLDEN=1).
#include <gtest/gtest.h>

#include <algorithm>

#include "golden.hpp"
#include "golden_content.hpp"
#include "tessera/dti/synthetic_tracks.hpp"
#include "tessera/dti/tubelets.hpp"
#include "tessera/render/context.hpp"
#include "tessera/render/framebuffer.hpp"
#include "tessera/render/renderer.hpp"

using namespace tessera;

namespace {

struct HelixCase {
  const char* name;
  dti::TubeletColoring coloring;
  bool vary_shape;
};

Image render_helix(const HelixCase& c, std::size_t* tubelet_count) {
  dti::SyntheticTracks s;
  dti::add_helix(s, {.radius = 10.0, .pitch = 9.0, .turns = 1.5, .points_per_turn = 32, .twist_turns = 1.0,
                     .vary_shape = c.vary_shape});
  const auto tubelets = dti::build_tubelets(s.tracks, s.tensors,
                                            {.radius_scale = 2.5, .normalisation = dti::RadiusNormalisation::per_track,
                                             .coloring = c.coloring});
  *tubelet_count = tubelets.size();
  const dti::TubeletArrays a = dti::to_arrays(tubelets);
  render::GpuTubelets gpu;
  gpu.upload({.origin = a.origin, .center_length = a.center_length, .orientation = a.orientation, .radii = a.radii,
              .plane_left = a.plane_left, .plane_right = a.plane_right, .rho_right = a.rho_right, .colors = a.colors});
  Camera cam;
  cam.set_view(StandardView::iso);
  Bounds b;
  for (const auto& p : s.tracks.points) b.add(glm::dvec3(p.x(), p.y(), p.z()));
  cam.fit(b);
  render::Renderer renderer;
  render::Framebuffer fb(480, 360);
  renderer.draw(renderer.begin(fb, cam, pack_rgba(255, 255, 255)), gpu, render::TubeletStyle{});
  return fb.read();
}

}  // namespace

class TubeletGolden : public ::testing::TestWithParam<std::tuple<HelixCase, render::Backend>> {};

TEST_P(TubeletGolden, HelixMatchesReference) {
  const auto [c, backend] = GetParam();
  auto ctx = render::create_headless_context(backend);
  std::size_t n = 0;
  const Image img = render_helix(c, &n);
  EXPECT_EQ(n, 48u);
  if (!(test::updating_goldens() && backend != render::Backend::egl)) {
    const auto outcome = test::compare_with_golden(img, c.name);
    EXPECT_TRUE(outcome.matched) << c.name << " on " << render::to_string(backend) << ": " << outcome.message;
  }
  // What the picture must show whatever the reference says.
  EXPECT_GT(test::foreground(img), 15000u);  // a tube 2-5 px thick would be far less
  // No cracks at the joints: no light pixel (the background, or the far side seen through a gap)
  // with tube within 3 px in at least 6 of the 8 directions. A crack line has tube in all but
  // the two directions along it; a pixel beside the silhouette's staircase or the kink of a
  // joint has it in at most 5. Lit tubes stay coloured (blue < 100 in these colours).
  std::size_t cracks = 0;
  const auto light = [&](int x, int y) {
    const auto* p = img.pixel(std::clamp(x, 0, img.width - 1), std::clamp(y, 0, img.height - 1));
    return std::min({p[0], p[1], p[2]}) > 180;
  };
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      if (!light(x, y)) continue;
      int sides = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0) continue;
          bool tube = false;
          for (int k = 1; k <= 3 && !tube; ++k) tube = !light(x + k * dx, y + k * dy);
          sides += tube;
        }
      cracks += sides >= 6;
    }
  // 14 (direction) and 10 (Westin) such pixels in the references, in notches of the silhouette;
  // the hairline cracks of docs/tubelets.md "Step rule" gave 273 and 169 (step cap 8, 24 steps).
  EXPECT_LE(cracks, 40u) << c.name << " on " << render::to_string(backend);
  if (c.coloring == dti::TubeletColoring::direction) {
    // The tangent sweeps the xy plane: x-running parts red, y-running parts green; z (blue) is
    // only the small rise.
    EXPECT_GT(test::count(img, [](int r, int g, int b) { return r > g + 60 && r > b + 60; }), 2000u);
    EXPECT_GT(test::count(img, [](int r, int g, int b) { return g > r + 60 && g > b + 60; }), 2000u);
    EXPECT_LT(test::count(img, [](int r, int g, int b) { return b > r + 60 && b > g + 60; }), 200u);
  } else {
    EXPECT_GT(test::count(img, [](int r, int g, int b) { return g > r + 60 && g > b + 60; }), 1000u);  // linear (thin)
    EXPECT_GT(test::count(img, [](int r, int g, int b) { return r > 150 && g > 150 && b < 60; }), 1000u);  // planar
    EXPECT_GT(test::count(img, [](int r, int g, int b) { return r > g + 60 && r > b + 60; }), 1000u);  // spherical
  }
}

static const HelixCase kHelices[] = {
    {"dti_helix_tubelets_direction", dti::TubeletColoring::direction, false},
    {"dti_helix_tubelets_westin", dti::TubeletColoring::westin, true},
};

INSTANTIATE_TEST_SUITE_P(Helix, TubeletGolden,
                         ::testing::Combine(::testing::ValuesIn(kHelices),
                                            ::testing::Values(render::Backend::egl, render::Backend::osmesa)),
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param).name) + "_" +
                                  render::to_string(std::get<1>(info.param));
                         });
