#include "tessera/render/gpu_buffers.hpp"

#include <vector>

#include "tessera/core/status.hpp"
#include "tessera/render/gl.hpp"

namespace tessera::render {
namespace {

template <class T>
void buffer_data(GLenum target, unsigned buf, std::span<const T> data, GLenum usage = GL_STATIC_DRAW) {
  glBindBuffer(target, buf);
  glBufferData(target, GLsizeiptr(data.size_bytes()), data.empty() ? nullptr : data.data(), usage);
}

void check_sizes(bool ok, const char* what) {
  if (!ok) throw Error(StatusCode::invalid_input, std::string("render batch: ") + what);
}

}  // namespace

// [SECTION] GpuMesh

GpuMesh::GpuMesh() {
  glGenVertexArrays(1, &vao_);
  unsigned b[5];
  glGenBuffers(5, b);
  pos_ = b[0]; nrm_ = b[1]; col_ = b[2]; ebo_ = b[3]; face_buf_ = b[4];
  glGenTextures(1, &face_tex_);
}

GpuMesh::~GpuMesh() {
  unsigned b[5] = {pos_, nrm_, col_, ebo_, face_buf_};
  glDeleteBuffers(5, b);
  glDeleteTextures(1, &face_tex_);
  glDeleteVertexArrays(1, &vao_);
}

void GpuMesh::upload(const MeshBatch& m) {
  const std::size_t nv = m.positions.size();
  check_sizes(m.triangles.size() % 3 == 0, "triangle index count is not a multiple of 3");
  check_sizes(m.normals.empty() || m.normals.size() == nv, "normals do not match positions");
  check_sizes(m.vertex_colors.empty() || m.vertex_colors.size() == nv, "vertex colours do not match positions");
  check_sizes(m.triangle_colors.empty() || m.triangle_colors.size() * 3 == m.triangles.size(), "triangle colours do not match triangles");
  for (std::uint32_t i : m.triangles) check_sizes(i < nv, "triangle index out of range");
  origin_ = m.origin;
  triangles_ = m.triangles.size() / 3;
  has_normals_ = !m.normals.empty();
  glBindVertexArray(vao_);
  buffer_data(GL_ARRAY_BUFFER, pos_, m.positions);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  std::vector<glm::vec3> zero_n;
  if (m.normals.empty()) zero_n.assign(nv, glm::vec3(0, 0, 1));
  buffer_data(GL_ARRAY_BUFFER, nrm_, m.normals.empty() ? std::span<const glm::vec3>(zero_n) : m.normals);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  std::vector<Rgba> white;
  if (m.vertex_colors.empty()) white.assign(nv, pack_rgba(255, 255, 255));
  buffer_data(GL_ARRAY_BUFFER, col_, m.vertex_colors.empty() ? std::span<const Rgba>(white) : m.vertex_colors);
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, 0, nullptr);
  buffer_data(GL_ELEMENT_ARRAY_BUFFER, ebo_, m.triangles);
  glBindVertexArray(0);
  std::vector<Rgba> grey;
  if (m.triangle_colors.empty()) grey.assign(std::max<std::size_t>(triangles_, 1), pack_rgba(200, 200, 205));
  update_triangle_colors(m.triangle_colors.empty() ? std::span<const Rgba>(grey) : m.triangle_colors);
}

void GpuMesh::update_triangle_colors(std::span<const Rgba> colors) {
  // A texture buffer indexed by gl_PrimitiveID gives per-element colour without splitting vertices.
  buffer_data(GL_TEXTURE_BUFFER, face_buf_, colors, GL_DYNAMIC_DRAW);
  glBindTexture(GL_TEXTURE_BUFFER, face_tex_);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA8, face_buf_);
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

void GpuMesh::update_positions(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals) {
  buffer_data(GL_ARRAY_BUFFER, pos_, positions, GL_DYNAMIC_DRAW);
  if (!normals.empty()) buffer_data(GL_ARRAY_BUFFER, nrm_, normals, GL_DYNAMIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void GpuMesh::draw() const {
  if (!triangles_) return;
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_BUFFER, face_tex_);
  glBindVertexArray(vao_);
  glDrawElements(GL_TRIANGLES, GLsizei(triangles_ * 3), GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

// [SECTION] GpuLines

GpuLines::GpuLines() {
  glGenVertexArrays(1, &vao_);
  unsigned b[3];
  glGenBuffers(3, b);
  pos_ = b[0]; col_ = b[1]; wid_ = b[2];
}

GpuLines::~GpuLines() {
  unsigned b[3] = {pos_, col_, wid_};
  glDeleteBuffers(3, b);
  glDeleteVertexArrays(1, &vao_);
}

void GpuLines::upload(const LineBatch& l) {
  check_sizes(l.positions.size() % 2 == 0, "line positions must come in pairs");
  segments_ = l.positions.size() / 2;
  check_sizes(l.colors.size() == segments_, "one colour per line segment expected");
  check_sizes(l.widths_px.empty() || l.widths_px.size() == segments_, "one width per line segment expected");
  origin_ = l.origin;
  // The geometry shader sees vertices, so per-segment attributes are doubled here.
  std::vector<Rgba> cols(segments_ * 2);
  std::vector<float> wids(segments_ * 2, 1.0f);
  for (std::size_t i = 0; i < segments_; ++i) {
    cols[2 * i] = cols[2 * i + 1] = l.colors[i];
    if (!l.widths_px.empty()) wids[2 * i] = wids[2 * i + 1] = l.widths_px[i];
  }
  glBindVertexArray(vao_);
  buffer_data(GL_ARRAY_BUFFER, pos_, l.positions);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  buffer_data(GL_ARRAY_BUFFER, col_, std::span<const Rgba>(cols));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, 0, nullptr);
  buffer_data(GL_ARRAY_BUFFER, wid_, std::span<const float>(wids));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindVertexArray(0);
}

void GpuLines::draw() const {
  if (!segments_) return;
  glBindVertexArray(vao_);
  glDrawArrays(GL_LINES, 0, GLsizei(segments_ * 2));
  glBindVertexArray(0);
}

// [SECTION] GpuSpheres

GpuSpheres::GpuSpheres() {
  glGenVertexArrays(1, &vao_);
  unsigned b[2];
  glGenBuffers(2, b);
  inst_ = b[0]; col_ = b[1];
}

GpuSpheres::~GpuSpheres() {
  unsigned b[2] = {inst_, col_};
  glDeleteBuffers(2, b);
  glDeleteVertexArrays(1, &vao_);
}

void GpuSpheres::upload(const SphereBatch& s) {
  check_sizes(s.colors.size() == s.center_radius.size(), "one colour per sphere expected");
  origin_ = s.origin;
  count_ = s.center_radius.size();
  glBindVertexArray(vao_);
  buffer_data(GL_ARRAY_BUFFER, inst_, s.center_radius, GL_DYNAMIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, 0, nullptr);
  glVertexAttribDivisor(0, 1);
  buffer_data(GL_ARRAY_BUFFER, col_, s.colors, GL_DYNAMIC_DRAW);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, 0, nullptr);
  glVertexAttribDivisor(1, 1);
  glBindVertexArray(0);
}

void GpuSpheres::update_centers(std::span<const glm::vec4> cr) {
  check_sizes(cr.size() == count_, "sphere count changed; upload() instead");
  buffer_data(GL_ARRAY_BUFFER, inst_, cr, GL_DYNAMIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void GpuSpheres::update_colors(std::span<const Rgba> colors) {
  check_sizes(colors.size() == count_, "one colour per sphere expected");
  buffer_data(GL_ARRAY_BUFFER, col_, colors, GL_DYNAMIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void GpuSpheres::draw() const {
  if (!count_) return;
  glBindVertexArray(vao_);
  // One 4-vertex strip per sphere: the minimal screen-space proxy, corners from gl_VertexID.
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(count_));
  glBindVertexArray(0);
}

// [SECTION] GpuCylinders

GpuCylinders::GpuCylinders() {
  glGenVertexArrays(1, &vao_);
  unsigned b[3];
  glGenBuffers(3, b);
  start_ = b[0]; end_ = b[1]; col_ = b[2];
}

GpuCylinders::~GpuCylinders() {
  unsigned b[3] = {start_, end_, col_};
  glDeleteBuffers(3, b);
  glDeleteVertexArrays(1, &vao_);
}

void GpuCylinders::upload(const CylinderBatch& c) {
  check_sizes(c.end.size() == c.start_radius.size(), "one end per cylinder expected");
  check_sizes(c.colors.size() == 2 * c.start_radius.size(), "two colours per cylinder expected");
  origin_ = c.origin;
  count_ = c.start_radius.size();
  glBindVertexArray(vao_);
  buffer_data(GL_ARRAY_BUFFER, start_, c.start_radius);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, 0, nullptr);
  glVertexAttribDivisor(0, 1);
  buffer_data(GL_ARRAY_BUFFER, end_, c.end);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glVertexAttribDivisor(1, 1);
  buffer_data(GL_ARRAY_BUFFER, col_, c.colors);
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, 8, nullptr);
  glVertexAttribDivisor(2, 1);
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 4, GL_UNSIGNED_BYTE, GL_TRUE, 8, reinterpret_cast<void*>(4));
  glVertexAttribDivisor(3, 1);
  glBindVertexArray(0);
}

void GpuCylinders::draw() const {
  if (!count_) return;
  glBindVertexArray(vao_);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 14, GLsizei(count_));
  glBindVertexArray(0);
}

}  // namespace tessera::render
