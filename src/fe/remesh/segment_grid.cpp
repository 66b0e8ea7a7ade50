#include "segment_grid.hpp"

#include <cmath>
#include <limits>

namespace tessera::fe {

namespace {

std::uint64_t key(const glm::ivec3& c) {
  return (std::uint64_t(std::uint32_t(c.x) & 0x1fffff) << 42) | (std::uint64_t(std::uint32_t(c.y) & 0x1fffff) << 21) |
         std::uint64_t(std::uint32_t(c.z) & 0x1fffff);
}

}  // namespace

SegmentGrid::SegmentGrid(std::vector<std::array<glm::dvec3, 2>> segments) : segs_(std::move(segments)) {
  if (segs_.empty()) return;
  std::vector<double> lengths;
  for (const auto& sg : segs_) lengths.push_back(glm::length(sg[1] - sg[0]));
  std::nth_element(lengths.begin(), lengths.begin() + std::ptrdiff_t(lengths.size() / 2), lengths.end());
  cell_ = std::max(lengths[lengths.size() / 2], 1e-12);
  for (std::uint32_t i = 0; i < segs_.size(); ++i) {
    const glm::ivec3 lo = cell(glm::min(segs_[i][0], segs_[i][1])), hi = cell(glm::max(segs_[i][0], segs_[i][1]));
    for (int z = lo.z; z <= hi.z; ++z)
      for (int y = lo.y; y <= hi.y; ++y)
        for (int x = lo.x; x <= hi.x; ++x) cells_[key({x, y, z})].push_back(i);
  }
}

std::optional<SegmentGrid::Hit> SegmentGrid::closest(const glm::dvec3& p, double reach) const {
  if (segs_.empty()) return std::nullopt;
  Hit best{p, std::numeric_limits<double>::infinity(), 0};
  const auto consider = [&](std::uint32_t i) {
    const glm::dvec3 q = closest_on_segment(p, segs_[i][0], segs_[i][1]);
    if (const double d = glm::length(p - q); d < best.distance) best = {q, d, i};
  };
  const glm::ivec3 c = cell(p);
  // Ring r holds every segment point within r cells; once the best is within r cells, done.
  for (int r = 0; r < 64; ++r) {
    for (int z = -r; z <= r; ++z)
      for (int y = -r; y <= r; ++y)
        for (int x = -r; x <= r; ++x) {
          if (std::max({std::abs(x), std::abs(y), std::abs(z)}) != r) continue;
          const auto it = cells_.find(key(c + glm::ivec3(x, y, z)));
          if (it == cells_.end()) continue;
          for (std::uint32_t i : it->second) consider(i);
        }
    if (best.distance <= r * cell_) return best.distance <= reach ? std::optional<Hit>(best) : std::nullopt;
    if (reach < r * cell_) return std::nullopt;  // nothing within reach
  }
  for (std::uint32_t i = 0; i < segs_.size(); ++i) consider(i);  // far from all: every one
  if (best.distance > reach) return std::nullopt;
  return best;
}

double SegmentGrid::distance(const glm::dvec3& p) const {
  const auto hit = closest(p);
  return hit ? hit->distance : std::numeric_limits<double>::infinity();
}

}  // namespace tessera::fe
