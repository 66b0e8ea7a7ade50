#pragma once
// Orbit camera: looks at `target` from `distance` along the direction given by `rotation`.
// Pure math (no GL) so sessions, the CLI and the renderer share it.
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "tessera/core/bounds.hpp"

namespace tessera {

enum class Projection { perspective, orthographic };
enum class StandardView { front, back, left, right, top, bottom, iso };

struct Camera {
  glm::dvec3 target{0.0};
  double distance = 10.0;             // eye to target, world units
  glm::dquat rotation{1, 0, 0, 0};    // camera-to-world rotation; identity looks down -z
  double fov_y_deg = 30.0;            // perspective vertical field of view
  Projection projection = Projection::perspective;
  double scene_radius = 1.0;          // bounds the near/far planes

  glm::dvec3 eye() const;
  glm::dvec3 up() const;
  glm::dmat4 view() const;
  glm::dmat4 proj(double aspect) const;
  /// Half height of the view at the target plane (used by orthographic and for pan speed).
  double half_height() const;

  /// World-space ray through normalised device coordinates (x, y in [-1, 1], y up).
  void ray(double ndc_x, double ndc_y, double aspect, glm::dvec3& origin, glm::dvec3& direction) const;

  /// Interaction, in normalised viewport units (a drag across the viewport height is 1).
  void orbit(double dx, double dy);
  void pan(double dx, double dy);
  void zoom(double factor);  // > 1 moves closer
  void fit(const Bounds& bounds);
  void set_view(StandardView view);
};

}  // namespace tessera
