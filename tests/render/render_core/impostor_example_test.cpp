// The worked example of docs/rendering.md ("How to add an impostor") keeps working as the shared
// snippets change: its GLSL blocks, taken from the doc, compile over common/impostor.glsl and draw
// an ellipsoid whose silhouette is the analytic ellipse, and with equal radii the sphere pass's
// pixels under a perspective view.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <unistd.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "tessera/render/context.hpp"
#include "tessera/render/gl.hpp"
#include "tessera/render/renderer.hpp"
#include "tessera/render/shader.hpp"
#include "test_paths.hpp"
#include "test_views.hpp"

using namespace tessera;
using namespace tessera::render;
namespace fs = std::filesystem;

namespace {

// shaders/ plus every ```glsl block of docs/rendering.md, each written to the path its first line
// names ("// shaders/mol/ellipsoid.vert.glsl"), used through TESSERA_SHADER_DIR.
class DocShaders {
 public:
  // One folder per process: ctest runs each test case as its own process, in parallel.
  DocShaders() : dir_(test::out_dir("shaders_doc_example") / std::to_string(::getpid())) {
    fs::remove_all(dir_);
    fs::copy(TESSERA_SHADER_SOURCE_DIR, dir_, fs::copy_options::recursive);
    std::ifstream in(test::source_dir("docs/rendering.md"));
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string doc = ss.str();
    static const std::regex block(R"(```glsl\n// shaders/(\S+)\n([\s\S]*?)```)");
    for (auto it = std::sregex_iterator(doc.begin(), doc.end(), block); it != std::sregex_iterator(); ++it, ++count_)
      std::ofstream(dir_ / (*it)[1].str()) << (*it)[2].str();
    setenv("TESSERA_SHADER_DIR", dir_.c_str(), 1);
  }
  ~DocShaders() {
    unsetenv("TESSERA_SHADER_DIR");
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  int count() const { return count_; }

 private:
  fs::path dir_;
  int count_ = 0;
};

// The GPU side of the example: centres, semi-axes and colours per instance, one box per ellipsoid.
struct Ellipsoids {
  VertexArray vao;
  Buffer centers, radii, colors;
  Ellipsoids(std::span<const glm::vec3> c, std::span<const glm::vec3> r, std::span<const Rgba> rgba) {
    vao.attribute(centers, {.location = 0, .components = 3, .per_instance = true});
    vao.attribute(radii, {.location = 1, .components = 3, .per_instance = true});
    vao.attribute(colors, {.location = 2, .components = 4, .type = AttributeType::unorm8, .per_instance = true});
    centers.assign(c);
    radii.assign(r);
    colors.assign(rgba);
  }
  void draw(const Program& p, const FrameView& f) const {
    const SphereStyle style;
    p.use();
    p.set("u_model_view", glm::mat4(f.view));
    p.set("u_proj", glm::mat4(f.proj));
    p.set("u_orthographic", int(f.orthographic));
    p.set("u_material", glm::vec3(style.ambient, style.specular, style.shininess));
    vao.draw_instanced(Primitive::triangle_strip, 14, 1);
  }
};

}  // namespace

class ImpostorExample : public ::testing::TestWithParam<Backend> {};

TEST_P(ImpostorExample, EllipsoidSilhouetteIsTheAnalyticEllipse) {
  auto ctx = create_headless_context(GetParam());
  DocShaders shaders;
  ASSERT_EQ(shaders.count(), 2) << "docs/rendering.md lost the example's .vert/.frag blocks";
  Program program("mol/ellipsoid");
  const glm::vec3 c(0.2f, -0.1f, 0.0f), r(1.2f, 0.6f, 0.8f);
  const Rgba white = pack_rgba(255, 255, 255);
  Ellipsoids e(std::span(&c, 1), std::span(&r, 1), std::span(&white, 1));
  const int w = 101, h = 101;
  Image img = test::render_top_view(w, h, [&](const Renderer&, const FrameView& f) { e.draw(program, f); });
  int wrong = 0, inside = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const glm::dvec2 p = test::top_view_pixel(x, y, w, h);
      const double k = std::hypot((p.x - c.x) / r.x, (p.y - c.y) / r.y);  // < 1 inside the ellipse
      if (std::abs(k - 1.0) < 0.03) continue;  // on the edge: either is right
      inside += k < 1.0;
      wrong += (img.pixel(x, y)[0] > 0) != (k < 1.0);
    }
  EXPECT_GT(inside, 1300);  // pi * 1.2 * 0.6 of 4 x 4 over 101^2 pixels: 1,442 less the edge
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// With equal semi-axes the ellipsoid is a sphere: under an oblique perspective view the example
// must draw what the sphere pass draws, rotation of the ray into the batch frame included.
TEST_P(ImpostorExample, EqualRadiiDrawTheSpherePassPixels) {
  auto ctx = create_headless_context(GetParam());
  DocShaders shaders;
  Program program("mol/ellipsoid");
  Renderer renderer;
  const Camera cam = test::iso_view();
  const glm::vec3 c(0.3f, -0.2f, 0.4f), r(1.0f);
  const glm::vec4 sphere(c, 1.0f);
  const Rgba white = pack_rgba(255, 255, 255);
  Ellipsoids e(std::span(&c, 1), std::span(&r, 1), std::span(&white, 1));
  GpuSpheres s;
  s.upload({.center_radius = std::span(&sphere, 1), .colors = std::span(&white, 1)});
  Framebuffer fb(96, 96);
  renderer.draw(renderer.begin(fb, cam, pack_rgba(0, 0, 0, 255)), s, {});
  const Image expected = fb.read();
  e.draw(program, renderer.begin(fb, cam, pack_rgba(0, 0, 0, 255)));
  const Image actual = fb.read();
  int covered = 0, differing = 0;
  for (std::size_t i = 0; i < actual.rgba.size(); i += 4) {
    covered += expected.rgba[i] > 0;
    differing += std::abs(int(expected.rgba[i]) - int(actual.rgba[i])) > 2;
  }
  EXPECT_GT(covered, 400);
  EXPECT_LE(differing, 5) << "of " << covered << " sphere pixels";
}

INSTANTIATE_TEST_SUITE_P(Headless, ImpostorExample, ::testing::Values(Backend::egl, Backend::osmesa),
                         [](const auto& info) { return std::string(to_string(info.param)); });
