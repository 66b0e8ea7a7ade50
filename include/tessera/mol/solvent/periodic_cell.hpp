#pragma once
// A frame's periodic cell prepared once per frame for many minimum-image queries: the cell
// vectors, and the half of its narrowest width (any displacement shorter than that is its own
// unique minimum image, so the common case costs one reduction and no neighbour search).
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "tessera/mol/traj/frame.hpp"

namespace tessera::mol {

class PeriodicCell {
 public:
  PeriodicCell() = default;  // no cell: displacements are returned unchanged
  explicit PeriodicCell(const Box& box);

  bool present() const { return present_; }
  double half_width() const { return half_width_; }  // Å; 0 without a cell
  double min_width() const { return 2.0 * half_width_; }  // smallest distance between opposite faces, Å
  const glm::dvec3& lo() const { return lo_; }        // bounding box of the cell at the origin, Å
  const glm::dvec3& hi() const { return hi_; }
  /// p moved by whole cell vectors into the cell at the origin (fractional coordinates in [0, 1)).
  glm::dvec3 wrap(const glm::dvec3& p) const;
  const glm::dmat3& vectors() const { return m_; }    // columns a, b, c, Å
  /// Whole cell vectors removed column by column (c, b, a: exact fractional rounding for the
  /// lower-triangular GROMACS/MDAnalysis cell matrix).
  glm::dvec3 reduce(glm::dvec3 d) const {
    if (!present_) return d;
    for (int c = 2; c >= 0; --c) d -= nearest(d[c] * inv_diag_[c]) * m_[c];
    return d;
  }
  /// The shortest image of d (neighbour search only when the reduced d is longer than half_width).
  glm::dvec3 minimum_image(const glm::dvec3& d0) const {
    const glm::dvec3 d = reduce(d0);
    return present_ && d.x * d.x + d.y * d.y + d.z * d.z > half_width_ * half_width_ ? search(d) : d;
  }

 private:
  bool present_ = false;
  glm::dmat3 m_{1.0}, inverse_{1.0};
  glm::dvec3 lo_{0.0}, hi_{0.0};
  double half_width_ = 0.0;
  glm::dvec3 inv_diag_{0.0};  // 1 / m_[c][c]
  // Round half away from zero without a libm call (hot: once per molecule per frame).
  static double nearest(double x) { return double((long long)(x + (x >= 0.0 ? 0.5 : -0.5))); }
  glm::dvec3 search(const glm::dvec3& d) const;  // the shortest of the 27 neighbouring images
};

}  // namespace tessera::mol
