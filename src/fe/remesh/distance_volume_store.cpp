// DistanceVolume's sparse storage: blocks of 8^3 voxels in a hash map by block coordinates.
#include <algorithm>

#include "tessera/fe/remesh/distance_volume.hpp"

namespace tessera::fe {

namespace {

glm::ivec3 block_of(const glm::ivec3& v) {
  const auto div = [](int a) { return a >= 0 ? a / DistanceVolume::kBlock : -((-a + DistanceVolume::kBlock - 1) / DistanceVolume::kBlock); };
  return {div(v.x), div(v.y), div(v.z)};
}

std::size_t slot(const glm::ivec3& v, const glm::ivec3& b) {
  const glm::ivec3 l = v - b * DistanceVolume::kBlock;
  return std::size_t((l.z * DistanceVolume::kBlock + l.y) * DistanceVolume::kBlock + l.x);
}

std::uint64_t cell_key(const glm::ivec3& c) {
  return (std::uint64_t(std::uint32_t(c.x) & 0x1fffff) << 42) | (std::uint64_t(std::uint32_t(c.y) & 0x1fffff) << 21) |
         std::uint64_t(std::uint32_t(c.z) & 0x1fffff);
}

}  // namespace

const char* to_string(VoxelSizeFrom from) {
  switch (from) {
    case VoxelSizeFrom::median_edge: return "median_edge";
    case VoxelSizeFrom::shortest_edge: return "shortest_edge";
  }
  return "?";
}

std::uint64_t DistanceVolume::key(const glm::ivec3& b) { return cell_key(b); }

std::optional<float> DistanceVolume::distance(const glm::ivec3& v) const {
  if (!inside(v)) return std::nullopt;
  const glm::ivec3 b = block_of(v);
  const auto it = blocks_.find(key(b));
  if (it == blocks_.end()) return std::nullopt;
  const std::size_t s = slot(v, b);
  if (!it->second.valid[s]) return std::nullopt;
  return it->second.d[s];
}

void DistanceVolume::set(const glm::ivec3& v, float distance, bool beyond_rim) {
  if (!inside(v)) return;
  const glm::ivec3 b = block_of(v);
  Block& blk = blocks_[key(b)];
  const std::size_t s = slot(v, b);
  valid_ += !blk.valid[s];
  blk.valid[s] = beyond_rim ? 2 : 1;
  blk.d[s] = distance;
}

bool DistanceVolume::beyond_rim(const glm::ivec3& v) const {
  if (!inside(v)) return false;
  const glm::ivec3 b = block_of(v);
  const auto it = blocks_.find(key(b));
  return it != blocks_.end() && it->second.valid[slot(v, b)] == 2;
}

void DistanceVolume::touch_block(const glm::ivec3& v) { blocks_.try_emplace(key(block_of(v))); }

std::vector<glm::ivec3> DistanceVolume::blocks() const {
  std::vector<glm::ivec3> out;
  out.reserve(blocks_.size());
  for (const auto& [k, b] : blocks_) {
    const auto un = [](std::uint64_t x) {
      const std::int32_t v = std::int32_t(x & 0x1fffff);
      return (v & 0x100000) ? v - 0x200000 : v;
    };
    out.push_back(glm::ivec3(un(k >> 42), un(k >> 21), un(k)) * kBlock);
  }
  std::sort(out.begin(), out.end(), [](const glm::ivec3& a, const glm::ivec3& b) {
    return a.z != b.z ? a.z < b.z : a.y != b.y ? a.y < b.y : a.x < b.x;
  });
  return out;
}

std::size_t DistanceVolume::memory_bytes() const {
  std::size_t feature_bytes = 0;
  for (const auto& [k, v] : features_) feature_bytes += sizeof(k) + v.capacity() * sizeof(std::uint32_t) + 32;
  return blocks_.size() * (sizeof(Block) + 32) + feature_bytes + corners_.size() * 32 +
         (feature_segments.capacity() + boundary_segments.capacity()) * sizeof(std::array<glm::dvec3, 2>) +
         feature_corners.capacity() * sizeof(glm::dvec3);
}

std::span<const std::uint32_t> DistanceVolume::features_in_cell(const glm::ivec3& c) const {
  const auto it = features_.find(cell_key(c));
  return it == features_.end() ? std::span<const std::uint32_t>{} : std::span<const std::uint32_t>(it->second);
}

std::int32_t DistanceVolume::corner_in_cell(const glm::ivec3& c) const {
  const auto it = corners_.find(cell_key(c));
  return it == corners_.end() ? -1 : it->second;
}

void DistanceVolume::mark_feature(const glm::ivec3& c, std::uint32_t segment) {
  auto& v = features_[cell_key(c)];
  if (std::find(v.begin(), v.end(), segment) == v.end()) v.push_back(segment);
}

void DistanceVolume::mark_corner(const glm::ivec3& c, std::int32_t corner) { corners_.try_emplace(cell_key(c), corner); }

}  // namespace tessera::fe
