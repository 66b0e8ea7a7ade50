// Convex patches: the part of an atom's sphere the probe touches in one component, bounded by the
// contact arcs of its tori. docs/ses.md "Convex patches".
#include <cmath>

#include <glm/glm.hpp>

#include "mol/surface/ses_patches.hpp"

namespace tessera::mol::ses_detail {

double convex_patch(const ReducedSurface& rs, std::uint32_t atom, std::uint32_t component,
                    std::span<const CircleArc> arcs, const glm::dvec3& pole, const glm::dvec3& origin, SesConvexPatch& patch) {
  const glm::dvec4 a = rs.atoms[atom];
  const double r2 = a.w * a.w;
  RegionMeasure m;
  if (arcs.empty())
    m.area = 4 * M_PI;  // an isolated atom: the whole sphere, vector area 0
  else
    m = region_measure(arcs, pole);
  patch.atom = atom;
  patch.component = component;
  patch.area = r2 * m.area;
  // ν = n on the atom sphere: ∫ (x − o)·n dA = (c − o)·∫ n dA + r A.
  return glm::dot(glm::dvec3(a) - origin, r2 * m.vector_area) + a.w * patch.area;
}

}  // namespace tessera::mol::ses_detail
