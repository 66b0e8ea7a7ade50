#pragma once
// Private to the solvent filters: a periodic cell for wrapping, images and minimum-image vectors
// (triclinic through fractional coordinates, the 27 neighbour shifts searched for the shortest).
#include <glm/glm.hpp>

#include "tessera/mol/traj/frame.hpp"

namespace tessera::mol::detail {

struct FilterCell {
  glm::dmat3 cell{1.0}, inverse{1.0};
  glm::dvec3 lo{0.0}, hi{0.0};  // bounding box of the cell at the origin
  double min_width = 0.0;       // smallest distance between opposite faces, Å

  explicit FilterCell(const Box& box) : cell(glm::dmat3(box.matrix())), inverse(glm::inverse(cell)) {
    lo = glm::dvec3(1e300);
    hi = glm::dvec3(-1e300);
    for (int c = 0; c < 8; ++c) {
      const glm::dvec3 corner = cell * glm::dvec3(c & 1, (c >> 1) & 1, (c >> 2) & 1);
      lo = glm::min(lo, corner);
      hi = glm::max(hi, corner);
    }
    const double volume = std::abs(glm::determinant(cell));
    min_width = 1e300;
    for (int k = 0; k < 3; ++k) min_width = std::min(min_width, volume / glm::length(glm::cross(cell[(k + 1) % 3], cell[(k + 2) % 3])));
  }
  glm::dvec3 wrap(const glm::dvec3& p) const {
    glm::dvec3 f = inverse * p;
    f -= glm::floor(f);
    return cell * f;
  }
  /// The shortest vector among d + i a + j b + k c.
  glm::dvec3 minimum_image(const glm::dvec3& d) const {
    glm::dvec3 f = inverse * d;
    f -= glm::round(f);
    const glm::dvec3 base = cell * f;
    glm::dvec3 best = base;
    double best2 = glm::dot(base, base);
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j)
        for (int k = -1; k <= 1; ++k) {
          const glm::dvec3 q = base + cell * glm::dvec3(i, j, k);
          const double q2 = glm::dot(q, q);
          if (q2 < best2) best2 = q2, best = q;
        }
    return best;
  }
};

}  // namespace tessera::mol::detail
