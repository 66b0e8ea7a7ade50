// Quads whose diagonal lies on a feature line (quad_adjust.hpp): where a crease or a T-joint line
// runs diagonally through the grid, the dual mesh's nodes in the cells it crosses snap onto it in
// a staircase, and a quad of that staircase has the line as its diagonal: folded along it at a
// crease, and with no edge for the sheet standing on it at a T-joint.
#include <algorithm>

#include "segment_grid.hpp"
#include "tessera/fe/remesh/quad_adjust.hpp"

namespace tessera::fe {

int split_on_feature_diagonals(QuadMesh& mesh, std::span<const std::array<glm::dvec3, 2>> lines, double tolerance) {
  if (lines.empty()) return 0;
  const SegmentGrid grid(std::vector<std::array<glm::dvec3, 2>>(lines.begin(), lines.end()));
  const auto on_line = [&](const glm::dvec3& p) { return grid.closest(p, tolerance).has_value(); };  // a bounded search
  int split = 0;
  const std::size_t faces = mesh.faces.size();
  for (std::size_t f = 0; f < faces; ++f) {
    const auto q = mesh.faces[f];
    if (q[3] < 0) continue;
    for (int d = 0; d < 2; ++d) {
      const glm::dvec3 a = mesh.nodes[std::size_t(q[std::size_t(d)])], b = mesh.nodes[std::size_t(q[std::size_t(d + 2)])];
      // Along the line all the way (ends, middle and quarters), not across from one line to another.
      if (!on_line(a) || !on_line(b) || !on_line(0.5 * (a + b)) || !on_line(0.75 * a + 0.25 * b) || !on_line(0.25 * a + 0.75 * b)) continue;
      // The edges beside it must not lie on the line too (a sliver quad along it).
      const glm::dvec3 side = mesh.nodes[std::size_t(q[std::size_t(d + 1)])], other = mesh.nodes[std::size_t(q[std::size_t((d + 3) % 4)])];
      if (on_line(side) || on_line(other)) continue;
      mesh.faces[f] = {q[std::size_t(d)], q[std::size_t(d + 1)], q[std::size_t(d + 2)], -1};
      mesh.faces.push_back({q[std::size_t(d + 2)], q[std::size_t((d + 3) % 4)], q[std::size_t(d)], -1});
      ++split;
      break;
    }
  }
  return split;
}

}  // namespace tessera::fe
