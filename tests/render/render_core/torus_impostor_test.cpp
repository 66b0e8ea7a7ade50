// The SES saddle pass (shaders/mol/torus.*) against a double-precision reference: for every pixel
// the CPU casts the same ray, brackets the torus' roots along it inside the visibility sphere and
// bisects them, keeps the nearest on the patch (inside the visibility sphere, off the spindle,
// inside the wedge) and compares coverage, depth and colour with what the GPU drew. The tori come
// from two atoms and a probe as the SES builds them (eq. 3.4), in a batch far from the origin.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <unistd.h>

#include "ray_reference.hpp"
#include "tessera/render/context.hpp"
#include "tessera/render/gl.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::render;
using glm::dvec3;

namespace {

// A saddle patch in double precision, batch coordinates.
struct Saddle {
  dvec3 center, axis, x, y;  // torus frame: x = wedge start, y = axis x x
  double R = 0, r = 0;
  dvec3 vis_center;
  double vis_radius = 0;
  double wedge_rad = 2.0 * std::numbers::pi;
  bool full = true;
  double contact_z0 = 0, contact_z1 = 0;  // local z of the atom 0 and atom 1 contact circles
};

// The saddle between atoms (a0, r0) and (a1, r1) for probe radius rp, as an SES library computes
// it: the probe-centre circle, and the visibility sphere of eq. 3.4 through both contact circles.
Saddle make_saddle(dvec3 a0, double r0, dvec3 a1, double r1, double rp, double wedge_deg, dvec3 start_hint) {
  Saddle s;
  const double d = glm::length(a1 - a0), l0 = r0 + rp, l1 = r1 + rp;
  s.axis = (a1 - a0) / d;
  const double along = (l0 * l0 - l1 * l1 + d * d) / (2.0 * d);
  s.center = a0 + along * s.axis;
  s.R = std::sqrt(l0 * l0 - along * along);
  s.r = rp;
  s.x = glm::normalize(start_hint - glm::dot(start_hint, s.axis) * s.axis);
  s.y = glm::cross(s.axis, s.x);
  const dvec3 probe = s.center + s.R * s.x;
  const dvec3 x0 = a0 + r0 * (probe - a0) / l0, x1 = a1 + r1 * (probe - a1) / l1;
  s.vis_center = a0 + l0 / (l0 + l1) * (a1 - a0);
  s.vis_radius = glm::length(x0 - s.vis_center);
  s.contact_z0 = glm::dot(x0 - s.center, s.axis);
  s.contact_z1 = glm::dot(x1 - s.center, s.axis);
  s.full = wedge_deg >= 360.0;
  s.wedge_rad = glm::radians(wedge_deg);
  return s;
}

dvec3 to_local(const Saddle& s, dvec3 p) {
  const dvec3 e = p - s.center;
  return {glm::dot(e, s.x), glm::dot(e, s.y), glm::dot(e, s.axis)};
}

struct TorusHit {
  bool found = false;
  double t = 0;
  dvec3 local;
  bool behind_spindle = false;  // a nearer root on the spindle was skipped
  bool wedge_cut = false;       // a nearer root outside the wedge was skipped
};

TorusHit intersect(const Saddle& s, const test::PixelRay& ray) {
  TorusHit hit;
  auto span = test::ray_sphere(ray, s.vis_center, s.vis_radius);
  if (!span) return hit;
  const double R2 = s.R * s.R, r2 = s.r * s.r;
  auto implicit = [&](double t) {
    const dvec3 p = to_local(s, ray.origin + t * ray.dir);
    const double k = glm::dot(p, p) + R2 - r2;
    return k * k - 4.0 * R2 * (p.x * p.x + p.y * p.y);
  };
  for (double t : test::bracketed_roots(implicit, std::max(span->first, 0.0), span->second, 3000)) {
    const dvec3 p = to_local(s, ray.origin + t * ray.dir);
    if (glm::dot(ray.origin + t * ray.dir - s.vis_center, ray.origin + t * ray.dir - s.vis_center) >
        s.vis_radius * s.vis_radius)
      continue;
    if (glm::dot(p, p) < r2 - R2) {
      hit.behind_spindle = true;
      continue;
    }
    double phi = std::atan2(p.y, p.x);
    if (phi < 0) phi += 2.0 * std::numbers::pi;
    if (!s.full && phi > s.wedge_rad) {
      hit.wedge_cut = true;
      continue;
    }
    hit.found = true;
    hit.t = t;
    hit.local = p;
    return hit;
  }
  return hit;
}

struct Scene {
  Saddle saddle;
  StandardView view = StandardView::iso;
  double orbit_x = 0, orbit_y = 0;  // turned from the standard view, in viewport units
};

const dvec3 kTorusOrigin(120.0, -45.0, 30.0);  // batch origin far off, as a protein's coordinates are
const Rgba kSide0 = pack_rgba(230, 40, 20), kSide1 = pack_rgba(20, 60, 230);

struct TorusOutcome {
  test::Comparison cmp;
  int behind_spindle = 0, wedge_cut = 0, colour_checked = 0, colour_wrong = 0;
};

// shaders/common/lighting.glsl in double: the colour a pixel must show for base colour `base`,
// view-space unit normal n and ray direction dir.
glm::dvec3 shade(glm::dvec3 base, dvec3 n, dvec3 dir, const SphereStyle& style) {
  const dvec3 l = glm::normalize(dvec3(0.25, 0.35, 1.0)), h = glm::normalize(l - dir);
  const double diffuse = std::max(glm::dot(n, l), 0.0);
  const double spec = std::pow(std::max(glm::dot(n, h), 0.0), double(style.shininess)) * style.specular;
  return glm::clamp(base * (style.ambient + (1.0 - style.ambient) * diffuse) + dvec3(spec), 0.0, 1.0) * 255.0;
}

// Unlit (ambient 1, no specular): a pixel shows the blend of the two side colours exactly.
const SphereStyle kUnlit{.ambient = 1.0f, .specular = 0.0f};

// One saddle as a batch at kTorusOrigin.
GpuTori upload_saddle(const Saddle& s) {
  const glm::vec4 center_major(glm::vec3(s.center), float(s.R)), axis_minor(glm::vec3(s.axis), float(s.r)),
      visibility(glm::vec3(s.vis_center), float(s.vis_radius));
  const glm::vec3 start(s.x), end(std::cos(s.wedge_rad) * s.x + std::sin(s.wedge_rad) * s.y);
  const std::uint8_t full = s.full;
  const Rgba colors[2] = {kSide0, kSide1};
  GpuTori gpu;
  gpu.upload({.origin = kTorusOrigin, .center_major = std::span(&center_major, 1), .axis_minor = std::span(&axis_minor, 1),
              .visibility = std::span(&visibility, 1), .wedge_start = std::span(&start, 1),
              .wedge_end = std::span(&end, 1), .full_revolution = std::span(&full, 1), .colors = colors});
  return gpu;
}

// The scene's view: the cube whose bounding sphere is the visibility sphere fills it.
Camera scene_camera(const Scene& scene, bool orthographic) {
  const Saddle& s = scene.saddle;
  Camera cam;
  cam.set_view(scene.view);
  cam.orbit(scene.orbit_x, scene.orbit_y);
  cam.projection = orthographic ? Projection::orthographic : Projection::perspective;
  Bounds b;
  b.add(kTorusOrigin + s.vis_center - dvec3(s.vis_radius / std::sqrt(3.0)));
  b.add(kTorusOrigin + s.vis_center + dvec3(s.vis_radius / std::sqrt(3.0)));
  cam.fit(b);
  return cam;
}

TorusOutcome render_and_compare(const Scene& scene, bool orthographic, const SphereStyle& style = kUnlit) {
  const Saddle& s = scene.saddle;
  const GpuTori gpu = upload_saddle(s);
  const Camera cam = scene_camera(scene, orthographic);
  Renderer renderer;
  Framebuffer fb(160, 160);
  const FrameView f = renderer.begin(fb, cam, pack_rgba(0, 0, 0, 255));
  renderer.draw(f, gpu, style);
  const std::vector<float> depth = fb.read_depth();
  const Image img = fb.read();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));

  TorusOutcome out;
  std::vector<TorusHit> hits(std::size_t(f.size.x) * f.size.y);
  out.cmp = test::compare_with_reference(f, depth, [&](int x, int y) {
    const test::PixelRay ray = test::pixel_ray(f, kTorusOrigin, x, y);
    auto& h = hits[std::size_t(y) * f.size.x + x] = intersect(s, ray);
    if (!h.found) return test::ReferencePixel{};
    const dvec3 p = ray.origin + h.t * ray.dir;
    return test::ReferencePixel{true, test::view_z(f, kTorusOrigin, p), p};
  }, 0.2 * s.r);
  for (int y = 0; y < f.size.y; ++y)
    for (int x = 0; x < f.size.x; ++x) {
      const auto& h = hits[std::size_t(y) * f.size.x + x];
      out.behind_spindle += h.behind_spindle && h.found;
      out.wedge_cut += h.wedge_cut;
      if (!h.found || depth[std::size_t(y) * f.size.x + x] >= 1.0f) continue;
      const double side = std::clamp((h.local.z - s.contact_z0) / (s.contact_z1 - s.contact_z0), 0.0, 1.0);
      const glm::dvec3 base = glm::mix(glm::dvec3(red(kSide0), green(kSide0), blue(kSide0)),
                                       glm::dvec3(red(kSide1), green(kSide1), blue(kSide1)), side) / 255.0;
      // The normal points from the hit to the probe centre of its meridian (out of the molecule).
      const dvec3 tube = s.R * glm::normalize(dvec3(h.local.x, h.local.y, 0.0));
      const dvec3 n_local = (tube - h.local) / s.r;
      const glm::dmat3 view_rot(f.view);
      const dvec3 n = view_rot * (n_local.x * s.x + n_local.y * s.y + n_local.z * s.axis);
      const dvec3 dir = view_rot * test::pixel_ray(f, kTorusOrigin, x, y).dir;
      const glm::dvec3 want = shade(base, n, dir, style);
      const auto* px = img.pixel(x, y);
      ++out.colour_checked;
      for (int c = 0; c < 3; ++c) out.colour_wrong += std::abs(px[c] - want[c]) > 3.0;
    }
  return out;
}

// Depth error allowed, in units of the probe radius: float quartic roots near the eye-facing
// patch, far from the origin (the batch origin is folded in double, the patch is not).
constexpr double kTorusDepthTolerance = 1e-3;

void expect_matches(const TorusOutcome& o, const Saddle& s, int min_covered) {
  const test::Comparison& c = o.cmp;
  EXPECT_GT(c.covered, min_covered);
  EXPECT_EQ(c.wrong_interior, 0) << "of " << c.covered << " covered pixels";
  EXPECT_LE(c.wrong_silhouette, std::max(4, c.silhouette / 50)) << "of " << c.silhouette << " silhouette pixels";
  EXPECT_GT(c.compared_depths, min_covered / 2);
  EXPECT_LT(c.max_depth_error, kTorusDepthTolerance * s.r) << "view-space depth error, world units";
  EXPECT_GT(o.colour_checked, min_covered / 2);
  EXPECT_EQ(o.colour_wrong, 0) << "colour off the blend of the sides along the axis, or off the analytic normal's lighting";
}

// What the proxy of a saddle covers: the torus pass with its fragment stage replaced by one that
// keeps every proxy fragment (through TESSERA_SHADER_DIR, a copy of shaders/ per process).
std::vector<bool> proxy_coverage(const Scene& scene, bool orthographic, FrameView& f) {
  namespace fs = std::filesystem;
  const fs::path dir = test::out_dir("torus_proxy_shaders") / std::to_string(::getpid());
  fs::remove_all(dir);
  fs::copy(TESSERA_SHADER_SOURCE_DIR, dir, fs::copy_options::recursive);
  std::ofstream(dir / "mol/torus.frag.glsl") << "#include \"common/impostor.glsl\"\n"
                                                "void main() { gl_FragDepth = gl_FragCoord.z; frag_color = vec4(1.0); }\n";
  setenv("TESSERA_SHADER_DIR", dir.c_str(), 1);
  std::vector<bool> covered;
  {
    const GpuTori gpu = upload_saddle(scene.saddle);
    Renderer renderer;
    Framebuffer fb(160, 160);
    f = renderer.begin(fb, scene_camera(scene, orthographic), pack_rgba(0, 0, 0, 255));
    renderer.draw(f, gpu, kUnlit);
    for (float d : fb.read_depth()) covered.push_back(d < 1.0f);
  }
  unsetenv("TESSERA_SHADER_DIR");
  std::error_code ec;
  fs::remove_all(dir, ec);
  return covered;
}

}  // namespace

class TorusImpostor : public ::testing::TestWithParam<bool> {
 protected:
  void SetUp() override { ctx_ = create_headless_context(Backend::egl); }
  std::unique_ptr<GlContext> ctx_;
};

// Atoms of unequal radii (the visibility sphere sits off the torus centre), a ring torus (R > r).
TEST_P(TorusImpostor, RingSaddleMatchesCpuReference) {
  const dvec3 axis = glm::normalize(dvec3(1.0, 0.4, -0.3)), base(0.3, -0.2, 0.1);
  Scene scene{make_saddle(base - 1.6 * axis, 1.5, base + 1.7 * axis, 1.7, 1.0, 360.0, dvec3(0, 0, 1)),
              StandardView::iso, 0.05, 0.1};
  ASSERT_GT(scene.saddle.R, scene.saddle.r);
  const TorusOutcome o = render_and_compare(scene, GetParam());
  expect_matches(o, scene.saddle, 10000);
  EXPECT_EQ(o.behind_spindle, 0);
  // Lit: every pixel is the headlight shading of the analytic normal, towards the probe centre.
  expect_matches(render_and_compare(scene, GetParam(), SphereStyle{}), scene.saddle, 10000);
}

// R < r: the spindle (inside the sphere of radius sqrt(r^2 - R^2)) is hidden; where a ray meets it
// first, the root behind it is drawn if that lies inside the visibility sphere (Fig. 3.18b).
TEST_P(TorusImpostor, SpindleSaddleHidesTheSpindleAndDrawsThePartBehind) {
  const dvec3 axis = glm::normalize(dvec3(0.35, 0.2, 0.9)), base(-0.1, 0.2, 0.0);
  Scene scene{make_saddle(base - 3.2 * axis, 1.5, base + 3.2 * axis, 1.6, 2.0, 360.0, dvec3(0, 1, 0)),
              StandardView::front, 0.03, 0.02};
  ASSERT_LT(scene.saddle.R, scene.saddle.r);
  const TorusOutcome o = render_and_compare(scene, GetParam());
  expect_matches(o, scene.saddle, 3000);
  EXPECT_GT(o.behind_spindle, 200) << "the view does not look through the spindle at the patch behind";
}

// A wedge of 250 deg: a test of "between the two directions" that assumed less than 180 deg would
// keep the complement.
TEST_P(TorusImpostor, WedgeOver180DegreesKeepsOnlyTheSweptPart) {
  const dvec3 axis = glm::normalize(dvec3(0.3, 0.9, 0.4)), base(0.0, 0.1, -0.2);
  Scene scene{make_saddle(base - 1.7 * axis, 1.6, base + 1.6 * axis, 1.5, 1.2, 250.0, dvec3(1, 0, 0)),
              StandardView::top, 0.1, 0.08};
  ASSERT_GT(scene.saddle.R, scene.saddle.r);
  const TorusOutcome o = render_and_compare(scene, GetParam());
  expect_matches(o, scene.saddle, 8000);
  EXPECT_GT(o.wedge_cut, 2000) << "the wedge does not cut the view";
}

// Without wedge directions every torus is a full ring: what the flag draws.
TEST_P(TorusImpostor, EmptyWedgesDrawFullRings) {
  const dvec3 axis = glm::normalize(dvec3(1.0, 0.4, -0.3));
  const Saddle s = make_saddle(-1.6 * axis, 1.5, 1.7 * axis, 1.7, 1.0, 360.0, dvec3(0, 0, 1));
  const glm::vec4 cm(glm::vec3(s.center), float(s.R)), am(glm::vec3(s.axis), float(s.r)),
      vis(glm::vec3(s.vis_center), float(s.vis_radius));
  const glm::vec3 start(s.x), end(s.y);
  const std::uint8_t full = 1;
  const Rgba colors[2] = {kSide0, kSide1};
  GpuTori flagged, bare;
  flagged.upload({.center_major = std::span(&cm, 1), .axis_minor = std::span(&am, 1), .visibility = std::span(&vis, 1),
                  .wedge_start = std::span(&start, 1), .wedge_end = std::span(&end, 1),
                  .full_revolution = std::span(&full, 1), .colors = colors});
  bare.upload({.center_major = std::span(&cm, 1), .axis_minor = std::span(&am, 1), .visibility = std::span(&vis, 1),
               .colors = colors});
  Camera cam;
  cam.set_view(StandardView::iso);
  cam.projection = GetParam() ? Projection::orthographic : Projection::perspective;
  Bounds b;
  b.add(s.vis_center - dvec3(s.vis_radius));
  b.add(s.vis_center + dvec3(s.vis_radius));
  cam.fit(b);
  Renderer renderer;
  Framebuffer fb(96, 96);
  renderer.draw(renderer.begin(fb, cam, pack_rgba(0, 0, 0, 255)), flagged, {});
  const std::vector<float> expected = fb.read_depth();
  renderer.draw(renderer.begin(fb, cam, pack_rgba(0, 0, 0, 255)), bare, {});
  const std::vector<float> actual = fb.read_depth();
  EXPECT_GT(std::count_if(expected.begin(), expected.end(), [](float d) { return d < 1.0f; }), 1000);
  // The ring's frame starts elsewhere about the axis, so roots round differently in the last bits.
  int coverage_differs = 0;
  double depth_differs = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    coverage_differs += (actual[i] < 1.0f) != (expected[i] < 1.0f);
    if (actual[i] < 1.0f && expected[i] < 1.0f) depth_differs = std::max(depth_differs, double(std::abs(actual[i] - expected[i])));
  }
  EXPECT_LE(coverage_differs, 2);
  EXPECT_LT(depth_differs, 1e-5);
}

// The proxy is the box of the patch, not the square around the visibility sphere: a 30 deg wedge's
// proxy covers a fraction of the sphere's silhouette (so the quartic runs on far fewer fragments)
// and still every pixel the reference finds on the patch; what it draws matches the reference.
TEST_P(TorusImpostor, NarrowWedgeProxyCoversThePatchAndLittleElse) {
  const dvec3 axis = glm::normalize(dvec3(1.0, 0.4, -0.3)), base(0.3, -0.2, 0.1);
  Scene scene{make_saddle(base - 1.6 * axis, 1.5, base + 1.7 * axis, 1.7, 1.0, 30.0, dvec3(0.2, 1, 0.4)),
              StandardView::iso, 0.05, 0.1};
  const Saddle& s = scene.saddle;
  expect_matches(render_and_compare(scene, GetParam()), s, 300);
  FrameView f;
  const std::vector<bool> proxy = proxy_coverage(scene, GetParam(), f);
  int proxy_pixels = 0, sphere_pixels = 0, patch_pixels = 0, patch_outside_proxy = 0;
  for (int y = 0; y < f.size.y; ++y)
    for (int x = 0; x < f.size.x; ++x) {
      // read_depth() rows run top first, as pixel_ray's.
      const bool in_proxy = proxy[std::size_t(y) * f.size.x + x];
      const test::PixelRay ray = test::pixel_ray(f, kTorusOrigin, x, y);
      const bool on_patch = intersect(s, ray).found;
      proxy_pixels += in_proxy;
      sphere_pixels += test::ray_sphere(ray, s.vis_center, s.vis_radius).has_value();
      patch_pixels += on_patch;
      patch_outside_proxy += on_patch && !in_proxy;
    }
  EXPECT_GT(patch_pixels, 300);
  EXPECT_EQ(patch_outside_proxy, 0) << "of " << patch_pixels << " patch pixels";
  EXPECT_LT(proxy_pixels, sphere_pixels / 3) << "the proxy is not much smaller than the visibility sphere's silhouette";
  EXPECT_LT(proxy_pixels, 4 * patch_pixels) << "the proxy is loose about the patch";
  RecordProperty("proxy_pixels", proxy_pixels);
  RecordProperty("sphere_pixels", sphere_pixels);
  RecordProperty("patch_pixels", patch_pixels);
}

INSTANTIATE_TEST_SUITE_P(Egl, TorusImpostor, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "orthographic" : "perspective"; });
