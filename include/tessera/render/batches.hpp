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

/// Toroidal (saddle) patches of the solvent excluded surface (thesis 3.3.3, Figs. 3.18-3.19): the
/// inner part of each torus (facing its axis), inside its visibility sphere (eq. 3.4) and its wedge.
/// A spindle torus (R < r) loses its spindle: hits inside the sphere of radius sqrt(r^2 - R^2)
/// about the centre are skipped for the next root behind.
struct TorusBatch {
  glm::dvec3 origin{0.0};
  std::span<const glm::vec4> center_major;       // xyz torus centre relative to origin, w major radius R (to the probe-centre circle)
  std::span<const glm::vec4> axis_minor;         // xyz unit axis from atom 0's side to atom 1's, w minor radius r (the probe radius)
  std::span<const glm::vec4> visibility;         // xyz visibility sphere centre relative to origin, w its radius
  std::span<const glm::vec3> wedge_start;        // unit, perpendicular to the axis: centre towards the first end probe
                                                 // position; empty (with wedge_end): every torus is a full ring
  std::span<const glm::vec3> wedge_end;          // the same towards the second; the probe turns right-handed about the
                                                 // axis from start to end (the wedge may exceed 180 deg)
  std::span<const std::uint8_t> full_revolution; // 1 per torus, non-zero: the whole ring, wedge ignored; empty: all wedges
  std::span<const Rgba> colors;                  // 2 per torus: atom 0 side (-axis contact circle), atom 1 side (+axis)
};

/// Concave spherical triangles of the solvent excluded surface (thesis 3.3.3): the inside of a probe
/// sphere (its far hit) within the three planes through the probe centre and each pair of vertices,
/// less the parts inside its cutting probes (the singularity texture, Fig. 3.18d).
struct SphericalTriangleBatch {
  glm::dvec3 origin{0.0};
  std::span<const glm::vec4> probe;              // xyz probe centre relative to origin, w probe radius
  std::span<const glm::vec3> vertices;           // 3 per triangle: the contact points with its atoms, relative to origin, any order
  std::span<const Rgba> colors;                  // 3 per triangle, one per vertex, blended across the patch
  std::span<const glm::uvec2> cutting_range;     // 1 per triangle: first index and count into cutting_probes; empty: none cut
  std::span<const glm::vec4> cutting_probes;     // shared by all triangles: xyz centre relative to origin, w radius
};

/// Hyperstreamline tubelets (thesis 3.7.3-3.7.4, docs/tubelets.md): tubes between two elliptical
/// cross-sections, sphere traced per pixel in each tubelet's local frame (x along the tube, the
/// ellipse centres at x = -/+ length/2, the left ellipse's semi-axis r1 along y). Cross-sections
/// are interpolated linearly in x between -length/2 + dl_left and length/2 - dl_right, constant
/// beyond, and the tube is cut by the planes E_l, E_r through the ellipse centres.
struct TubeletBatch {
  glm::dvec3 origin{0.0};
  std::span<const glm::vec4> center_length;    // xyz centre relative to origin, w = length between the ellipse centres
  std::span<const glm::vec4> orientation;      // unit quaternion (x, y, z, w): local frame to batch frame
  std::span<const glm::vec4> radii;            // r1 left, r2 left, r1 right, r2 right (world units)
  std::span<const glm::vec4> plane_left;       // xyz unit outward normal of E_l in the local frame, w = dl_left >= 0
  std::span<const glm::vec4> plane_right;      // the same for E_r, w = dl_right
  std::span<const float> rho_right;            // rad: the right ellipse turned about x (the left one is not)
  std::span<const Rgba> colors;                // 2 per tubelet: left end, right end, blended along x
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

/// The sphere tracing of the tubelet pass (shaders/dti/tubelet.frag.glsl); the defaults converge
/// on llvmpipe and GPUs alike for tubes seen from any side (docs/tubelets.md "Step rule").
struct TubeletStyle {
  float ambient = 0.25f, specular = 0.35f, shininess = 40.0f;
  int max_steps = 32;             // iterations per ray before the pixel is given up (discarded)
  float hit_tolerance = 1e-3f;    // omega, as a fraction of the tubelet's largest radius
  float max_step_scale = 2.0f;    // cap of the adaptive step d_tmp / (approach rate), >= 1; larger
                                  // caps skip grazing silhouette pixels (docs/tubelets.md "Step rule")
};

}  // namespace tessera::render
