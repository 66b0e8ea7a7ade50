#include "tessera/app/headless.hpp"

#include <chrono>

#include "tessera/app/molecule_document.hpp"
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

namespace {

// Every molecule with a trajectory to its next frame (wrapping), as playback at one frame per draw.
void step_trajectories(Workbench& wb) {
  for (auto& d : wb.workspace(WorkspaceKind::mol).documents)
    if (auto* m = dynamic_cast<MoleculeDocument*>(d.get()); m && m->player())
      m->player()->set_frame((m->player()->frame() + 1) % m->player()->frame_count());
}

}  // namespace

BenchResult bench_render(Workbench& wb, int width, int height, int frames, std::optional<render::Backend> backend, bool play) {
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
    if (play) step_trajectories(wb);
    wb.render(renderer, fb);
    glFinish();
  }
  r.frames = frames;
  r.ms_per_frame = frames > 0 ? std::chrono::duration<double, std::milli>(clock::now() - t1).count() / frames : 0;
  wb.release_gpu();
  return r;
}

}  // namespace tessera::app
