#include "tessera/render/texture_buffer.hpp"

#include "tessera/render/gl.hpp"

namespace tessera::render {

namespace {

void attach(unsigned texture, unsigned buffer, GLenum format) {
  glBindTexture(GL_TEXTURE_BUFFER, texture);
  glTexBuffer(GL_TEXTURE_BUFFER, format, buffer);
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

}  // namespace

void TextureBuffer::assign(std::span<const Rgba> values) {
  buffer_.assign(values, BufferUsage::dynamic_draw);
  attach(texture_.id(), buffer_.id(), GL_RGBA8);
}

void TextureBuffer::assign(std::span<const glm::vec4> values) {
  buffer_.assign(values, BufferUsage::dynamic_draw);
  attach(texture_.id(), buffer_.id(), GL_RGBA32F);
}

void TextureBuffer::bind(int unit) const {
  glActiveTexture(GLenum(GL_TEXTURE0 + unit));
  glBindTexture(GL_TEXTURE_BUFFER, texture_.id());
}

}  // namespace tessera::render
