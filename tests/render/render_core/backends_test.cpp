// The renderer on each headless backend: contexts start, every shader compiles, impostors are
// exact at the silhouette and write correct depth against meshes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "tessera/core/status.hpp"
#include "tessera/render/context.hpp"
#include "tessera/render/gl.hpp"
#include "tessera/render/renderer.hpp"
#include "tessera/render/shader.hpp"
#include "test_views.hpp"

using namespace tessera;
using namespace tessera::render;

class Backends : public ::testing::TestWithParam<Backend> {};

TEST_P(Backends, ContextStartsWithGl33Core) {
  auto ctx = create_headless_context(GetParam());
  EXPECT_NE(ctx->description().find("OpenGL"), std::string::npos) << ctx->description();
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  EXPECT_GE(major * 10 + minor, 33);
}

TEST_P(Backends, EveryShaderFileCompiles) {
  auto ctx = create_headless_context(GetParam());
  int stages = 0;
  for (const auto& f : shader_files()) {
    if (f.starts_with("common/")) continue;  // include-only: compiled alone in shader_snippets_test.cpp
    unsigned s = 0;
    EXPECT_NO_THROW(s = compile_shader_file(f)) << f;
    glDeleteShader(s);
    ++stages;
  }
  EXPECT_GE(stages, 7);
}

// An orthographic camera looking down -z at a sphere of radius 1 filling a known part of the view:
// the covered pixels must be exactly those whose centre lies inside the circle.
TEST_P(Backends, SphereImpostorSilhouetteIsExact) {
  auto ctx = create_headless_context(GetParam());
  const int w = 101, h = 101;
  glm::vec4 sphere(0.3f, -0.2f, 0.0f, 1.0f);
  Rgba white = pack_rgba(255, 255, 255);
  GpuSpheres gpu;
  gpu.upload({.center_radius = std::span(&sphere, 1), .colors = std::span(&white, 1)});
  Image img = test::render_top_view(w, h, [&](const Renderer& r, const FrameView& f) { r.draw(f, gpu, {}); });
  int wrong = 0, inside = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const glm::dvec2 centre = test::top_view_pixel(x, y, w, h);
      const double px = centre.x, py = centre.y;
      double d = std::hypot(px - sphere.x, py - sphere.y);
      bool covered = img.pixel(x, y)[0] > 0 || img.pixel(x, y)[1] > 0;
      if (std::abs(d - 1.0) < 0.03) continue;  // pixel centre within 3% of the edge: either is right
      inside += d < 1.0;
      wrong += covered != (d < 1.0);
    }
  EXPECT_GT(inside, 1800);  // pi * 25^2 pixels
  EXPECT_EQ(wrong, 0);
}

// The same for a cylinder impostor lying across the view (its caps come from atom spheres, so
// the body ends flat): covered are exactly the pixels over the axis-parallel band between the ends.
TEST_P(Backends, CylinderImpostorSilhouetteIsExact) {
  auto ctx = create_headless_context(GetParam());
  const int w = 101, h = 101;
  const double x0 = -1.2, x1 = 1.0, cy = 0.1, r = 0.5;
  glm::vec4 start(float(x0), float(cy), 0.0f, float(r));
  glm::vec3 end(float(x1), float(cy), 0.0f);
  Rgba colors[2] = {pack_rgba(255, 255, 255), pack_rgba(255, 255, 255)};
  GpuCylinders gpu;
  gpu.upload({.start_radius = std::span(&start, 1), .end = std::span(&end, 1), .colors = colors});
  Image img = test::render_top_view(w, h, [&](const Renderer& r, const FrameView& f) { r.draw(f, gpu, {}); });
  // Each pixel's ray runs along -z through its centre, so it meets the body where the normal is
  // (0, dy / r, sqrt(1 - (dy / r)^2)): the headlight Blinn-Phong of shaders/common/lighting.glsl
  // of that normal, in double precision, is what the pixel must show.
  const SphereStyle style;
  const glm::dvec3 l = glm::normalize(glm::dvec3(0.25, 0.35, 1.0)), hv = glm::normalize(l + glm::dvec3(0, 0, 1));
  auto expected = [&](double dy) {
    glm::dvec3 n(0.0, dy / r, std::sqrt(std::max(0.0, 1.0 - dy * dy / (r * r))));
    double diffuse = std::max(glm::dot(n, l), 0.0);
    double spec = std::pow(std::max(glm::dot(n, hv), 0.0), double(style.shininess)) * style.specular;
    return std::min(1.0, style.ambient + (1.0 - style.ambient) * diffuse + spec) * 255.0;
  };
  int wrong = 0, inside = 0, off_shade = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const glm::dvec2 centre = test::top_view_pixel(x, y, w, h);
      const double px = centre.x, py = centre.y;
      double across = std::abs(py - cy) - r, along = std::max(x0 - px, px - x1);  // < 0 inside
      const auto* p = img.pixel(x, y);
      bool covered = p[0] > 0 || p[1] > 0;
      if (std::abs(across) < 0.03 || std::abs(along) < 0.03) continue;  // on an edge: either is right
      bool in = across < 0 && along < 0;
      inside += in;
      wrong += covered != in;
      if (in) off_shade += std::abs(p[0] - expected(py - cy)) > 3.0;
    }
  EXPECT_GT(inside, 1200);  // 2.2 x 1.0 of 4 x 4 over 101^2 pixels: 1,400 less the edge pixels
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(off_shade, 0) << "the lit colour does not follow the analytic normal: rays or normals are wrong";
}

// A sphere centred on a plane at z = 0: the upper half shows through, so the sphere covers the
// plane exactly where |p - c| < r and the plane shows elsewhere.
TEST_P(Backends, SphereHalfSunkIntoPlaneIntersectsByDepth) {
  auto ctx = create_headless_context(GetParam());
  Renderer renderer;
  Framebuffer fb(64, 64);
  const Camera cam = test::iso_view();
  std::vector<glm::vec3> pos = {{-3, 0, -3}, {3, 0, -3}, {3, 0, 3}, {-3, 0, 3}};
  std::vector<std::uint32_t> tri = {0, 1, 2, 0, 2, 3};
  GpuMesh plane;
  plane.upload({.positions = pos, .triangles = tri});
  glm::vec4 sphere(0, 0, 0, 1);
  Rgba red = pack_rgba(255, 0, 0);
  GpuSpheres s;
  s.upload({.center_radius = std::span(&sphere, 1), .colors = std::span(&red, 1)});
  auto frame = renderer.begin(fb, cam, pack_rgba(0, 0, 0, 255));
  renderer.draw(frame, plane, {.color = pack_rgba(0, 0, 255)});
  renderer.draw(frame, s, {});
  Image img = fb.read();
  // Centre pixel: the sphere's top (in front of the plane). Count red pixels: about half a disk
  // in projection is hidden behind nothing, the lower half is below the plane and hidden.
  const auto* c = img.pixel(32, 32);
  EXPECT_GT(c[0], 100);
  EXPECT_LT(c[2], 60);
  int red_px = 0, blue_px = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const auto* p = img.pixel(x, y);
      red_px += p[0] > p[2] + 30;
      blue_px += p[2] > p[0] + 30;
    }
  EXPECT_GT(red_px, 50);
  EXPECT_GT(blue_px, 400);
  // Draw order must not matter: depth decides.
  frame = renderer.begin(fb, cam, pack_rgba(0, 0, 0, 255));
  renderer.draw(frame, s, {});
  renderer.draw(frame, plane, {.color = pack_rgba(0, 0, 255)});
  Image img2 = fb.read();
  int diff = 0;
  for (std::size_t i = 0; i < img.rgba.size(); ++i) diff += std::abs(int(img.rgba[i]) - int(img2.rgba[i])) > 2;
  EXPECT_LT(diff, 40) << "impostor depth disagrees with the mesh depth";
}

TEST(Shaders, BrokenShaderGivesLocatedOneLineError) {
  auto ctx = create_headless_context(Backend::egl);
  auto dir = std::filesystem::temp_directory_path() / "tessera_broken_shaders";
  std::filesystem::remove_all(dir);
  std::filesystem::copy(TESSERA_SHADER_SOURCE_DIR, dir, std::filesystem::copy_options::recursive);
  {
    std::ofstream f(dir / "mol" / "sphere.frag.glsl", std::ios::app);
    f << "\nthis is not glsl;\n";
  }
  setenv("TESSERA_SHADER_DIR", dir.c_str(), 1);
  try {
    Renderer r;
    FAIL() << "broken shader compiled";
  } catch (const Error& e) {
    std::string m = e.what();
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    EXPECT_EQ(m.rfind("shaders/mol/sphere.frag.glsl:", 0), 0u) << m;
  }
  unsetenv("TESSERA_SHADER_DIR");
}

INSTANTIATE_TEST_SUITE_P(Headless, Backends, ::testing::Values(Backend::egl, Backend::osmesa),
                         [](const auto& info) { return std::string(to_string(info.param)); });
