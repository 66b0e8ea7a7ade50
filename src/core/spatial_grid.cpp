#include "tessera/core/spatial_grid.hpp"

#include <algorithm>

namespace tessera {

SpatialGrid::SpatialGrid(std::span<const glm::vec3> points, float cell_size)
    : points_(points.begin(), points.end()), cell_(cell_size > 0.0f ? cell_size : 1.0f) {
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  std::size_t finite_count = 0;
  for (const auto& p : points_)
    if (finite(p)) { lo = glm::min(lo, p); hi = glm::max(hi, p); ++finite_count; }
  if (finite_count == 0) return;
  origin_ = lo;
  // Cap the cell count near a few per point so a sparse cloud with a small cell stays bounded.
  const double max_cells = std::max<double>(64.0, 8.0 * double(finite_count));
  for (;;) {
    // Clamped before the int conversion: coordinates of 1e15 would overflow it (then the cell grows).
    glm::vec3 ext = glm::min((hi - lo) / cell_, glm::vec3(1e9f));
    dims_ = glm::ivec3(glm::floor(ext)) + 1;
    if (double(dims_.x) * dims_.y * dims_.z <= max_cells) break;
    cell_ *= 1.5f;
  }
  const std::size_t cells = std::size_t(dims_.x) * dims_.y * dims_.z;
  std::vector<std::uint32_t> cell_of(points_.size(), std::uint32_t(-1));
  start_.assign(cells + 1, 0);
  for (std::uint32_t i = 0; i < points_.size(); ++i) {
    if (!finite(points_[i])) continue;
    glm::ivec3 c = cell_of_clamped(points_[i]);
    cell_of[i] = std::uint32_t((std::size_t(c.z) * dims_.y + c.y) * dims_.x + c.x);
    ++start_[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  order_.resize(finite_count);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::uint32_t i = 0; i < points_.size(); ++i)
    if (cell_of[i] != std::uint32_t(-1)) order_[fill[cell_of[i]]++] = i;
}

}  // namespace tessera
