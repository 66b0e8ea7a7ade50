#pragma once
// Private to src/fe/remesh: nearest-segment queries on a part's boundary or creases, for the
// figures and for nodes that slide along those lines. Segments are bucketed in a hash grid of
// cells of about their median length and searched ring by ring outwards, so the queries stay
// linear rather than quadratic in the line lengths.
#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>

namespace tessera::fe {

inline glm::dvec3 closest_on_segment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 d = b - a;
  const double l2 = glm::dot(d, d);
  const double t = l2 > 0 ? std::clamp(glm::dot(p - a, d) / l2, 0.0, 1.0) : 0.0;
  return a + t * d;
}

class SegmentGrid {
 public:
  struct Hit {
    glm::dvec3 point{0.0};
    double distance = 0;
    std::uint32_t segment = 0;
  };

  explicit SegmentGrid(std::vector<std::array<glm::dvec3, 2>> segments);

  /// The nearest point of the nearest segment within `reach` (none when there is none).
  std::optional<Hit> closest(const glm::dvec3& p, double reach = 1e300) const;
  /// Its distance (infinity when there are no segments).
  double distance(const glm::dvec3& p) const;
  const std::array<glm::dvec3, 2>& segment(std::uint32_t i) const { return segs_[i]; }
  bool empty() const { return segs_.empty(); }

 private:
  glm::ivec3 cell(const glm::dvec3& p) const { return glm::ivec3(glm::floor(p / cell_)); }
  std::vector<std::array<glm::dvec3, 2>> segs_;
  double cell_ = 1;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

}  // namespace tessera::fe
