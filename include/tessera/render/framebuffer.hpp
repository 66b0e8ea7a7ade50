#pragma once
// Offscreen render target: RGBA8 colour texture + 24-bit depth, read back to an Image.
#include "tessera/core/image.hpp"

namespace tessera::render {

class Framebuffer {
 public:
  Framebuffer(int width, int height);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  void resize(int width, int height);  // no-op when unchanged
  void bind() const;                   // binds and sets the viewport
  Image read() const;                  // top row first
  int width() const { return width_; }
  int height() const { return height_; }
  unsigned color_texture() const { return color_; }

 private:
  void create();
  void destroy();
  int width_, height_;
  unsigned fbo_ = 0, color_ = 0, depth_ = 0;
};

}  // namespace tessera::render
