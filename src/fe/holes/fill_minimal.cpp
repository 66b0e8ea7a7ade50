#include "tessera/fe/holes/fill_minimal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace tessera::fe {

namespace {

double angle_deg(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 u = a - p, v = b - p;
  const double c = glm::dot(u, v) / (glm::length(u) * glm::length(v));
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

}  // namespace

FillPatch fill_minimal(const FeModel& model, const BoundaryLoop& loop, const MinimalFillParams& params) {
  FillPatch out;
  const int n = int(loop.nodes.size());
  if (!loop.closed) return out.status = Status::error(StatusCode::invalid_input, "minimal fill: the loop is an open chain"), out;
  if (n < 3) return out.status = Status::error(StatusCode::invalid_input, "minimal fill: a loop of fewer than 3 nodes"), out;
  if (n > params.max_nodes)
    return out.status = Status::error(StatusCode::invalid_input, "minimal fill: " + std::to_string(n) + " nodes, more than max_nodes " +
                                                                     std::to_string(params.max_nodes)),
           out;
  {
    std::vector<std::int32_t> sorted = loop.nodes;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      return out.status = Status::error(StatusCode::invalid_input, "minimal fill: the loop passes a node twice (a figure eight)"), out;
  }
  std::vector<glm::dvec3> p(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) p[std::size_t(i)] = model.node_position(std::size_t(loop.nodes[std::size_t(i)]));
  auto cost = [&](int i, int m, int j) {
    const glm::dvec3 a = p[std::size_t(i)], b = p[std::size_t(m)], c = p[std::size_t(j)];
    const double area = 0.5 * glm::length(glm::cross(b - a, c - a));
    const double l2 = glm::dot(b - a, b - a) + glm::dot(c - b, c - b) + glm::dot(a - c, a - c);
    return area + params.edge_weight * l2;
  };
  // W[i][j]: the cheapest triangulation of the polygon i, i+1, ..., j; O[i][j]: its apex.
  const std::size_t N = std::size_t(n);
  std::vector<double> W(N * N, 0.0);
  std::vector<std::int32_t> O(N * N, -1);
  for (int len = 2; len < n; ++len)
    for (int i = 0; i + len < n; ++i) {
      const int j = i + len;
      double best = std::numeric_limits<double>::infinity();
      int arg = -1;
      for (int m = i + 1; m < j; ++m) {
        const double w = W[std::size_t(i) * N + std::size_t(m)] + W[std::size_t(m) * N + std::size_t(j)] + cost(i, m, j);
        if (w < best) best = w, arg = m;
      }
      W[std::size_t(i) * N + std::size_t(j)] = best;
      O[std::size_t(i) * N + std::size_t(j)] = arg;
    }
  const bool flip = loop.runs_with_shells;  // then the patch runs against the walk
  std::vector<std::array<int, 2>> stack{{0, n - 1}};
  out.min_angle_deg = 180;
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    if (j - i < 2) continue;
    const int m = O[std::size_t(i) * N + std::size_t(j)];
    std::array<std::int32_t, 3> t{loop.nodes[std::size_t(i)], loop.nodes[std::size_t(m)], loop.nodes[std::size_t(j)]};
    if (flip) std::swap(t[0], t[2]);
    out.triangles.push_back(t);
    const glm::dvec3 a = p[std::size_t(i)], b = p[std::size_t(m)], c = p[std::size_t(j)];
    out.area += 0.5 * glm::length(glm::cross(b - a, c - a));
    out.min_angle_deg = std::min({out.min_angle_deg, angle_deg(a, b, c), angle_deg(b, c, a), angle_deg(c, a, b)});
    const double l0 = glm::length(b - a), l1 = glm::length(c - b), l2 = glm::length(a - c);
    const double shortest = std::min({l0, l1, l2});
    out.max_edge_ratio = std::max(out.max_edge_ratio, shortest > 0 ? std::max({l0, l1, l2}) / shortest : std::numeric_limits<double>::infinity());
    stack.push_back({i, m});
    stack.push_back({m, j});
  }
  out.status = Status::success();
  return out;
}

}  // namespace tessera::fe
