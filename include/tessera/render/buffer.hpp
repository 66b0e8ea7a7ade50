#pragma once
// A GL buffer object with a fixed role. Uploads replace the whole store (glBufferData), which is
// what every batch does: a new frame of positions or colours has the size of the old one or a new
// size, never a part of it.
#include <cstddef>
#include <span>

#include "tessera/render/gl_object.hpp"

namespace tessera::render {

enum class BufferTarget {
  array,          // vertex attributes
  element_array,  // triangle indices; uploaded through VertexArray::set_elements
  texture,        // read in shaders through a TextureBuffer
};

enum class BufferUsage { static_draw, dynamic_draw };

class Buffer {
 public:
  explicit Buffer(BufferTarget target = BufferTarget::array) : target_(target) {}

  template <class T>
  void assign(std::span<const T> data, BufferUsage usage = BufferUsage::static_draw) {
    assign_bytes(data.empty() ? nullptr : data.data(), data.size_bytes(), usage);
  }
  /// Binds the buffer to its target (element buffers only while their vertex array is bound).
  void bind() const;
  BufferTarget target() const { return target_; }
  unsigned id() const { return name_.id(); }

 private:
  // Binds, uploads and leaves the buffer bound; the driver learns the role from the target.
  void assign_bytes(const void* bytes, std::size_t size, BufferUsage usage);
  GlObject<GlKind::buffer> name_;
  BufferTarget target_;
};

}  // namespace tessera::render
