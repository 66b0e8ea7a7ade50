#include "spatial_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "tessera/core/spatial_grid.hpp"

namespace tessera::mol::detail {

UnionFind::UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), std::size_t(0)); }

std::size_t UnionFind::find(std::size_t a) {
  while (parent_[a] != a) a = parent_[a] = parent_[parent_[a]];
  return a;
}

bool UnionFind::unite(std::size_t a, std::size_t b) {
  a = find(a);
  b = find(b);
  if (a == b) return false;
  if (b < a) std::swap(a, b);
  parent_[b] = a;
  return true;
}

std::uint64_t cell_key(std::int64_t i, std::int64_t j, std::int64_t k) {
  constexpr std::uint64_t mask = (1u << 21) - 1;
  return (std::uint64_t(i) & mask) | ((std::uint64_t(j) & mask) << 21) | ((std::uint64_t(k) & mask) << 42);
}

std::vector<std::uint32_t> single_linkage(std::span<const glm::dvec3> points, double distance) {
  // core's grid is single precision: points relative to their box's centre, pairs searched a
  // little wider than `distance`, and each pair decided on the double distance, so the grouping is
  // the one of the double rule.
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const auto& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const glm::dvec3 mid = points.empty() ? glm::dvec3(0.0) : 0.5 * (lo + hi);
  std::vector<glm::vec3> local(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) local[i] = glm::vec3(points[i] - mid);
  const double extent = points.empty() ? 0.0 : glm::length(hi - lo);
  const double slack = 1e-5 * (distance + extent) + 1e-6;
  const SpatialGrid grid(local, float(std::max(distance, 1e-3)));
  UnionFind uf(points.size());
  grid.for_each_pair(float(distance + slack), [&](std::uint32_t i, std::uint32_t j, float) {
    if (glm::length(points[j] - points[i]) <= distance) uf.unite(i, j);
  });
  std::vector<std::uint32_t> label(points.size());
  std::vector<std::int64_t> id(points.size(), -1);
  std::uint32_t next = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::size_t r = uf.find(i);
    if (id[r] < 0) id[r] = next++;
    label[i] = std::uint32_t(id[r]);
  }
  return label;
}

SphereGrid::SphereGrid(std::span<const PathCluster> clusters, std::size_t begin, std::size_t end) {
  if (begin >= end) return;
  // Cells about the size of a typical sphere (90th percentile diameter), at least 1 Å.
  std::vector<double> r;
  for (std::size_t c = begin; c < end; ++c) r.push_back(clusters[c].radius);
  const std::size_t k = std::min(r.size() - 1, r.size() * 9 / 10);
  std::nth_element(r.begin(), r.begin() + std::ptrdiff_t(k), r.end());
  cell_ = std::max(1.0, 2.0 * r[k]);
  constexpr std::int64_t kMaxCells = 4096;
  for (std::size_t c = begin; c < end; ++c) {
    const glm::dvec3 lo = (clusters[c].centre - clusters[c].radius) / cell_;
    const glm::dvec3 hi = (clusters[c].centre + clusters[c].radius) / cell_;
    const std::int64_t i0 = std::int64_t(std::floor(lo.x)), i1 = std::int64_t(std::floor(hi.x));
    const std::int64_t j0 = std::int64_t(std::floor(lo.y)), j1 = std::int64_t(std::floor(hi.y));
    const std::int64_t k0 = std::int64_t(std::floor(lo.z)), k1 = std::int64_t(std::floor(hi.z));
    if ((i1 - i0 + 1) * (j1 - j0 + 1) * (k1 - k0 + 1) > kMaxCells) {
      large_.push_back(std::uint32_t(c));
      continue;
    }
    for (std::int64_t i = i0; i <= i1; ++i)
      for (std::int64_t j = j0; j <= j1; ++j)
        for (std::int64_t kk = k0; kk <= k1; ++kk) cells_[cell_key(i, j, kk)].push_back(std::uint32_t(c));
  }
}

std::uint64_t SphereGrid::key(const glm::dvec3& q) const {
  return cell_key(std::int64_t(std::floor(q.x / cell_)), std::int64_t(std::floor(q.y / cell_)), std::int64_t(std::floor(q.z / cell_)));
}

}  // namespace tessera::mol::detail
