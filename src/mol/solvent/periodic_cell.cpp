#include "tessera/mol/solvent/periodic_cell.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace tessera::mol {

PeriodicCell::PeriodicCell(const Box& box) {
  if (!box.present) return;
  m_ = glm::dmat3(box.matrix());
  const double volume = std::abs(glm::dot(m_[0], glm::cross(m_[1], m_[2])));
  if (!(volume > 0.0)) return;  // a degenerate cell counts as none
  present_ = true;
  for (int c = 0; c < 3; ++c) inv_diag_[c] = m_[c][c] > 0.0 ? 1.0 / m_[c][c] : 0.0;
  inverse_ = glm::inverse(m_);
  lo_ = glm::dvec3(1e300);
  hi_ = glm::dvec3(-1e300);
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 corner = m_ * glm::dvec3(c & 1, (c >> 1) & 1, (c >> 2) & 1);
    lo_ = glm::min(lo_, corner);
    hi_ = glm::max(hi_, corner);
  }
  half_width_ = 0.5 * std::min({volume / glm::length(glm::cross(m_[1], m_[2])), volume / glm::length(glm::cross(m_[2], m_[0])),
                                volume / glm::length(glm::cross(m_[0], m_[1]))});
}

glm::dvec3 PeriodicCell::wrap(const glm::dvec3& p) const {
  if (!present_) return p;
  glm::dvec3 f = inverse_ * p;
  f -= glm::floor(f);
  return m_ * f;
}

glm::dvec3 PeriodicCell::search(const glm::dvec3& d) const {
  double best2 = glm::dot(d, d);
  glm::dvec3 best = d;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k) {
        const glm::dvec3 e = d + double(i) * m_[0] + double(j) * m_[1] + double(k) * m_[2];
        const double e2 = glm::dot(e, e);
        if (e2 < best2) best2 = e2, best = e;
      }
  return best;
}

}  // namespace tessera::mol
