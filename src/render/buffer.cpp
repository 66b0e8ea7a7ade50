#include "tessera/render/buffer.hpp"

#include "tessera/render/gl.hpp"

namespace tessera::render {
namespace {

GLenum gl_target(BufferTarget t) {
  switch (t) {
    case BufferTarget::array: return GL_ARRAY_BUFFER;
    case BufferTarget::element_array: return GL_ELEMENT_ARRAY_BUFFER;
    case BufferTarget::texture: return GL_TEXTURE_BUFFER;
  }
  return GL_ARRAY_BUFFER;
}

}  // namespace

void Buffer::bind() const { glBindBuffer(gl_target(target_), name_.id()); }

void Buffer::assign_bytes(const void* bytes, std::size_t size, BufferUsage usage) {
  bind();
  glBufferData(gl_target(target_), GLsizeiptr(size), bytes, usage == BufferUsage::static_draw ? GL_STATIC_DRAW : GL_DYNAMIC_DRAW);
}

}  // namespace tessera::render
