#pragma once
// The one renderer shared by both workspaces, the GUI and `tessera render`. Needs a current GL
// context (any backend); programs are compiled on construction so a broken shader fails early.
#include <memory>

#include "tessera/core/camera.hpp"
#include "tessera/core/color.hpp"
#include "tessera/render/framebuffer.hpp"
#include "tessera/render/gpu_buffers.hpp"

namespace tessera::render {

class Program;

struct FrameView {
  glm::dmat4 view{1.0}, proj{1.0};
  glm::ivec2 size{1, 1};   // pixels
  bool orthographic = false;
  glm::vec3 background{1.0f};  // clear colour (sRGB 0..1): line colours keep their contrast against it
};

class Renderer {
 public:
  Renderer();
  ~Renderer();

  /// Binds the target, clears it to the background, returns the matrices for this frame.
  FrameView begin(const Framebuffer& target, const Camera& camera, Rgba background) const;
  void draw(const FrameView& f, const GpuMesh& mesh, const MeshStyle& style) const;
  void draw(const FrameView& f, const GpuLines& lines) const;
  void draw(const FrameView& f, const GpuSpheres& spheres, const SphereStyle& style) const;
  void draw(const FrameView& f, const GpuCylinders& cylinders, const SphereStyle& style) const;
  /// SES saddles and concave triangles; style.radius_scale does not apply (the probe fixes the radii).
  void draw(const FrameView& f, const GpuTori& tori, const SphereStyle& style) const;
  void draw(const FrameView& f, const GpuSphericalTriangles& triangles, const SphereStyle& style) const;
  /// Hyperstreamline tubelets, sphere traced (docs/tubelets.md).
  void draw(const FrameView& f, const GpuTubelets& tubelets, const TubeletStyle& style) const;

 private:
  std::unique_ptr<Program> mesh_, lines_, spheres_, cylinders_, tori_, spherical_triangles_, tubelets_;
};

}  // namespace tessera::render
