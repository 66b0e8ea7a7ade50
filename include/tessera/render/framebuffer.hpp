#pragma once
// Offscreen render target: RGBA8 colour texture + 24-bit depth, read back to an Image.
#include <vector>

#include "tessera/core/image.hpp"
#include "tessera/render/gl_object.hpp"

namespace tessera::render {

class Framebuffer {
 public:
  Framebuffer(int width, int height);

  void resize(int width, int height);  // no-op when unchanged; the texture keeps its name
  void bind() const;                   // binds and sets the viewport
  Image read() const;                  // top row first
  std::vector<float> read_depth() const;  // window depth 0..1 per pixel, top row first
  int width() const { return width_; }
  int height() const { return height_; }
  unsigned color_texture() const { return color_.id(); }

 private:
  void allocate();  // storage of width_ x height_ for both attachments
  int width_, height_;
  GlObject<GlKind::framebuffer> fbo_;
  GlObject<GlKind::texture> color_;
  GlObject<GlKind::renderbuffer> depth_;
};

}  // namespace tessera::render
