#include "tessera/render/gpu_buffers.hpp"

#include <algorithm>
#include <vector>

#include "tessera/core/status.hpp"

namespace tessera::render {
namespace {

void check_sizes(bool ok, const char* what) {
  if (!ok) throw Error(StatusCode::invalid_input, std::string("render batch: ") + what);
}

constexpr auto kDynamic = BufferUsage::dynamic_draw;

// `count` RGBA8 colours per instance interleaved in one buffer, at locations first .. first+count-1
// (a cylinder's two halves, a torus' two sides, a triangle's three corners).
void instance_colors(VertexArray& vao, Buffer& colors, unsigned first, unsigned count) {
  for (unsigned k = 0; k < count; ++k)
    vao.attribute(colors, {.location = first + k, .components = 4, .type = AttributeType::unorm8, .per_instance = true,
                           .stride_bytes = int(count * sizeof(Rgba)), .offset_bytes = k * sizeof(Rgba)});
}

}  // namespace

// [SECTION] GpuMesh

GpuMesh::GpuMesh() {
  vao_.attribute(positions_, {.location = 0, .components = 3});
  vao_.attribute(normals_, {.location = 1, .components = 3});
  vao_.attribute(vertex_colors_, {.location = 2, .components = 4, .type = AttributeType::unorm8});
}

void GpuMesh::upload(const MeshBatch& m) {
  const std::size_t nv = m.positions.size();
  check_sizes(m.triangles.size() % 3 == 0, "triangle index count is not a multiple of 3");
  check_sizes(m.normals.empty() || m.normals.size() == nv, "normals do not match positions");
  check_sizes(m.vertex_colors.empty() || m.vertex_colors.size() == nv, "vertex colours do not match positions");
  check_sizes(m.triangle_colors.empty() || m.triangle_colors.size() * 3 == m.triangles.size(), "triangle colours do not match triangles");
  for (std::uint32_t i : m.triangles) check_sizes(i < nv, "triangle index out of range");
  origin_ = m.origin;
  count_ = m.triangles.size() / 3;
  has_normals_ = !m.normals.empty();
  positions_.assign(m.positions);
  // Absent optional attributes get neutral values, so one program serves every mesh.
  std::vector<glm::vec3> zero_n;
  if (m.normals.empty()) zero_n.assign(nv, glm::vec3(0, 0, 1));
  normals_.assign(m.normals.empty() ? std::span<const glm::vec3>(zero_n) : m.normals);
  std::vector<Rgba> white;
  if (m.vertex_colors.empty()) white.assign(nv, pack_rgba(255, 255, 255));
  vertex_colors_.assign(m.vertex_colors.empty() ? std::span<const Rgba>(white) : m.vertex_colors);
  vao_.set_elements(indices_, m.triangles);
  std::vector<Rgba> grey;
  if (m.triangle_colors.empty()) grey.assign(std::max<std::size_t>(count_, 1), pack_rgba(200, 200, 205));
  update_triangle_colors(m.triangle_colors.empty() ? std::span<const Rgba>(grey) : m.triangle_colors);
}

void GpuMesh::update_triangle_colors(std::span<const Rgba> colors) { face_colors_.assign(colors); }

void GpuMesh::update_positions(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals) {
  positions_.assign(positions, kDynamic);
  if (!normals.empty()) normals_.assign(normals, kDynamic);
}

void GpuMesh::draw() const {
  face_colors_.bind(0);
  vao_.draw_elements(Primitive::triangles, 3 * count_);
}

// [SECTION] GpuLines

GpuLines::GpuLines() {
  vao_.attribute(positions_, {.location = 0, .components = 3});
  vao_.attribute(colors_, {.location = 1, .components = 4, .type = AttributeType::unorm8});
  vao_.attribute(widths_, {.location = 2, .components = 1});
}

void GpuLines::upload(const LineBatch& l) {
  check_sizes(l.positions.size() % 2 == 0, "line positions must come in pairs");
  const std::size_t segments = l.positions.size() / 2;
  check_sizes(l.colors.size() == segments, "one colour per line segment expected");
  check_sizes(l.widths_px.empty() || l.widths_px.size() == segments, "one width per line segment expected");
  origin_ = l.origin;
  count_ = segments;
  min_contrast_ = l.min_contrast;
  // The geometry shader sees vertices, so per-segment attributes are doubled here.
  std::vector<Rgba> cols(segments * 2);
  std::vector<float> wids(segments * 2, 1.0f);
  for (std::size_t i = 0; i < segments; ++i) {
    cols[2 * i] = cols[2 * i + 1] = l.colors[i];
    if (!l.widths_px.empty()) wids[2 * i] = wids[2 * i + 1] = l.widths_px[i];
  }
  positions_.assign(l.positions);
  colors_.assign(std::span<const Rgba>(cols));
  widths_.assign(std::span<const float>(wids));
}

// [SECTION] GpuSpheres

GpuSpheres::GpuSpheres() {
  vao_.attribute(center_radius_, {.location = 0, .components = 4, .per_instance = true});
  vao_.attribute(colors_, {.location = 1, .components = 4, .type = AttributeType::unorm8, .per_instance = true});
}

void GpuSpheres::upload(const SphereBatch& s) {
  check_sizes(s.colors.size() == s.center_radius.size(), "one colour per sphere expected");
  origin_ = s.origin;
  count_ = s.center_radius.size();
  center_radius_.assign(s.center_radius, kDynamic);
  colors_.assign(s.colors, kDynamic);
}

void GpuSpheres::update_centers(std::span<const glm::vec4> cr) {
  check_sizes(cr.size() == count_, "sphere count changed; upload() instead");
  center_radius_.assign(cr, kDynamic);
}

void GpuSpheres::update_colors(std::span<const Rgba> colors) {
  check_sizes(colors.size() == count_, "one colour per sphere expected");
  colors_.assign(colors, kDynamic);
}

// [SECTION] GpuCylinders

GpuCylinders::GpuCylinders() {
  vao_.attribute(start_radius_, {.location = 0, .components = 4, .per_instance = true});
  vao_.attribute(end_, {.location = 1, .components = 3, .per_instance = true});
  instance_colors(vao_, colors_, 2, 2);  // the first half's and the second half's
}

void GpuCylinders::upload(const CylinderBatch& c) {
  check_sizes(c.end.size() == c.start_radius.size(), "one end per cylinder expected");
  check_sizes(c.colors.size() == 2 * c.start_radius.size(), "two colours per cylinder expected");
  origin_ = c.origin;
  count_ = c.start_radius.size();
  start_radius_.assign(c.start_radius);
  end_.assign(c.end);
  colors_.assign(c.colors);
}

// [SECTION] GpuTori

GpuTori::GpuTori() {
  vao_.attribute(center_major_, {.location = 0, .components = 4, .per_instance = true});
  vao_.attribute(axis_minor_, {.location = 1, .components = 4, .per_instance = true});
  vao_.attribute(visibility_, {.location = 2, .components = 4, .per_instance = true});
  vao_.attribute(wedge_start_full_, {.location = 3, .components = 4, .per_instance = true});
  vao_.attribute(wedge_end_, {.location = 4, .components = 3, .per_instance = true});
  instance_colors(vao_, colors_, 5, 2);  // atom 0's side and atom 1's
}

void GpuTori::upload(const TorusBatch& t) {
  const std::size_t n = t.center_major.size();
  check_sizes(t.axis_minor.size() == n, "one axis per torus expected");
  check_sizes(t.visibility.size() == n, "one visibility sphere per torus expected");
  const bool rings = t.wedge_start.empty() && t.wedge_end.empty();
  check_sizes(rings || (t.wedge_start.size() == n && t.wedge_end.size() == n), "one wedge (start, end) per torus expected");
  check_sizes(t.full_revolution.empty() || t.full_revolution.size() == n, "one full-revolution flag per torus expected");
  check_sizes(t.colors.size() == 2 * n, "two colours per torus expected");
  origin_ = t.origin;
  count_ = n;
  // The flag rides in the start direction's w, which saves an attribute.
  std::vector<glm::vec4> start(n, glm::vec4(0, 0, 0, 1));
  std::vector<glm::vec3> end_none;
  if (rings) end_none.assign(n, glm::vec3(0.0f));
  else
    for (std::size_t i = 0; i < n; ++i)
      start[i] = glm::vec4(t.wedge_start[i], !t.full_revolution.empty() && t.full_revolution[i] ? 1.0f : 0.0f);
  center_major_.assign(t.center_major);
  axis_minor_.assign(t.axis_minor);
  visibility_.assign(t.visibility);
  wedge_start_full_.assign(std::span<const glm::vec4>(start));
  wedge_end_.assign(rings ? std::span<const glm::vec3>(end_none) : t.wedge_end);
  colors_.assign(t.colors);
}

// [SECTION] GpuSphericalTriangles

GpuSphericalTriangles::GpuSphericalTriangles() {
  vao_.attribute(probe_, {.location = 0, .components = 4, .per_instance = true});
  for (unsigned k = 0; k < 3; ++k) {
    vao_.attribute(vertices_, {.location = 1 + k, .components = 3, .per_instance = true,
                               .stride_bytes = 3 * int(sizeof(glm::vec3)), .offset_bytes = k * sizeof(glm::vec3)});
  }
  instance_colors(vao_, colors_, 4, 3);
  vao_.attribute(cutting_range_, {.location = 7, .components = 2, .type = AttributeType::u32, .per_instance = true});
}

void GpuSphericalTriangles::upload(const SphericalTriangleBatch& b) {
  const std::size_t n = b.probe.size();
  check_sizes(b.vertices.size() == 3 * n, "three vertices per spherical triangle expected");
  check_sizes(b.colors.size() == 3 * n, "three colours per spherical triangle expected");
  check_sizes(b.cutting_range.empty() || b.cutting_range.size() == n, "one cutting range per spherical triangle expected");
  for (const glm::uvec2& r : b.cutting_range)
    check_sizes(std::size_t(r.x) + r.y <= b.cutting_probes.size(), "cutting range beyond the cutting probes");
  origin_ = b.origin;
  count_ = n;
  probe_.assign(b.probe);
  vertices_.assign(b.vertices);
  colors_.assign(b.colors);
  std::vector<glm::uvec2> none;
  if (b.cutting_range.empty()) none.assign(n, glm::uvec2(0));
  cutting_range_.assign(b.cutting_range.empty() ? std::span<const glm::uvec2>(none) : b.cutting_range);
  // A buffer texture over an empty store is incomplete on some drivers: keep one unused record.
  const glm::vec4 unused(0.0f);
  cutting_probes_.assign(b.cutting_probes.empty() ? std::span<const glm::vec4>(&unused, 1) : b.cutting_probes);
}

void GpuSphericalTriangles::draw() const {
  cutting_probes_.bind(0);
  vao_.draw_instanced(Primitive::triangle_strip, 4, count_);
}

// [SECTION] GpuTubelets

GpuTubelets::GpuTubelets() {
  vao_.attribute(center_length_, {.location = 0, .components = 4, .per_instance = true});
  vao_.attribute(orientation_, {.location = 1, .components = 4, .per_instance = true});
  vao_.attribute(radii_, {.location = 2, .components = 4, .per_instance = true});
  vao_.attribute(plane_left_, {.location = 3, .components = 4, .per_instance = true});
  vao_.attribute(plane_right_, {.location = 4, .components = 4, .per_instance = true});
  vao_.attribute(rho_right_, {.location = 5, .components = 1, .per_instance = true});
  instance_colors(vao_, colors_, 6, 2);  // left end, right end
}

void GpuTubelets::upload(const TubeletBatch& t) {
  const std::size_t n = t.center_length.size();
  check_sizes(t.orientation.size() == n, "one orientation per tubelet expected");
  check_sizes(t.radii.size() == n, "one radii vec4 per tubelet expected");
  check_sizes(t.plane_left.size() == n && t.plane_right.size() == n, "two cutting planes per tubelet expected");
  check_sizes(t.rho_right.size() == n, "one rho_right per tubelet expected");
  check_sizes(t.colors.size() == 2 * n, "two colours per tubelet expected");
  origin_ = t.origin;
  count_ = n;
  center_length_.assign(t.center_length);
  orientation_.assign(t.orientation);
  radii_.assign(t.radii);
  plane_left_.assign(t.plane_left);
  plane_right_.assign(t.plane_right);
  rho_right_.assign(t.rho_right);
  colors_.assign(t.colors, kDynamic);
}

void GpuTubelets::update_colors(std::span<const Rgba> colors) {
  check_sizes(colors.size() == 2 * count_, "two colours per tubelet expected");
  colors_.assign(colors, kDynamic);
}

}  // namespace tessera::render
