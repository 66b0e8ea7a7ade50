#pragma once
// Packed RGBA8 values a shader reads by index (texelFetch on a samplerBuffer): per-element data
// that vertex attributes cannot carry without splitting shared vertices, such as one colour per
// triangle indexed by gl_PrimitiveID, or float vec4 records such as the cutting probes of the
// spherical triangles (the singularity texture).
#include <span>

#include <glm/glm.hpp>

#include "tessera/core/color.hpp"
#include "tessera/render/buffer.hpp"
#include "tessera/render/gl_object.hpp"

namespace tessera::render {

class TextureBuffer {
 public:
  TextureBuffer() = default;
  void assign(std::span<const Rgba> values);        // RGBA8: samplerBuffer reads 0..1
  void assign(std::span<const glm::vec4> values);   // RGBA32F: samplerBuffer reads the floats
  void bind(int unit) const;  // to texture unit `unit`, where the sampler uniform points
  unsigned texture_id() const { return texture_.id(); }

 private:
  Buffer buffer_{BufferTarget::texture};
  GlObject<GlKind::texture> texture_;
};

}  // namespace tessera::render
