// The tubelet pass (shaders/dti/tubelet.*, docs/tubelets.md) against exact shapes: a straight
// tubelet with a circular section is the cylinder impostor (coverage, depth and shading, under
// the orthographic top view and an oblique perspective view), an elliptical one is 2 r1 wide seen
// along z and 2 r2 seen along y, and with rho_right = 90 deg its width turns from 2 r1 to 2 r2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tessera/render/context.hpp"
#include "tessera/render/gl.hpp"
#include "tessera/render/renderer.hpp"
#include "test_views.hpp"

using namespace tessera;
using namespace tessera::render;

namespace {

constexpr float kPi = 3.14159265f;

// One tubelet of the batch layout, straight along its local x.
struct OneTubelet {
  glm::vec4 center_length{0, 0, 0, 2.4f};
  glm::vec4 orientation{0, 0, 0, 1};
  glm::vec4 radii{0.5f};
  glm::vec4 plane_left{-1, 0, 0, 0}, plane_right{1, 0, 0, 0};
  float rho = 0;
  Rgba colors[2] = {pack_rgba(255, 255, 255), pack_rgba(255, 255, 255)};
  TubeletBatch batch() const {
    return {.center_length = std::span(&center_length, 1), .orientation = std::span(&orientation, 1),
            .radii = std::span(&radii, 1), .plane_left = std::span(&plane_left, 1),
            .plane_right = std::span(&plane_right, 1), .rho_right = std::span(&rho, 1), .colors = colors};
  }
};

// Covered pixels in column x (top view, 256 x 256: 64 px per unit).
int column_width(const Image& img, int x) {
  int n = 0;
  for (int y = 0; y < img.height; ++y) n += img.pixel(x, y)[0] > 0;
  return n;
}

int row_width(const Image& img, int y) {
  int n = 0;
  for (int x = 0; x < img.width; ++x) n += img.pixel(x, y)[0] > 0;
  return n;
}

struct Frame {
  Image color;
  std::vector<float> depth;
};

template <class Draw>
Frame render_frame(const Camera& cam, int w, int h, Draw draw) {
  Renderer renderer;
  Framebuffer fb(w, h);
  draw(renderer, renderer.begin(fb, cam, pack_rgba(0, 0, 0, 255)));
  return {fb.read(), fb.read_depth()};
}

}  // namespace

class TubeletImpostor : public ::testing::TestWithParam<Backend> {};

// Circular section, radius 0.5, from x = -1.2 to 1.2: the cylinder pass's pixels, depths and colours.
TEST_P(TubeletImpostor, CircularTubeletIsTheCylinderImpostor) {
  auto ctx = create_headless_context(GetParam());
  const OneTubelet one;
  GpuTubelets tubelets;
  tubelets.upload(one.batch());
  const glm::vec4 start(-1.2f, 0, 0, 0.5f);
  const glm::vec3 end(1.2f, 0, 0);
  GpuCylinders cylinders;
  cylinders.upload({.start_radius = std::span(&start, 1), .end = std::span(&end, 1), .colors = one.colors});
  for (const auto& [cam, min_covered] : {std::pair(test::top_view(), 9000), std::pair(test::iso_view(), 1500)}) {
    const Frame tube = render_frame(cam, 256, 256, [&](const Renderer& r, const FrameView& f) { r.draw(f, tubelets, TubeletStyle{}); });
    const Frame cyl = render_frame(cam, 256, 256, [&](const Renderer& r, const FrameView& f) {
      r.draw(f, cylinders, SphereStyle{.ambient = 0.25f, .specular = 0.35f, .shininess = 40.0f});
    });
    int covered = 0, coverage_differs = 0, color_differs = 0;
    float worst_depth = 0;
    for (std::size_t i = 0; i < cyl.depth.size(); ++i) {
      const bool a = tube.color.rgba[4 * i] > 0, b = cyl.color.rgba[4 * i] > 0;
      covered += b;
      coverage_differs += a != b;
      if (a && b) {
        worst_depth = std::max(worst_depth, std::abs(tube.depth[i] - cyl.depth[i]));
        for (int c = 0; c < 3; ++c) color_differs += std::abs(int(tube.color.rgba[4 * i + c]) - int(cyl.color.rgba[4 * i + c])) > 3;
      }
    }
    EXPECT_GT(covered, min_covered);
    EXPECT_LE(coverage_differs, covered / 200) << "of " << covered;  // silhouette pixels only
    EXPECT_LT(worst_depth, 2e-4f);
    EXPECT_LE(color_differs, covered / 100);
  }
  // The analytic silhouette under the top view: 2 r = 1 unit = 64 px across, 2.4 units long.
  const Frame top = render_frame(test::top_view(), 256, 256, [&](const Renderer& r, const FrameView& f) { r.draw(f, tubelets, TubeletStyle{}); });
  EXPECT_NEAR(column_width(top.color, 128), 64, 1);
  EXPECT_NEAR(row_width(top.color, 128), 2.4 * 64, 1);
  // Window depth at the top of the tube (orthographic: linear in view z, camera at distance 10).
  const float centre_depth = top.depth[128 * 256 + 128];
  const float edge_depth = top.depth[(128 - 28) * 256 + 128];  // y = 0.4375 above the axis: z = 0.242
  EXPECT_LT(centre_depth, edge_depth);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// r1 = 0.6 along local y, r2 = 0.3 along local z: seen along z (top view) 2 r1 wide; turned by
// 90 deg about x (local y to world z), 2 r2 wide.
TEST_P(TubeletImpostor, EllipticalWidthsAreTwiceTheSemiAxes) {
  auto ctx = create_headless_context(GetParam());
  OneTubelet one;
  one.radii = {0.6f, 0.3f, 0.6f, 0.3f};
  GpuTubelets tubelets;
  tubelets.upload(one.batch());
  const Frame along_z = render_frame(test::top_view(), 256, 256, [&](const Renderer& r, const FrameView& f) { r.draw(f, tubelets, {}); });
  EXPECT_NEAR(column_width(along_z.color, 128), 2 * 0.6 * 64, 1.5);
  const float s = std::sin(kPi / 4), c = std::cos(kPi / 4);
  one.orientation = {s, 0, 0, c};  // 90 deg about x
  tubelets.upload(one.batch());
  const Frame along_y = render_frame(test::top_view(), 256, 256, [&](const Renderer& r, const FrameView& f) { r.draw(f, tubelets, {}); });
  EXPECT_NEAR(column_width(along_y.color, 128), 2 * 0.3 * 64, 1.5);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// rho_right = 90 deg: the left ellipse shows r1 across, the right one r2 (its r1 turned to z);
// linear interpolation of the turn gives widths in between along the tube.
TEST_P(TubeletImpostor, RhoTurnsTheSectionAlongTheTube) {
  auto ctx = create_headless_context(GetParam());
  OneTubelet one;
  one.radii = {0.6f, 0.3f, 0.6f, 0.3f};
  one.rho = kPi / 2;
  GpuTubelets tubelets;
  tubelets.upload(one.batch());
  const Frame top = render_frame(test::top_view(), 256, 256, [&](const Renderer& r, const FrameView& f) { r.draw(f, tubelets, {}); });
  const int left = column_width(top.color, 128 - 75), mid = column_width(top.color, 128), right = column_width(top.color, 128 + 75);
  // x = -/+ 1.17 of +-1.2: s = 0.012 / 0.988, turn 1 / 89 deg.
  EXPECT_NEAR(left, 2 * 0.6 * 64, 2);
  EXPECT_NEAR(right, 2 * 0.3 * 64, 2);
  // Halfway, turned by 45 deg: the extent along y of the ellipse is 2 sqrt((r1^2 + r2^2) / 2).
  EXPECT_NEAR(mid, 2 * std::sqrt((0.36 + 0.09) / 2) * 64, 2);
}

// shaders/common/lighting.glsl for a white surface seen along -z (orthographic: v = +z).
int expected_shade(glm::dvec3 n) {
  const TubeletStyle style;
  const glm::dvec3 l = glm::normalize(glm::dvec3(0.25, 0.35, 1.0)), v(0, 0, 1);
  n = glm::normalize(n);
  const double diffuse = std::max(glm::dot(n, l), 0.0);
  const double spec = std::pow(std::max(glm::dot(n, glm::normalize(l + v)), 0.0), style.shininess) * style.specular;
  return int(std::lround(std::min(255.0 * (style.ambient + (1.0 - style.ambient) * diffuse + spec), 255.0)));
}

// The normal of eq. 3.11, against the gradients of the implicit surfaces: an elliptic cylinder
// (r1 = 0.6, r2 = 0.3: n ~ (0, y / r1^2, z / r2^2), where r_phi matters) and a circular cone
// (r from 0.3 to 0.7 over the length 2.4: n ~ (-dr/dx, y / r, z / r), where r_x matters).
TEST_P(TubeletImpostor, NormalsAreTheImplicitSurfaceGradients) {
  auto ctx = create_headless_context(GetParam());
  for (const glm::vec4 radii : {glm::vec4(0.6f, 0.3f, 0.6f, 0.3f), glm::vec4(0.3f, 0.3f, 0.7f, 0.7f)}) {
    OneTubelet one;
    one.radii = radii;
    GpuTubelets tubelets;
    tubelets.upload(one.batch());
    const Frame top = render_frame(test::top_view(), 256, 256, [&](const Renderer& r, const FrameView& f) { r.draw(f, tubelets, {}); });
    int checked = 0, wrong = 0;
    for (int py = 0; py < 256; py += 3)
      for (int px = 20; px < 236; px += 7) {
        const glm::dvec2 p = test::top_view_pixel(px, py, 256, 256);
        if (std::abs(p.x) > 1.1) continue;
        const double s = (p.x + 1.2) / 2.4;
        const double a = radii.x + s * (radii.z - radii.x), b = radii.y + s * (radii.w - radii.y);
        if (std::abs(p.y) > 0.85 * a) continue;  // near the silhouette the pixel footprint spans many normals
        const double z = b * std::sqrt(1.0 - p.y * p.y / (a * a));
        const double slope = (radii.z - radii.x) / 2.4;  // circular cone only (a == b there)
        const glm::dvec3 n = radii.x == radii.y ? glm::dvec3(-slope, p.y / a, z / a) : glm::dvec3(0, p.y / (a * a), z / (b * b));
        const int got = top.color.pixel(px, py)[0];
        ++checked;
        wrong += std::abs(got - expected_shade(n)) > 3;
      }
    EXPECT_GT(checked, 300);
    EXPECT_EQ(wrong, 0) << "of " << checked << " pixels, radii " << radii.x << " " << radii.y << " " << radii.z << " " << radii.w;
  }
}

// A sloped cutting plane removes what lies beyond it: E_r tilted by 30 deg about z.
TEST_P(TubeletImpostor, SlopedPlaneCutsTheTube) {
  auto ctx = create_headless_context(GetParam());
  OneTubelet one;
  const float a = kPi / 6;
  one.plane_right = {std::cos(a), std::sin(a), 0, 0.5f * std::tan(a)};
  GpuTubelets tubelets;
  tubelets.upload(one.batch());
  const Frame top = render_frame(test::top_view(), 256, 256, [&](const Renderer& r, const FrameView& f) { r.draw(f, tubelets, {}); });
  // The cut runs through (1.2, 0) with slope -cot(30 deg) in the xy plane: at y = +-0.398 it is at
  // x = 1.2 -/+ 0.398 tan(30 deg).
  const auto last_x = [&](int row) {
    int last = -1;
    for (int x = 0; x < 256; ++x)
      if (top.color.pixel(x, row)[0] > 0) last = x;
    return last;
  };
  EXPECT_NEAR(last_x(128 - 26), (2.0 + 1.2 - 0.3984375 * std::tan(a)) * 64, 1.5);  // row centre y = 0.3984
  EXPECT_NEAR(last_x(128 + 25), (2.0 + 1.2 + 0.3984375 * std::tan(a)) * 64, 1.5);
}

INSTANTIATE_TEST_SUITE_P(Headless, TubeletImpostor, ::testing::Values(Backend::egl, Backend::osmesa),
                         [](const auto& info) { return std::string(to_string(info.param)); });
