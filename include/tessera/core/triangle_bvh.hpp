#pragma once
// Ray and closest-point queries on a triangle soup through Embree: picking in the viewer, and
// later projection onto the original surface (relaxation, remeshing). Built once, queried from
// any thread.
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace tessera {

struct RayHit {
  std::uint32_t triangle = 0;  // index into the triangles given to the BVH
  double t = 0;                // distance along the (unit) ray direction, world units
  glm::dvec3 point{0.0};
};

struct ClosestPoint {
  std::uint32_t triangle = 0;
  glm::dvec3 point{0.0};
  double distance = 0;
};

/// Exact nearest point of triangle abc to p, in double (Ericson, Real-Time Collision Detection
/// 5.1.5). The BVH ranks triangles in float; callers that need full precision re-measure the
/// triangle it returns with this.
glm::dvec3 closest_point_on_triangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

class TriangleBvh {
 public:
  /// `positions` relative to `origin` (like the render batches); `triangles` 3 indices each.
  TriangleBvh(std::span<const glm::dvec3> positions, std::span<const std::uint32_t> triangles);
  ~TriangleBvh();
  TriangleBvh(const TriangleBvh&) = delete;
  TriangleBvh& operator=(const TriangleBvh&) = delete;

  std::optional<RayHit> intersect(const glm::dvec3& origin, const glm::dvec3& direction,
                                  double max_t = 1e300) const;
  /// Nearest point of the surface within `max_distance` (world units).
  std::optional<ClosestPoint> closest_point(const glm::dvec3& p, double max_distance = 1e300) const;
  /// The same among the triangles t with group[t] == wanted (one entry per triangle).
  std::optional<ClosestPoint> closest_point_in(const glm::dvec3& p, std::span<const std::int32_t> group, std::int32_t wanted,
                                               double max_distance = 1e300) const;
  /// Every triangle with a point within `radius` of p (candidates for exact tests; measured in
  /// float, so pad the radius by the precision the caller needs). Unordered.
  std::vector<std::uint32_t> triangles_near(const glm::dvec3& p, double radius) const;
  /// The same into `out` (cleared first), for callers that query in a loop.
  void triangles_near(const glm::dvec3& p, double radius, std::vector<std::uint32_t>& out) const;
  std::size_t triangle_count() const;

  struct Impl;  // Embree scene and the float copy of the geometry

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace tessera
