#pragma once
// The views the render tests use: top_view() is orthographic, looking down -z at the origin and
// spanning [-2, 2] x [-2, 2] of the xy plane, so a pixel's centre is known in model units;
// iso_view() is the perspective standard view fitted to the cube [-2, 2]^3.
#include <cmath>

#include <glm/glm.hpp>

#include "tessera/core/camera.hpp"
#include "tessera/core/image.hpp"
#include "tessera/render/renderer.hpp"

namespace tessera::test {

inline Camera top_view() {
  Camera cam;
  cam.projection = Projection::orthographic;
  cam.target = {0, 0, 0};
  cam.distance = 10;
  cam.scene_radius = 2;
  cam.fov_y_deg = 2.0 * glm::degrees(std::atan(2.0 / 10.0));  // half height 2 at the target
  return cam;
}

inline Camera iso_view() {
  Camera cam;
  cam.set_view(StandardView::iso);
  Bounds b;
  b.add({-2, -2, -2});
  b.add({2, 2, 2});
  cam.fit(b);
  return cam;
}

/// Model xy of the centre of pixel (x, y) of a w x h image (rows top first) under top_view().
inline glm::dvec2 top_view_pixel(int x, int y, int w, int h) {
  return {(x + 0.5) / w * 4.0 - 2.0, 2.0 - (y + 0.5) / h * 4.0};
}

/// A w x h image on black of what `draw(renderer, frame)` draws under top_view().
template <class Draw>
Image render_top_view(int w, int h, Draw draw) {
  render::Renderer renderer;
  render::Framebuffer fb(w, h);
  auto frame = renderer.begin(fb, top_view(), pack_rgba(0, 0, 0, 255));
  draw(renderer, frame);
  return fb.read();
}

}  // namespace tessera::test
