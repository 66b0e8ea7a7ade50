#pragma once
// Uniform spatial hash grid over a fixed point set, for fixed-radius neighbour queries (bond
// detection, "within D of", contact search). Built once in O(n) by counting sort of cell indices;
// a query visits the cells overlapping a cube around the point. Not for moving points: rebuild.
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace tessera {

class SpatialGrid {
 public:
  SpatialGrid() = default;
  /// cell_size > 0, usually the largest query radius. Non-finite points are left out.
  SpatialGrid(std::span<const glm::vec3> points, float cell_size);

  std::size_t point_count() const { return points_.size(); }
  float cell_size() const { return cell_; }
  glm::ivec3 dims() const { return dims_; }

  /// Calls f(index, distance_squared) for every point within radius of p (inclusive).
  template <class F>
  void for_each_within(const glm::vec3& p, float radius, F&& f) const {
    visit_within(p, radius, [&](std::uint32_t i, float d2) {
      f(i, d2);
      return false;
    });
  }

  /// True when some point lies within radius of p (inclusive); stops at the first one.
  bool any_within(const glm::vec3& p, float radius) const {
    return visit_within(p, radius, [](std::uint32_t, float) { return true; });
  }

  /// Calls f(i, j, distance_squared) once for each pair i < j closer than radius (inclusive).
  template <class F>
  void for_each_pair(float radius, F&& f) const {
    for (std::uint32_t i = 0; i < points_.size(); ++i) {
      if (!finite(points_[i])) continue;
      for_each_within(points_[i], radius, [&](std::uint32_t j, float d2) {
        if (j > i) f(i, j, d2);
      });
    }
  }

 private:
  /// The one cell walk: calls stop(index, distance_squared) for points within radius of p until
  /// it returns true; returns whether it did.
  template <class F>
  bool visit_within(const glm::vec3& p, float radius, F&& stop) const {
    if (order_.empty() || !(radius >= 0.0f) || !finite(p)) return false;
    const float r2 = radius * radius;
    const glm::ivec3 lo = cell_of_clamped(p - glm::vec3(radius)), hi = cell_of_clamped(p + glm::vec3(radius));
    for (int z = lo.z; z <= hi.z; ++z)
      for (int y = lo.y; y <= hi.y; ++y) {
        const std::size_t row = (std::size_t(z) * dims_.y + y) * dims_.x;
        for (std::uint32_t k = start_[row + lo.x], e = start_[row + hi.x + 1]; k < e; ++k) {
          const std::uint32_t i = order_[k];
          const glm::vec3 d = points_[i] - p;
          const float d2 = glm::dot(d, d);
          if (d2 <= r2 && stop(i, d2)) return true;
        }
      }
    return false;
  }
  static bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }
  glm::ivec3 cell_of_clamped(const glm::vec3& p) const {
    glm::vec3 c = glm::floor((p - origin_) / cell_);
    return glm::clamp(glm::ivec3(glm::clamp(c, glm::vec3(-1.0f), glm::vec3(dims_))), glm::ivec3(0), dims_ - 1);
  }

  std::vector<glm::vec3> points_;     // copy, so the grid outlives the caller's span
  std::vector<std::uint32_t> order_;  // point indices sorted by cell
  std::vector<std::uint32_t> start_;  // per cell (x fastest), first slot in order_; size cells+1
  glm::vec3 origin_{0.0f};
  glm::ivec3 dims_{0};
  float cell_ = 1.0f;
};

}  // namespace tessera
