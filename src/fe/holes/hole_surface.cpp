#include "tessera/fe/holes/hole_surface.hpp"

namespace tessera::fe {

HoleSurface::HoleSurface(const FeModel& model) : surface(shell_surface(model)) {
  bvh = std::make_unique<TriangleBvh>(surface.positions, surface.triangles);
  start_.assign(model.node_count() + 1, 0);
  double sum = 0;
  std::size_t edges = 0;
  for (std::size_t s = 0; s < model.shell_count(); ++s) {
    const auto c = model.shell_corners(s);
    const int n = model.shell_corner_count(s);
    for (int k = 0; k < n; ++k) {
      ++start_[std::size_t(c[k]) + 1];
      sum += glm::length(model.node_position(std::size_t(c[(k + 1) % n])) - model.node_position(std::size_t(c[k])));
    }
    edges += std::size_t(n);
  }
  mean_edge = edges ? sum / double(edges) : 0;
  for (std::size_t i = 1; i < start_.size(); ++i) start_[i] += start_[i - 1];
  shells_.resize(std::size_t(start_.back()));
  std::vector<std::int32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t s = 0; s < model.shell_count(); ++s) {
    const auto c = model.shell_corners(s);
    for (int k = 0; k < model.shell_corner_count(s); ++k) shells_[std::size_t(fill[std::size_t(c[k])]++)] = std::int32_t(s);
  }
}

std::vector<std::int32_t> HoleSurface::shells_with_edge(const FeModel& model, std::int32_t a, std::int32_t b) const {
  std::vector<std::int32_t> out;
  for (std::int32_t s : shells_of(a)) {
    const auto c = model.shell_corners(std::size_t(s));
    const int n = model.shell_corner_count(std::size_t(s));
    for (int k = 0; k < n; ++k)
      if ((c[k] == a && c[(k + 1) % n] == b) || (c[k] == b && c[(k + 1) % n] == a)) {
        out.push_back(s);
        break;
      }
  }
  return out;
}

int HoleSurface::edge_direction(const FeModel& model, std::int32_t a, std::int32_t b) const {
  for (std::int32_t s : shells_of(a)) {
    const auto c = model.shell_corners(std::size_t(s));
    const int n = model.shell_corner_count(std::size_t(s));
    for (int k = 0; k < n; ++k) {
      if (c[k] == a && c[(k + 1) % n] == b) return 1;
      if (c[k] == b && c[(k + 1) % n] == a) return -1;
    }
  }
  return 0;
}

}  // namespace tessera::fe
