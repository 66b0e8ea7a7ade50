#pragma once
// What every fill of one model needs and is built once: the shells as triangles with an Embree
// BVH (patch validation against the model), which shells use each node (the element beside a
// loop edge), and the mean shell edge length.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "tessera/core/triangle_bvh.hpp"
#include "tessera/fe/deviation/deviation.hpp"
#include "tessera/fe/model/model.hpp"

namespace tessera::fe {

struct HoleSurface {
  explicit HoleSurface(const FeModel& model);

  TriangleSurface surface;           // shell_surface(model): node-indexed triangles
  std::unique_ptr<TriangleBvh> bvh;  // over surface
  double mean_edge = 0;              // of the shells, model units

  std::span<const std::int32_t> shells_of(std::int32_t node) const {
    return {shells_.data() + start_[std::size_t(node)], shells_.data() + start_[std::size_t(node) + 1]};
  }
  /// The shells with edge a-b (either direction).
  std::vector<std::int32_t> shells_with_edge(const FeModel& model, std::int32_t a, std::int32_t b) const;
  /// +1 when some shell runs a -> b, -1 when one runs b -> a (first found), 0 when none has the edge.
  int edge_direction(const FeModel& model, std::int32_t a, std::int32_t b) const;

 private:
  std::vector<std::int32_t> start_, shells_;  // CSR node -> shells
};

}  // namespace tessera::fe
