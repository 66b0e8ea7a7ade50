// Quads with a straight corner (quad_adjust.hpp): three corners in a row along a crease or the rim,
// which no node move opens without moving the line. The two triangles from that corner each
// take part of its 180 degrees.
#include <algorithm>
#include <cmath>

#include "tessera/fe/quality/quality_metrics.hpp"
#include "tessera/fe/remesh/quad_adjust.hpp"

namespace tessera::fe {

namespace {

constexpr double kDegenerateDeg = 175;  // a quad corner beyond this is a triangle with a node on its edge
constexpr double kFloorDeg = 10;        // the split of a degenerate quad gives no sliver below this

// Degrees outside 30..150 of the element with these smallest and largest angles.
double out_of_range_by(double lo, double hi) { return std::max({0.0, 30 - lo, hi - 150}); }

double corner_deg(const glm::dvec3& prev, const glm::dvec3& at, const glm::dvec3& next) {
  const glm::dvec3 a = prev - at, b = next - at;
  const double la = glm::length(a), lb = glm::length(b);
  if (!(la > 0) || !(lb > 0)) return 0;
  return glm::degrees(std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0)));
}

}  // namespace

int split_flat_quads(QuadMesh& mesh, double flat_deg, double min_deg) {
  int split = 0;
  const std::size_t faces = mesh.faces.size();
  for (std::size_t f = 0; f < faces; ++f) {
    const auto q = mesh.faces[f];
    if (q[3] < 0) continue;
    const auto p = [&](int k) { return mesh.nodes[std::size_t(q[std::size_t((k + 4) % 4)])]; };
    int flat = -1;
    for (int k = 0; k < 4 && flat < 0; ++k)
      if (corner_deg(p(k - 1), p(k), p(k + 1)) > flat_deg) flat = k;
    if (flat < 0) continue;
    // Triangles (flat, flat+1, flat+2) and (flat+2, flat+3, flat): the diagonal from the flat corner.
    const ElementQuality a = tria_quality({p(flat), p(flat + 1), p(flat + 2)});
    const ElementQuality b = tria_quality({p(flat + 2), p(flat + 3), p(flat)});
    // Within min_deg..180 - min_deg, or (a corner of nearly 180 degrees being a triangle with a
    // node on its edge, which an FE solver cannot integrate) at least nearer 30..150 than the quad.
    const double worst = std::min(a.min_angle_deg, b.min_angle_deg), widest = std::max(a.max_angle_deg, b.max_angle_deg);
    const bool within = worst >= min_deg && widest <= 180 - min_deg;
    const ElementQuality whole = quad_quality({p(0), p(1), p(2), p(3)});
    const bool better = whole.max_angle_deg > kDegenerateDeg && worst >= kFloorDeg && out_of_range_by(worst, widest) < out_of_range_by(whole.min_angle_deg, whole.max_angle_deg);
    if (!within && !better) continue;
    const auto at = [&](int k) { return q[std::size_t((k + 4) % 4)]; };
    mesh.faces[f] = {at(flat), at(flat + 1), at(flat + 2), -1};
    mesh.faces.push_back({at(flat + 2), at(flat + 3), at(flat), -1});
    ++split;
  }
  return split;
}

}  // namespace tessera::fe
