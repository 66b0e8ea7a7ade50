#include "tessera/core/camera.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace tessera {

glm::dvec3 Camera::eye() const { return target + rotation * glm::dvec3(0, 0, distance); }
glm::dvec3 Camera::up() const { return rotation * glm::dvec3(0, 1, 0); }

glm::dmat4 Camera::view() const { return glm::lookAt(eye(), target, up()); }

double Camera::half_height() const { return distance * std::tan(glm::radians(fov_y_deg) * 0.5); }

glm::dmat4 Camera::proj(double aspect) const {
  // Near/far hug the scene sphere so depth precision goes where the geometry is.
  double r = std::max(scene_radius, 1e-6);
  double far_plane = distance + 2.0 * r;
  if (projection == Projection::orthographic) {
    double h = half_height();
    return glm::ortho(-h * aspect, h * aspect, -h, h, std::max(1e-3 * r, distance - 2.0 * r), far_plane);
  }
  double near_plane = std::max(distance - 2.0 * r, far_plane * 1e-4);
  return glm::perspective(glm::radians(fov_y_deg), aspect, near_plane, far_plane);
}

void Camera::ray(double x, double y, double aspect, glm::dvec3& origin, glm::dvec3& direction) const {
  glm::dmat4 inv = glm::inverse(proj(aspect) * view());
  glm::dvec4 a = inv * glm::dvec4(x, y, -1.0, 1.0), b = inv * glm::dvec4(x, y, 1.0, 1.0);
  origin = glm::dvec3(a) / a.w;
  direction = glm::normalize(glm::dvec3(b) / b.w - origin);
}

void Camera::orbit(double dx, double dy) {
  // Turntable: yaw about the world-up of the camera frame, pitch about the camera's right axis.
  glm::dquat yaw = glm::angleAxis(-dx * glm::pi<double>(), up());
  glm::dvec3 right = rotation * glm::dvec3(1, 0, 0);
  glm::dquat pitch = glm::angleAxis(-dy * glm::pi<double>(), right);
  rotation = glm::normalize(pitch * yaw * rotation);
}

void Camera::pan(double dx, double dy) {
  double s = 2.0 * half_height();
  target += rotation * glm::dvec3(-dx * s, dy * s, 0.0);
}

void Camera::zoom(double factor) {
  if (factor > 0) distance = std::max(distance / factor, 1e-6);
}

void Camera::fit(const Bounds& bounds) {
  if (bounds.empty()) return;
  target = bounds.center();
  scene_radius = std::max(bounds.radius(), 1e-6);
  // The bounding sphere fits the vertical field of view with a little margin.
  distance = scene_radius / std::sin(glm::radians(fov_y_deg) * 0.5);
}

void Camera::set_view(StandardView v) {
  using glm::dvec3;
  auto look = [&](dvec3 from_dir, dvec3 up_dir) {
    // Camera looks along -z in its frame; build the frame whose +z points from target to eye.
    dvec3 z = glm::normalize(from_dir), x = glm::normalize(glm::cross(up_dir, z)), y = glm::cross(z, x);
    rotation = glm::normalize(glm::quat_cast(glm::dmat3(x, y, z)));
  };
  switch (v) {
    case StandardView::front: look({0, 0, 1}, {0, 1, 0}); break;
    case StandardView::back: look({0, 0, -1}, {0, 1, 0}); break;
    case StandardView::left: look({-1, 0, 0}, {0, 1, 0}); break;
    case StandardView::right: look({1, 0, 0}, {0, 1, 0}); break;
    case StandardView::top: look({0, 1, 0}, {0, 0, -1}); break;
    case StandardView::bottom: look({0, -1, 0}, {0, 0, 1}); break;
    case StandardView::iso: look({1, 1, 1}, {0, 1, 0}); break;
  }
}

}  // namespace tessera
