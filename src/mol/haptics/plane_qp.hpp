#pragma once
// The god-object's linearised problem: the point nearest `goal` among those satisfying every
// plane constraint n·y >= b, reached from a feasible `start` by a primal active-set method
// (at most three planes active at once in 3D, solved exactly). Every point of the path start → result
// is feasible, which is what keeps the proxy from crossing a constraint. Never allocates.
#include <span>

#include <glm/glm.hpp>

namespace tessera::mol::haptics {

struct Plane {
  glm::dvec3 n{0.0, 0.0, 1.0};  // unit
  double b = 0.0;
};

/// If start violates a plane, the answer is pushed onto it (the proxy is pushed out).
glm::dvec3 closest_feasible(const glm::dvec3& start, const glm::dvec3& goal, std::span<const Plane> planes);

}  // namespace tessera::mol::haptics
