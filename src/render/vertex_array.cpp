#include "tessera/render/vertex_array.hpp"

#include "tessera/render/gl.hpp"

namespace tessera::render {
namespace {

GLenum gl_primitive(Primitive p) {
  switch (p) {
    case Primitive::lines: return GL_LINES;
    case Primitive::triangles: return GL_TRIANGLES;
    case Primitive::triangle_strip: return GL_TRIANGLE_STRIP;
  }
  return GL_TRIANGLES;
}

}  // namespace

void VertexArray::attribute(const Buffer& source, const Attribute& a) {
  glBindVertexArray(name_.id());
  glBindBuffer(GL_ARRAY_BUFFER, source.id());
  glEnableVertexAttribArray(a.location);
  const auto* offset = reinterpret_cast<const void*>(a.offset_bytes);
  const bool bytes = a.type == AttributeType::unorm8;
  if (a.type == AttributeType::u32)
    glVertexAttribIPointer(a.location, a.components, GL_UNSIGNED_INT, a.stride_bytes, offset);
  else
    glVertexAttribPointer(a.location, a.components, bytes ? GL_UNSIGNED_BYTE : GL_FLOAT, bytes ? GL_TRUE : GL_FALSE,
                          a.stride_bytes, offset);
  if (a.per_instance) glVertexAttribDivisor(a.location, 1);
  glBindVertexArray(0);
}

void VertexArray::set_elements(Buffer& indices, std::span<const std::uint32_t> data, BufferUsage usage) {
  glBindVertexArray(name_.id());
  indices.assign(data, usage);
  glBindVertexArray(0);
}

void VertexArray::draw_arrays(Primitive p, std::size_t vertex_count) const {
  if (!vertex_count) return;
  glBindVertexArray(name_.id());
  glDrawArrays(gl_primitive(p), 0, GLsizei(vertex_count));
  glBindVertexArray(0);
}

void VertexArray::draw_instanced(Primitive p, std::size_t vertices_per_instance, std::size_t instance_count) const {
  if (!instance_count) return;
  glBindVertexArray(name_.id());
  glDrawArraysInstanced(gl_primitive(p), 0, GLsizei(vertices_per_instance), GLsizei(instance_count));
  glBindVertexArray(0);
}

void VertexArray::draw_elements(Primitive p, std::size_t index_count) const {
  if (!index_count) return;
  glBindVertexArray(name_.id());
  glDrawElements(gl_primitive(p), GLsizei(index_count), GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

}  // namespace tessera::render
