// Hyperstreamline tubelets (docs/tubelets.md): one frame of 10,000 sphere-traced tubelets (100
// helices of 100 segments on a 10 x 10 grid, iso view) at 1920x1080 on the headless context
// (llvmpipe here), against the same tracks as 1 px streamlines; and the CPU geometry.
//   ninja -C build bench_dti_tubelets && ./build/bench/bench_dti_tubelets
// Frames are timed in wall time (the GPU, or llvmpipe threads, do the work, not this thread).
#include <benchmark/benchmark.h>

#include "tessera/dti/synthetic_tracks.hpp"
#include "tessera/dti/tubelets.hpp"
#include "tessera/render/context.hpp"
#include "tessera/render/gl.hpp"
#include "tessera/render/renderer.hpp"

using namespace tessera;

namespace {

const dti::SyntheticTracks& helices() {
  static const dti::SyntheticTracks s = [] {
    dti::SyntheticTracks out;
    for (int i = 0; i < 10; ++i)
      for (int j = 0; j < 10; ++j)
        dti::add_helix(out, {.center = {i * 30.0, j * 30.0, 0.0}, .radius = 10.0, .pitch = 6.0, .turns = 2.5,
                             .points_per_turn = 40, .twist_turns = 2.0});
    return out;
  }();
  return s;
}

Camera camera_for(const dti::SyntheticTracks& s) {
  Camera cam;
  cam.set_view(StandardView::iso);
  Bounds b;
  for (const auto& p : s.tracks.points) b.add(glm::dvec3(p.x(), p.y(), p.z()));
  cam.fit(b);
  return cam;
}

// Pixels not white: how much of the frame the tubes fill (the fragment work).
std::size_t covered(const render::Framebuffer& fb) {
  const Image img = fb.read();
  std::size_t n = 0;
  for (std::size_t i = 0; i + 3 < img.rgba.size(); i += 4) n += img.rgba[i] < 250 || img.rgba[i + 1] < 250 || img.rgba[i + 2] < 250;
  return n;
}

// Fragment-bound: one thick helix (48 tubelets, the golden's) filling a good part of the frame.
// The GPU record of `a` in `gpu`.
void upload(const dti::TubeletArrays& a, render::GpuTubelets& gpu) {
  gpu.upload({.origin = a.origin, .center_length = a.center_length, .orientation = a.orientation, .radii = a.radii,
              .plane_left = a.plane_left, .plane_right = a.plane_right, .rho_right = a.rho_right, .colors = a.colors});
}

// One 1920x1080 frame of `gpu` per iteration, finished before the clock stops, with the camera on
// the tracks of `s`; then the pixels it covered as a counter.
template <class Gpu, class... Style>
void time_frames(benchmark::State& state, const dti::SyntheticTracks& s, const Gpu& gpu, const Style&... style) {
  render::Renderer renderer;
  render::Framebuffer fb(1920, 1080);
  const Camera cam = camera_for(s);
  for (auto _ : state) {
    renderer.draw(renderer.begin(fb, cam, pack_rgba(255, 255, 255)), gpu, style...);
    glFinish();
  }
  state.counters["covered_px"] = double(covered(fb));
}

void BM_TubeletCloseup1080p(benchmark::State& state) {
  dti::SyntheticTracks s;
  dti::add_helix(s, {.radius = 10.0, .pitch = 9.0, .turns = 1.5, .points_per_turn = 32, .twist_turns = 1.0});
  auto ctx = render::create_headless_context(render::Backend::egl);
  const auto tubelets = dti::build_tubelets(s.tracks, s.tensors,
                                            {.radius_scale = 2.5, .normalisation = dti::RadiusNormalisation::per_track});
  const dti::TubeletArrays a = dti::to_arrays(tubelets);
  render::GpuTubelets gpu;
  upload(a, gpu);
  time_frames(state, s, gpu, render::TubeletStyle{});
  state.counters["tubelets"] = double(a.size());
}
BENCHMARK(BM_TubeletCloseup1080p)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

void BM_TubeletGeometry(benchmark::State& state) {
  const auto& s = helices();
  std::size_t n = 0;
  for (auto _ : state) {
    const auto t = dti::build_tubelets(s.tracks, s.tensors, {.radius_scale = 1.5});
    n = t.size();
    benchmark::DoNotOptimize(t.data());
  }
  state.counters["tubelets"] = double(n);
}
BENCHMARK(BM_TubeletGeometry)->Unit(benchmark::kMillisecond);

void BM_TubeletFrame1080p(benchmark::State& state) {
  const auto& s = helices();
  auto ctx = render::create_headless_context(render::Backend::egl);
  const auto tubelets = dti::build_tubelets(s.tracks, s.tensors, {.radius_scale = 1.5});
  const dti::TubeletArrays a = dti::to_arrays(tubelets);
  render::GpuTubelets gpu;
  upload(a, gpu);
  time_frames(state, s, gpu, render::TubeletStyle{});
  state.counters["tubelets"] = double(a.size());
  state.counters["bytes_per_tubelet"] = double(render::GpuTubelets::bytes_per_instance);
  state.SetLabel(reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
}
BENCHMARK(BM_TubeletFrame1080p)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

// The same segments as the analytic cylinder impostor (circular, the tubelets' mean radius): what
// the sphere tracing costs over one quadratic per pixel.
void BM_CylinderFrame1080p(benchmark::State& state) {
  const auto& s = helices();
  auto ctx = render::create_headless_context(render::Backend::egl);
  const auto tubelets = dti::build_tubelets(s.tracks, s.tensors, {.radius_scale = 1.5});
  std::vector<glm::vec4> start;
  std::vector<glm::vec3> end;
  std::vector<Rgba> colors;
  for (const dti::Tubelet& t : tubelets) {
    const Eigen::Vector3d h = t.orientation * Eigen::Vector3d(0.5 * t.length, 0, 0);
    const Eigen::Vector3d a = t.center - h, b = t.center + h;
    const double r = 0.25 * (t.r1_left + t.r2_left + t.r1_right + t.r2_right);
    start.push_back(glm::vec4(float(a.x()), float(a.y()), float(a.z()), float(r)));
    end.push_back(glm::vec3(float(b.x()), float(b.y()), float(b.z())));
    colors.push_back(t.color_left);
    colors.push_back(t.color_right);
  }
  render::GpuCylinders gpu;
  gpu.upload({.start_radius = start, .end = end, .colors = colors});
  time_frames(state, s, gpu, render::SphereStyle{});
  state.counters["cylinders"] = double(start.size());
}
BENCHMARK(BM_CylinderFrame1080p)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

void BM_StreamlineFrame1080p(benchmark::State& state) {
  const auto& s = helices();
  auto ctx = render::create_headless_context(render::Backend::egl);
  const dti::StreamlineArrays l = dti::build_streamlines(s.tracks, s.tensors, dti::TubeletColoring::direction);
  render::GpuLines gpu;
  gpu.upload({.origin = l.origin, .positions = l.positions, .colors = l.colors});
  time_frames(state, s, gpu);
  state.counters["segments"] = double(l.colors.size());
}
BENCHMARK(BM_StreamlineFrame1080p)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
