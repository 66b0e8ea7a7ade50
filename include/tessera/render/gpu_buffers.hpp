#pragma once
// GPU-side copies of the batches. Upload once, redraw every frame; recolouring re-uploads only
// the colour buffer. Each class lays out its vertex array once on construction (a GL context must
// be current) and owns its GL objects through the handles of gl_object.hpp: copying is not
// possible, moving hands the objects over, destruction deletes them.
#include <cstddef>
#include <utility>

#include "tessera/render/batches.hpp"
#include "tessera/render/buffer.hpp"
#include "tessera/render/texture_buffer.hpp"
#include "tessera/render/vertex_array.hpp"

namespace tessera::render {

/// What every GPU batch has: its vertex array, the origin its float positions are relative to and
/// how many primitives (triangles, segments, spheres, cylinders) it holds.
class GpuBatch {
 public:
  glm::dvec3 origin() const { return origin_; }

 protected:
  GpuBatch() = default;
  // A moved-from batch is empty: it draws nothing (its GL objects went with the move).
  GpuBatch(GpuBatch&& other) noexcept
      : vao_(std::move(other.vao_)), origin_(other.origin_), count_(std::exchange(other.count_, 0)) {}
  GpuBatch& operator=(GpuBatch&& other) noexcept {
    vao_ = std::move(other.vao_);
    origin_ = other.origin_;
    count_ = std::exchange(other.count_, 0);
    return *this;
  }
  ~GpuBatch() = default;

  VertexArray vao_;
  glm::dvec3 origin_{0.0};
  std::size_t count_ = 0;
};

class GpuMesh : public GpuBatch {
 public:
  GpuMesh();
  void upload(const MeshBatch& batch);
  /// Element colours only (one per triangle): the cheap path for "colour by another metric".
  void update_triangle_colors(std::span<const Rgba> colors);
  void update_positions(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals);
  void draw() const;  // program bound by the caller
  std::size_t triangle_count() const { return count_; }
  bool has_normals() const { return has_normals_; }
  unsigned face_color_texture() const { return face_colors_.texture_id(); }

 private:
  Buffer positions_, normals_, vertex_colors_, indices_{BufferTarget::element_array};
  TextureBuffer face_colors_;
  bool has_normals_ = false;
};

class GpuLines : public GpuBatch {
 public:
  GpuLines();
  void upload(const LineBatch& batch);
  void draw() const { vao_.draw_arrays(Primitive::lines, 2 * count_); }
  std::size_t segment_count() const { return count_; }
  float min_contrast() const { return min_contrast_; }

 private:
  Buffer positions_, colors_, widths_;
  float min_contrast_ = 1.0f;
};

class GpuSpheres : public GpuBatch {
 public:
  GpuSpheres();
  void upload(const SphereBatch& batch);
  void update_centers(std::span<const glm::vec4> center_radius);  // per trajectory frame
  void update_colors(std::span<const Rgba> colors);
  /// One 4-vertex strip per sphere: the minimal screen-space proxy, corners from gl_VertexID.
  void draw() const { vao_.draw_instanced(Primitive::triangle_strip, 4, count_); }
  std::size_t count() const { return count_; }

 private:
  Buffer center_radius_, colors_;
};

class GpuCylinders : public GpuBatch {
 public:
  GpuCylinders();
  void upload(const CylinderBatch& batch);
  /// One 14-vertex strip per cylinder: its bounding box.
  void draw() const { vao_.draw_instanced(Primitive::triangle_strip, 14, count_); }
  std::size_t count() const { return count_; }

 private:
  Buffer start_radius_, end_, colors_;
};

/// Saddle patches of the SES (shaders/mol/torus.*).
class GpuTori : public GpuBatch {
 public:
  GpuTori();
  void upload(const TorusBatch& batch);
  /// One 14-vertex strip per torus: the box of its patch in the torus frame, to be drawn with back
  /// faces culled (Renderer::draw does); where the box cannot be drawn the square around the
  /// visibility sphere (4 corners, the rest degenerate).
  void draw() const { vao_.draw_instanced(Primitive::triangle_strip, 14, count_); }
  std::size_t count() const { return count_; }
  /// GPU memory per torus: four vec4 (centre and R, axis and r, visibility sphere, wedge start
  /// with the full-revolution flag in w), the wedge end and two colours.
  static constexpr std::size_t bytes_per_instance = 4 * 16 + 12 + 2 * 4;

 private:
  Buffer center_major_, axis_minor_, visibility_, wedge_start_full_, wedge_end_, colors_;
};

/// Concave spherical triangles of the SES (shaders/mol/spherical_triangle.*).
class GpuSphericalTriangles : public GpuBatch {
 public:
  GpuSphericalTriangles();
  void upload(const SphericalTriangleBatch& batch);
  /// One 4-vertex strip per triangle: the square around the patch's bounding sphere. Binds the
  /// cutting probes to texture unit 0.
  void draw() const;
  std::size_t count() const { return count_; }
  /// GPU memory per triangle: probe, three vertices, three colours, the cutting range; each
  /// cutting probe adds 16 bytes to the shared texture buffer.
  static constexpr std::size_t bytes_per_instance = 16 + 3 * 12 + 3 * 4 + 8;

 private:
  Buffer probe_, vertices_, colors_, cutting_range_;
  TextureBuffer cutting_probes_;
};

/// Hyperstreamline tubelets (shaders/dti/tubelet.*).
class GpuTubelets : public GpuBatch {
 public:
  GpuTubelets();
  void upload(const TubeletBatch& batch);
  void update_colors(std::span<const Rgba> colors);  // 2 per tubelet (recolouring by another measure)
  /// One 14-vertex strip per tubelet: the box of its worst-case cylinder in the local frame, drawn
  /// with back faces culled (Renderer::draw does).
  void draw() const { vao_.draw_instanced(Primitive::triangle_strip, 14, count_); }
  std::size_t count() const { return count_; }
  /// GPU memory per tubelet: five vec4 (centre and length, quaternion, radii, two planes with
  /// their dl), rho_right and two colours; the thesis uploads 644 bytes.
  static constexpr std::size_t bytes_per_instance = 5 * 16 + 4 + 2 * 4;

 private:
  Buffer center_length_, orientation_, radii_, plane_left_, plane_right_, rho_right_, colors_;
};

}  // namespace tessera::render
