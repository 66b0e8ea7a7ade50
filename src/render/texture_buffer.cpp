#include "tessera/render/texture_buffer.hpp"

#include "tessera/render/gl.hpp"

namespace tessera::render {

void TextureBuffer::assign(std::span<const Rgba> values) {
  buffer_.assign(values, BufferUsage::dynamic_draw);
  glBindTexture(GL_TEXTURE_BUFFER, texture_.id());
  glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA8, buffer_.id());
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

void TextureBuffer::bind(int unit) const {
  glActiveTexture(GLenum(GL_TEXTURE0 + unit));
  glBindTexture(GL_TEXTURE_BUFFER, texture_.id());
}

}  // namespace tessera::render
