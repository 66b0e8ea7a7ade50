#pragma once
// Axis-aligned bounding box in world units.
#include <glm/glm.hpp>
#include <limits>

namespace tessera {

struct Bounds {
  glm::dvec3 lo{std::numeric_limits<double>::infinity()};
  glm::dvec3 hi{-std::numeric_limits<double>::infinity()};

  bool empty() const { return !(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z); }
  void add(const glm::dvec3& p) { lo = glm::min(lo, p); hi = glm::max(hi, p); }
  void add(const Bounds& b) { if (!b.empty()) { add(b.lo); add(b.hi); } }
  glm::dvec3 center() const { return 0.5 * (lo + hi); }
  glm::dvec3 size() const { return empty() ? glm::dvec3(0) : hi - lo; }
  double radius() const { return empty() ? 0.0 : 0.5 * glm::length(hi - lo); }
};

}  // namespace tessera
