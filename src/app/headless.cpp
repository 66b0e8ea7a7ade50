#include "tessera/app/headless.hpp"

#include <chrono>

#include "tessera/app/workbench.hpp"
#include "tessera/render/gl.hpp"
#include "tessera/render/renderer.hpp"

namespace tessera::app {

Image render_session(const std::filesystem::path& session, const HeadlessOptions& o) {
  Workbench wb;
  wb.load_session(session);  // before the context: a bad session fails fast
  auto ctx = render::create_headless_context(o.backend);
  render::Renderer renderer;
  const int w = o.width > 0 ? o.width : wb.viewport_width, h = o.height > 0 ? o.height : wb.viewport_height;
  render::Framebuffer fb(w, h);
  wb.render(renderer, fb);
  Image img = fb.read();
  wb.release_gpu();
  return img;
}

BenchResult bench_render(Workbench& wb, int width, int height, int frames, std::optional<render::Backend> backend) {
  using clock = std::chrono::steady_clock;
  auto ctx = render::create_headless_context(backend);
  render::Renderer renderer;
  render::Framebuffer fb(width, height);
  BenchResult r;
  r.device = ctx->description();
  auto t0 = clock::now();
  wb.render(renderer, fb);
  glFinish();
  r.first_frame_ms = std::chrono::duration<double, std::milli>(clock::now() - t0).count();
  auto t1 = clock::now();
  for (int i = 0; i < frames; ++i) {
    wb.camera().orbit(0.002, 0.0);
    wb.render(renderer, fb);
    glFinish();
  }
  r.frames = frames;
  r.ms_per_frame = frames > 0 ? std::chrono::duration<double, std::milli>(clock::now() - t1).count() / frames : 0;
  wb.release_gpu();
  return r;
}

}  // namespace tessera::app
