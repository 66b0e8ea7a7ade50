#pragma once
// A GL vertex array: which buffer feeds which shader input, set up once when a batch is made
// (attribute pointers name buffer objects, so later uploads need no set-up), and the draw calls.
#include <cstddef>
#include <cstdint>
#include <span>

#include "tessera/render/buffer.hpp"
#include "tessera/render/gl_object.hpp"

namespace tessera::render {

enum class AttributeType {
  f32,     // float components
  unorm8,  // bytes read as 0..1 (packed Rgba colours)
  u32,     // unsigned integers read as uint/uvecN (indices, ranges)
};

/// One shader input, `layout(location = location) in vecN`, read from a buffer.
struct Attribute {
  unsigned location = 0;
  int components = 4;                      // 1..4
  AttributeType type = AttributeType::f32;
  bool per_instance = false;               // advances once per instance, not per vertex
  int stride_bytes = 0;                    // 0: tightly packed
  std::size_t offset_bytes = 0;            // of the first component in the buffer
};

enum class Primitive { lines, triangles, triangle_strip };

class VertexArray {
 public:
  VertexArray() = default;

  void attribute(const Buffer& source, const Attribute& a);
  /// Uploads the index buffer and makes it this array's (element bindings are vertex-array state).
  void set_elements(Buffer& indices, std::span<const std::uint32_t> data, BufferUsage usage = BufferUsage::static_draw);

  void draw_arrays(Primitive p, std::size_t vertex_count) const;
  /// The same `vertices_per_instance` vertices per instance; proxies build corners from gl_VertexID.
  void draw_instanced(Primitive p, std::size_t vertices_per_instance, std::size_t instance_count) const;
  void draw_elements(Primitive p, std::size_t index_count) const;  // 32-bit indices
  unsigned id() const { return name_.id(); }

 private:
  GlObject<GlKind::vertex_array> name_;
};

}  // namespace tessera::render
