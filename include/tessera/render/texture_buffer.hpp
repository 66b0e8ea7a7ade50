#pragma once
// Packed RGBA8 values a shader reads by index (texelFetch on a samplerBuffer): per-element data
// that vertex attributes cannot carry without splitting shared vertices, such as one colour per
// triangle indexed by gl_PrimitiveID.
#include <span>

#include "tessera/core/color.hpp"
#include "tessera/render/buffer.hpp"
#include "tessera/render/gl_object.hpp"

namespace tessera::render {

class TextureBuffer {
 public:
  TextureBuffer() = default;
  void assign(std::span<const Rgba> values);
  void bind(int unit) const;  // to texture unit `unit`, where the sampler uniform points
  unsigned texture_id() const { return texture_.id(); }

 private:
  Buffer buffer_{BufferTarget::texture};
  GlObject<GlKind::texture> texture_;
};

}  // namespace tessera::render
