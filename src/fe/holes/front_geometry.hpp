#pragma once
// Small geometric helpers shared by the advancing front's files (private to src/fe/holes).
#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/glm.hpp>

#include "front.hpp"

namespace tessera::fe::front {

inline constexpr double kPi = std::numbers::pi;

inline glm::dvec3 unit(const glm::dvec3& v, const glm::dvec3& fallback = glm::dvec3(0, 0, 1)) {
  const double l = glm::length(v);
  return l > 1e-300 && std::isfinite(l) ? v / l : fallback;
}

inline glm::dvec3 rotate(const glm::dvec3& v, const glm::dvec3& k, double a) {  // Rodrigues, k unit
  return v * std::cos(a) + glm::cross(k, v) * std::sin(a) + k * glm::dot(k, v) * (1 - std::cos(a));
}

// Eq. 2.11: weight of the front edge i steps away.
inline double support_weight(int i) { return std::exp(-0.5 * i) / std::sqrt(2 * kPi); }

inline double min_angle_deg(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  auto ang = [](const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& r) {
    const glm::dvec3 u = q - p, v = r - p;
    const double d = glm::length(u) * glm::length(v);
    return d > 0 ? std::acos(std::clamp(glm::dot(u, v) / d, -1.0, 1.0)) : 0.0;
  };
  return std::min({ang(a, b, c), ang(b, c, a), ang(c, a, b)}) * 180 / kPi;
}

inline double segment_distance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 d = b - a;
  const double l2 = glm::dot(d, d);
  const double t = l2 > 0 ? std::clamp(glm::dot(p - a, d) / l2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * d));
}

inline std::size_t prev_of(const Cycle& c, std::size_t k) { return (k + c.size() - 1) % c.size(); }
inline std::size_t next_of(const Cycle& c, std::size_t k) { return (k + 1) % c.size(); }

}  // namespace tessera::fe::front
