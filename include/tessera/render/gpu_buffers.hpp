#pragma once
// GPU-side copies of the batches. Upload once, redraw every frame; recolouring re-uploads only
// the colour buffer.
#include <cstddef>

#include "tessera/render/batches.hpp"

namespace tessera::render {

class GpuMesh {
 public:
  GpuMesh();
  ~GpuMesh();
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;

  void upload(const MeshBatch& batch);
  /// Element colours only (one per triangle): the cheap path for "colour by another metric".
  void update_triangle_colors(std::span<const Rgba> colors);
  void update_positions(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals);
  void draw() const;  // program bound by the caller
  std::size_t triangle_count() const { return triangles_; }
  glm::dvec3 origin() const { return origin_; }
  bool has_normals() const { return has_normals_; }
  unsigned face_color_texture() const { return face_tex_; }

 private:
  unsigned vao_ = 0, pos_ = 0, nrm_ = 0, col_ = 0, ebo_ = 0, face_buf_ = 0, face_tex_ = 0;
  std::size_t triangles_ = 0;
  glm::dvec3 origin_{0.0};
  bool has_normals_ = false;
};

class GpuLines {
 public:
  GpuLines();
  ~GpuLines();
  GpuLines(const GpuLines&) = delete;
  GpuLines& operator=(const GpuLines&) = delete;
  void upload(const LineBatch& batch);
  void draw() const;
  std::size_t segment_count() const { return segments_; }
  glm::dvec3 origin() const { return origin_; }

 private:
  unsigned vao_ = 0, pos_ = 0, col_ = 0, wid_ = 0;
  std::size_t segments_ = 0;
  glm::dvec3 origin_{0.0};
};

class GpuSpheres {
 public:
  GpuSpheres();
  ~GpuSpheres();
  GpuSpheres(const GpuSpheres&) = delete;
  GpuSpheres& operator=(const GpuSpheres&) = delete;
  void upload(const SphereBatch& batch);
  void update_centers(std::span<const glm::vec4> center_radius);  // per trajectory frame
  void update_colors(std::span<const Rgba> colors);
  void draw() const;
  std::size_t count() const { return count_; }
  glm::dvec3 origin() const { return origin_; }

 private:
  unsigned vao_ = 0, inst_ = 0, col_ = 0;
  std::size_t count_ = 0;
  glm::dvec3 origin_{0.0};
};

class GpuCylinders {
 public:
  GpuCylinders();
  ~GpuCylinders();
  GpuCylinders(const GpuCylinders&) = delete;
  GpuCylinders& operator=(const GpuCylinders&) = delete;
  void upload(const CylinderBatch& batch);
  void draw() const;
  std::size_t count() const { return count_; }
  glm::dvec3 origin() const { return origin_; }

 private:
  unsigned vao_ = 0, start_ = 0, end_ = 0, col_ = 0;
  std::size_t count_ = 0;
  glm::dvec3 origin_{0.0};
};

}  // namespace tessera::render
