// The SES concave-triangle pass (shaders/mol/spherical_triangle.*) against a double-precision
// reference: per pixel the CPU takes the far intersection of the ray with the probe sphere, keeps
// it if it lies on the inner side of the three planes through the probe centre and each pair of
// vertices and outside every cutting probe, and compares coverage, depth and the blend of the
// vertex colours with the GPU's frame. The triangle faces the eye (a bowl seen from its probe's
// side, as on a molecule), in a batch far from the origin.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ray_reference.hpp"
#include "tessera/render/context.hpp"
#include "tessera/render/gl.hpp"

using namespace tessera;
using namespace tessera::render;
using glm::dvec3;

namespace {

const dvec3 kOrigin(-80.0, 35.0, 140.0);
const Rgba kVertexColors[3] = {pack_rgba(240, 30, 30), pack_rgba(30, 220, 40), pack_rgba(30, 50, 240)};

struct Patch {
  dvec3 probe;
  double radius = 1.4;
  dvec3 vertex[3];                 // on the probe sphere, batch coordinates
  std::vector<glm::vec4> cutting;  // the shared records: centre, radius
  glm::uvec2 cutting_range{0, 0};  // this triangle's: first, count
};

// A probe in contact with three atoms below it as seen from the iso view: the vertices lie on
// the far side of the probe from the eye, spread `spread` radians from the line of sight.
Patch make_patch(double spread) {
  Patch p;
  p.probe = dvec3(0.2, -0.1, 0.3);
  const dvec3 away = -glm::normalize(dvec3(1.0, 1.0, 1.0));  // iso: the eye looks along this
  const dvec3 e1 = glm::normalize(glm::cross(away, dvec3(0, 0, 1))), e2 = glm::cross(away, e1);
  const double phase[3] = {0.3, 2.5, 4.4};  // not equilateral
  for (int k = 0; k < 3; ++k)
    p.vertex[k] = p.probe + p.radius * glm::normalize(std::cos(spread) * away +
                                                      std::sin(spread) * (std::cos(phase[k]) * e1 + std::sin(phase[k]) * e2));
  return p;
}

struct Reference {
  bool covered = false;
  double t = 0;
  glm::dvec3 weights{};  // normalised barycentric weights of the hit's direction
};

Reference intersect(const Patch& p, const test::PixelRay& ray) {
  Reference ref;
  auto span = test::ray_sphere(ray, p.probe, p.radius);
  if (!span) return ref;
  const dvec3 hit = ray.origin + span->second * ray.dir, dir = hit - p.probe;
  dvec3 a[3];
  for (int k = 0; k < 3; ++k) a[k] = p.vertex[k] - p.probe;
  // Inside: for each great-circle plane, on the side of the third vertex.
  for (int k = 0; k < 3; ++k) {
    const dvec3 n = glm::cross(a[(k + 1) % 3], a[(k + 2) % 3]);
    if (glm::dot(n, dir) * glm::dot(n, a[k]) < 0.0) return ref;
  }
  for (unsigned i = p.cutting_range.x; i < p.cutting_range.x + p.cutting_range.y; ++i)
    if (const glm::vec4& c = p.cutting[i]; glm::length(hit - dvec3(c)) < c.w) return ref;
  const dvec3 w = glm::inverse(glm::dmat3(a[0], a[1], a[2])) * dir;
  ref = {true, span->second, w / (w.x + w.y + w.z)};
  return ref;
}

struct Outcome {
  test::Comparison cmp;
  int colour_checked = 0, colour_wrong = 0;
  std::vector<float> depth;
  Image image;
  FrameView frame;
};

Outcome render_and_compare(const Patch& p, bool orthographic) {
  const glm::vec4 probe(glm::vec3(p.probe), float(p.radius));
  const glm::vec3 vertices[3] = {glm::vec3(p.vertex[0]), glm::vec3(p.vertex[1]), glm::vec3(p.vertex[2])};
  GpuSphericalTriangles gpu;
  gpu.upload({.origin = kOrigin, .probe = std::span(&probe, 1), .vertices = vertices, .colors = kVertexColors,
              .cutting_range = std::span(&p.cutting_range, 1), .cutting_probes = p.cutting});
  Camera cam;
  cam.set_view(StandardView::iso);
  cam.projection = orthographic ? Projection::orthographic : Projection::perspective;
  Bounds b;
  b.add(kOrigin + p.probe - dvec3(p.radius / std::sqrt(3.0)));
  b.add(kOrigin + p.probe + dvec3(p.radius / std::sqrt(3.0)));
  cam.fit(b);
  Renderer renderer;
  Framebuffer fb(160, 160);
  Outcome out;
  out.frame = renderer.begin(fb, cam, pack_rgba(0, 0, 0, 255));
  const FrameView& f = out.frame;
  renderer.draw(f, gpu, {.ambient = 1.0f, .specular = 0.0f});  // unlit: the blend shows as it is
  out.depth = fb.read_depth();
  out.image = fb.read();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  std::vector<Reference> refs(std::size_t(f.size.x) * f.size.y);
  out.cmp = test::compare_with_reference(f, out.depth, [&](int x, int y) {
    const test::PixelRay ray = test::pixel_ray(f, kOrigin, x, y);
    const Reference& r = refs[std::size_t(y) * f.size.x + x] = intersect(p, ray);
    if (!r.covered) return test::ReferencePixel{};
    const dvec3 hit = ray.origin + r.t * ray.dir;
    return test::ReferencePixel{true, test::view_z(f, kOrigin, hit), hit};
  }, 0.2 * p.radius);
  for (int y = 0; y < f.size.y; ++y)
    for (int x = 0; x < f.size.x; ++x) {
      const Reference& r = refs[std::size_t(y) * f.size.x + x];
      if (!r.covered || out.depth[std::size_t(y) * f.size.x + x] >= 1.0f) continue;
      const auto* px = out.image.pixel(x, y);
      ++out.colour_checked;
      for (int c = 0; c < 3; ++c) {
        double want = 0;
        for (int k = 0; k < 3; ++k)
          want += r.weights[k] * (c == 0 ? red(kVertexColors[k]) : c == 1 ? green(kVertexColors[k]) : blue(kVertexColors[k]));
        out.colour_wrong += std::abs(px[c] - want) > 3.0;
      }
    }
  return out;
}

constexpr double kDepthTolerance = 2e-5;  // of the probe radius: one sphere root in float

void expect_matches(const Outcome& o, double radius, int min_covered) {
  const test::Comparison& c = o.cmp;
  EXPECT_GT(c.covered, min_covered);
  EXPECT_EQ(c.wrong_interior, 0) << "of " << c.covered << " covered pixels";
  EXPECT_LE(c.wrong_silhouette, std::max(4, c.silhouette / 50)) << "of " << c.silhouette << " silhouette pixels";
  EXPECT_GT(c.compared_depths, min_covered / 2);
  EXPECT_LT(c.max_depth_error, kDepthTolerance * radius) << "view-space depth error, world units";
  EXPECT_GT(o.colour_checked, min_covered / 2);
  EXPECT_EQ(o.colour_wrong, 0) << "colour off the normalised barycentric blend of the vertex colours";
}

}  // namespace

class SphericalTriangleImpostor : public ::testing::TestWithParam<bool> {
 protected:
  void SetUp() override { ctx_ = create_headless_context(Backend::egl); }
  std::unique_ptr<GlContext> ctx_;
};

TEST_P(SphericalTriangleImpostor, FarHitInsideTheGreatCirclePlanesMatchesCpuReference) {
  const Patch p = make_patch(0.7);
  const Outcome o = render_and_compare(p, GetParam());
  expect_matches(o, p.radius, 2500);
  // At each corner the patch shows its vertex's colour: the covered pixel nearest the vertex's
  // projection lies within 3 pixels of it and is within 16 levels of the colour.
  const FrameView& f = o.frame;
  for (int k = 0; k < 3; ++k) {
    const glm::dvec4 clip = f.proj * f.view * glm::dvec4(kOrigin + p.vertex[k], 1.0);
    const glm::dvec2 px((clip.x / clip.w * 0.5 + 0.5) * f.size.x, (0.5 - clip.y / clip.w * 0.5) * f.size.y);
    double best = 1e30;
    const std::uint8_t* colour = nullptr;
    for (int y = 0; y < f.size.y; ++y)
      for (int x = 0; x < f.size.x; ++x) {
        const double d = glm::length(glm::dvec2(x + 0.5, y + 0.5) - px);
        if (o.depth[std::size_t(y) * f.size.x + x] < 1.0f && d < best) best = d, colour = o.image.pixel(x, y);
      }
    ASSERT_LT(best, 3.0) << "vertex " << k;
    EXPECT_NEAR(colour[0], red(kVertexColors[k]), 16) << "vertex " << k;
    EXPECT_NEAR(colour[1], green(kVertexColors[k]), 16) << "vertex " << k;
    EXPECT_NEAR(colour[2], blue(kVertexColors[k]), 16) << "vertex " << k;
  }
}

// A cutting probe over the edge between vertices 0 and 1 (the singularity texture): the part of
// the patch inside it is gone, the rest is drawn exactly as before.
TEST_P(SphericalTriangleImpostor, CuttingProbeRemovesThePatchInsideIt) {
  Patch p = make_patch(0.7);
  const Outcome whole = render_and_compare(p, GetParam());
  const dvec3 edge = glm::normalize(p.vertex[0] + p.vertex[1] - 2.0 * p.probe);
  // Another triangle's record first, one that would swallow this patch whole: the range must be
  // honoured.
  p.cutting = {glm::vec4(glm::vec3(p.probe), 10.0f), glm::vec4(glm::vec3(p.probe + 2.4 * edge), float(p.radius))};
  p.cutting_range = {1, 1};
  const Outcome cut = render_and_compare(p, GetParam());
  expect_matches(cut, p.radius, 900);
  EXPECT_GT(whole.cmp.covered - cut.cmp.covered, 300) << "the cutting probe removes too little to test";
}

INSTANTIATE_TEST_SUITE_P(Egl, SphericalTriangleImpostor, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "orthographic" : "perspective"; });
