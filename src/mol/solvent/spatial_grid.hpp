#pragma once
// Private to the pathline clustering and openings: union-find, single-linkage grouping of points
// (over core's SpatialGrid), and a grid of spheres for "which spheres contain this point".
#include <cstddef>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include <glm/vec3.hpp>

#include "tessera/mol/solvent/pathline_clusters.hpp"

namespace tessera::mol::detail {

/// Disjoint sets; the smaller index becomes the root, so groupings do not depend on the order
/// of the unions.
class UnionFind {
 public:
  explicit UnionFind(std::size_t n);
  std::size_t find(std::size_t a);
  bool unite(std::size_t a, std::size_t b);  // true when a and b were apart

 private:
  std::vector<std::size_t> parent_;
};

/// Groups of `points` linked by chains of distances ≤ `distance` (single linkage), numbered
/// 0.. in the order of each group's first point. Pairs come from core's SpatialGrid (cell size
/// `distance`): O(n) for spread points, not O(n²). Non-finite points stay alone.
std::vector<std::uint32_t> single_linkage(std::span<const glm::dvec3> points, double distance);

/// Spheres clusters[begin, end) binned into a uniform grid: visit(q, f) calls f(index) for
/// every sphere whose box covers q's cell (a superset of those containing q; each at most once).
class SphereGrid {
 public:
  SphereGrid() = default;
  SphereGrid(std::span<const PathCluster> clusters, std::size_t begin, std::size_t end);

  template <class F>
  void visit(const glm::dvec3& q, F&& f) const {
    for (std::uint32_t c : large_) f(c);
    if (cells_.empty()) return;
    const auto it = cells_.find(key(q));
    if (it != cells_.end())
      for (std::uint32_t c : it->second) f(c);
  }

 private:
  std::uint64_t key(const glm::dvec3& q) const;
  double cell_ = 1.0;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
  std::vector<std::uint32_t> large_;  // spheres spanning too many cells: tried for every point
};

/// Key of grid cell (i, j, k), 21 bits each (coordinates far out wrap: extra candidates only).
std::uint64_t cell_key(std::int64_t i, std::int64_t j, std::int64_t k);

}  // namespace tessera::mol::detail
