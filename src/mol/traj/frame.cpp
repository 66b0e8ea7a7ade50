#include "tessera/mol/traj/frame.hpp"

#include "tessera/mol/structure/molecule.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

namespace tessera::mol {
namespace {
constexpr double kDeg = 180.0 / 3.14159265358979323846;

double angle_deg(const glm::dvec3& u, const glm::dvec3& v) {
  double c = glm::dot(u, v) / (glm::length(u) * glm::length(v));
  return std::acos(std::clamp(c, -1.0, 1.0)) * kDeg;
}
}  // namespace

glm::mat3 Box::matrix() const {
  const double a = lengths[0], b = lengths[1], c = lengths[2];
  const double al = angles_deg[0] / kDeg, be = angles_deg[1] / kDeg, ga = angles_deg[2] / kDeg;
  // a along x, b in the xy plane (the GROMACS/MDAnalysis triclinic_vectors convention).
  const double cg = std::abs(angles_deg[2] - 90.0) < 1e-6 ? 0.0 : std::cos(ga);
  const double sg = std::abs(angles_deg[2] - 90.0) < 1e-6 ? 1.0 : std::sin(ga);
  const double cb = std::abs(angles_deg[1] - 90.0) < 1e-6 ? 0.0 : std::cos(be);
  const double ca = std::abs(angles_deg[0] - 90.0) < 1e-6 ? 0.0 : std::cos(al);
  glm::dvec3 va(a, 0, 0), vb(b * cg, b * sg, 0);
  double cx = c * cb, cy = c * (ca - cb * cg) / sg;
  double cz2 = c * c - cx * cx - cy * cy;
  glm::dvec3 vc(cx, cy, cz2 > 0 ? std::sqrt(cz2) : 0.0);
  return glm::mat3(glm::vec3(va), glm::vec3(vb), glm::vec3(vc));
}

Box Box::from_vectors(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  Box box;
  glm::dvec3 da(a), db(b), dc(c);
  double la = glm::length(da), lb = glm::length(db), lc = glm::length(dc);
  if (!(la > 0) || !(lb > 0) || !(lc > 0)) return box;  // no cell
  box.present = true;
  box.lengths = {float(la), float(lb), float(lc)};
  box.angles_deg = {float(angle_deg(db, dc)), float(angle_deg(da, dc)), float(angle_deg(da, db))};
  return box;
}

void interpolate(const Frame& a, const Frame& b, float t, Frame& out) {
  const std::size_t n = std::min(a.positions.size(), b.positions.size());
  out.positions.resize(n);
  const float s = 1.0f - t;
  for (std::size_t i = 0; i < n; ++i) out.positions[i] = s * a.positions[i] + t * b.positions[i];
  out.box = a.box;
  if (a.box.present && b.box.present)
    for (int k = 0; k < 3; ++k) {
      out.box.lengths[k] = s * a.box.lengths[k] + t * b.box.lengths[k];
      out.box.angles_deg[k] = s * a.box.angles_deg[k] + t * b.box.angles_deg[k];
    }
  out.time_ps = double(s) * a.time_ps + double(t) * b.time_ps;
  out.step = t < 0.5f ? a.step : b.step;
  out.index = t < 0.5f ? a.index : b.index;
}

void make_whole(Frame& frame, std::span<const std::uint32_t> group_offsets) {
  if (!frame.box.present || group_offsets.size() < 2) return;
  const glm::dmat3 m(frame.box.matrix());
  const glm::dmat3 inv = glm::inverse(m);
  const std::size_t n = frame.positions.size();
  for (std::size_t g = 0; g + 1 < group_offsets.size(); ++g) {
    const std::size_t b = group_offsets[g], e = std::min<std::size_t>(group_offsets[g + 1], n);
    if (b >= e) continue;
    const glm::dvec3 p0(frame.positions[b]);
    for (std::size_t a = b + 1; a < e; ++a) {
      glm::dvec3 s = inv * (glm::dvec3(frame.positions[a]) - p0);
      glm::dvec3 shift(std::round(s.x), std::round(s.y), std::round(s.z));
      if (shift != glm::dvec3(0)) frame.positions[a] = glm::vec3(glm::dvec3(frame.positions[a]) - m * shift);
    }
  }
}

std::vector<std::uint32_t> residue_groups(const Molecule& mol) {
  std::vector<std::uint32_t> offsets;
  offsets.reserve(mol.residues.size() + 1);
  for (const Residue& r : mol.residues) offsets.push_back(r.first_atom);
  offsets.push_back(std::uint32_t(mol.atom_count()));
  return offsets;
}

}  // namespace tessera::mol
