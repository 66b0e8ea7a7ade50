#pragma once
// Plain data the workspaces hand to the renderer. The renderer knows nothing of meshes or
// molecules. Positions are floats relative to `origin` (world units), which keeps precision for
// models far from the world origin (car bodies in mm).
#include <cstdint>
#include <glm/glm.hpp>
#include <span>

#include "tessera/core/color.hpp"

namespace tessera::render {

struct MeshBatch {
  glm::dvec3 origin{0.0};
  std::span<const glm::vec3> positions;        // per vertex, relative to origin
  std::span<const glm::vec3> normals;          // per vertex; empty: smooth shading unavailable
  std::span<const std::uint32_t> triangles;    // 3 vertex indices per triangle
  std::span<const Rgba> vertex_colors;         // per vertex, or empty
  std::span<const Rgba> triangle_colors;       // per triangle (element colours), or empty
};

struct LineBatch {
  glm::dvec3 origin{0.0};
  std::span<const glm::vec3> positions;        // 2 per segment, relative to origin
  std::span<const Rgba> colors;                // 1 per segment
  std::span<const float> widths_px;            // 1 per segment, or empty for 1 px
  float min_contrast = 1.0f;                   // contrast ratio (WCAG, 1..21) each colour keeps against the
                                               // background; lighter/darker where it would fall below; 1: as given
};

struct SphereBatch {
  glm::dvec3 origin{0.0};
  std::span<const glm::vec4> center_radius;    // xyz relative to origin, w = radius (world units)
  std::span<const Rgba> colors;                // 1 per sphere
};

struct CylinderBatch {
  glm::dvec3 origin{0.0};
  std::span<const glm::vec4> start_radius;     // xyz relative to origin, w = radius (world units)
  std::span<const glm::vec3> end;              // relative to origin
  std::span<const Rgba> colors;                // 2 per cylinder: first half, second half
};

enum class ColorSource { uniform, vertex, triangle };

struct MeshStyle {
  bool smooth = false;                         // false: flat (per-pixel face normal)
  ColorSource color_source = ColorSource::uniform;
  Rgba color = pack_rgba(200, 200, 205);       // when color_source == uniform
  float ambient = 0.25f, specular = 0.25f, shininess = 32.0f;
  bool offset_for_lines = true;                // pushes the fill back so overlays stay on top
};

struct SphereStyle {
  float radius_scale = 1.0f;
  float ambient = 0.25f, specular = 0.35f, shininess = 40.0f;
};

}  // namespace tessera::render
