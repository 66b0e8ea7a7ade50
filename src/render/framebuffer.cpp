#include "tessera/render/framebuffer.hpp"

#include <algorithm>
#include <cstring>

#include "tessera/core/status.hpp"
#include "tessera/render/gl.hpp"

namespace tessera::render {

Framebuffer::Framebuffer(int width, int height) : width_(std::max(1, width)), height_(std::max(1, height)) { allocate(); }

void Framebuffer::allocate() {
  glBindTexture(GL_TEXTURE_2D, color_.id());
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width_, height_, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_.id());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width_, height_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_.id(), 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.id());
  GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw Error(StatusCode::unsupported, "framebuffer " + std::to_string(width_) + "x" + std::to_string(height_) + " incomplete");
}

void Framebuffer::resize(int width, int height) {
  width = std::max(1, width);
  height = std::max(1, height);
  if (width == width_ && height == height_) return;
  width_ = width;
  height_ = height;
  allocate();
}

void Framebuffer::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glViewport(0, 0, width_, height_);
}

Image Framebuffer::read() const {
  Image img(width_, height_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  // GL's origin is bottom-left; images are stored top row first.
  const std::size_t row = std::size_t(width_) * 4;
  std::vector<std::uint8_t> tmp(row);
  for (int y = 0; y < height_ / 2; ++y) {
    auto* a = img.rgba.data() + y * row;
    auto* b = img.rgba.data() + (height_ - 1 - y) * row;
    std::memcpy(tmp.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, tmp.data(), row);
  }
  return img;
}

std::vector<float> Framebuffer::read_depth() const {
  std::vector<float> depth(std::size_t(width_) * height_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  for (int y = 0; y < height_ / 2; ++y)  // bottom-left origin to top row first
    std::swap_ranges(depth.begin() + std::ptrdiff_t(y) * width_, depth.begin() + std::ptrdiff_t(y + 1) * width_,
                     depth.begin() + std::ptrdiff_t(height_ - 1 - y) * width_);
  return depth;
}

}  // namespace tessera::render
