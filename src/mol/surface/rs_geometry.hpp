#pragma once
// Geometry of the reduced surface (private to src/mol/surface): the probe-centre circle of two
// atoms (the torus spine), the arc of it a third atom blocks, the two probe positions touching
// three atoms, and the face key that names a face independently of which pair found it.
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>

#include <glm/glm.hpp>

namespace tessera::mol::rs {

/// An atom grown by the probe radius: probe centres touching it lie on this sphere.
struct Sphere {
  glm::dvec3 c{0.0};
  double s = 0;  // r_atom + r_probe
};

/// The circle of probe centres touching two spheres (eq. 3.2's torus; centre t, radius r_t).
/// Angles run right-handed about `axis` (a1 − a0), from u towards v = axis × u.
struct Circle {
  glm::dvec3 center{0.0}, axis{0.0}, u{0.0}, v{0.0};
  double radius = 0;
};

/// False when the spheres do not cut in a circle (apart, one inside the other, concentric) or the
/// circle is smaller than `min_radius`.
inline bool pair_circle(const Sphere& a, const Sphere& b, double min_radius, Circle& out) {
  const glm::dvec3 d = b.c - a.c;
  const double l2 = glm::dot(d, d);
  if (!(l2 > 0)) return false;
  const double l = std::sqrt(l2);
  const double x = 0.5 * (l2 + a.s * a.s - b.s * b.s) / l;  // along the axis from a
  const double r2 = a.s * a.s - x * x;
  if (!(r2 > min_radius * min_radius)) return false;
  out.axis = d / l;
  out.center = a.c + out.axis * x;
  out.radius = std::sqrt(r2);
  // The same basis as tests/support/rs_oracle.hpp; any right-handed one would do.
  out.u = glm::normalize(glm::cross(out.axis, std::abs(out.axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
  out.v = glm::cross(out.axis, out.u);
  return true;
}

/// A monotone stand-in for atan2(y, x) on [0, 4): sorting by it sorts by angle, no trigonometry.
/// Its slope is between 1/2 and 1 per radian, so a gap in it bounds the gap in radians.
inline double pseudo_angle(double x, double y) {
  if (y >= 0) return x >= 0 ? y / (x + y) : 1 - x / (y - x);
  return x < 0 ? 2 - y / (-x - y) : 3 + x / (x - y);
}
inline constexpr double pseudo_turn = 4.0;

/// The part of a circle inside a sphere (by more than `tol` somewhere): nothing, all of it, or the
/// open arc from `from` to `to` (unit vectors in the circle's (u, v) plane, exact radius).
struct BlockedArc {
  enum Kind : std::uint8_t { none, all, arc } kind = none;
  glm::dvec2 from{0.0}, to{0.0};
};

inline BlockedArc blocked_arc(const Circle& c, const Sphere& k, double tol) {
  const glm::dvec3 q = k.c - c.center;
  const double qa = glm::dot(q, c.axis), s = k.s - tol;
  // Without a square root first: (ρ ∓ R)² < h² with h² = s² − qa², ρ² = |q|² − qa².
  const double h2 = s * s - qa * qa;
  if (h2 <= 0 || s <= 0) return {};
  const double rho2 = std::max(0.0, glm::dot(q, q) - qa * qa), r2 = c.radius * c.radius, a = rho2 + r2 - h2;
  if (a >= 0 && a * a >= 4 * r2 * rho2) return {};   // nearest circle point outside
  if (a < 0 && a * a > 4 * r2 * rho2) return {BlockedArc::all};  // farthest circle point inside
  // The ends with the exact radius: at four atoms on one probe sphere the arcs meet, no gap.
  const double qu = glm::dot(q, c.u), qv = glm::dot(q, c.v), rho = std::sqrt(qu * qu + qv * qv), s2 = k.s * k.s;
  // |P(θ) − k|² = |q|² + R² − 2Rρ cos(θ − φ) < s².
  const double cos_a = (qa * qa + rho * rho + r2 - s2) / (2 * c.radius * rho);
  const double sin_a = std::sqrt(std::max(0.0, 1 - cos_a * cos_a));
  const double ex = qu / rho, ey = qv / rho;
  return {BlockedArc::arc, {ex * cos_a + ey * sin_a, ey * cos_a - ex * sin_a}, {ex * cos_a - ey * sin_a, ey * cos_a + ex * sin_a}};
}

/// Whether blocked_arc(c, k, tol) is not `none`, without its square roots.
inline bool blocks_some(const Circle& c, const Sphere& k, double tol) {
  const glm::dvec3 q = k.c - c.center;
  const double qa = glm::dot(q, c.axis), s = k.s - tol;
  const double h2 = s * s - qa * qa;
  if (h2 <= 0 || s <= 0) return false;
  const double rho2 = std::max(0.0, glm::dot(q, q) - qa * qa), r2 = c.radius * c.radius, a = rho2 + r2 - h2;
  return !(a >= 0 && a * a >= 4 * r2 * rho2);
}

/// The two probe centres touching three spheres: `up` on the side of (c1 − c0) × (c2 − c0).
/// False for (near) collinear centres or when the three spheres have no common point.
inline bool triple_probes(const Sphere& a0, const Sphere& a1, const Sphere& a2, glm::dvec3& up, glm::dvec3& down) {
  const glm::dvec3 e1 = a1.c - a0.c, e2 = a2.c - a0.c, n = glm::cross(e1, e2);
  const double nn = glm::dot(n, n), g11 = glm::dot(e1, e1), g12 = glm::dot(e1, e2), g22 = glm::dot(e2, e2);
  if (!(nn > 1e-18 * g11 * g22)) return false;
  // b − c0 = x e1 + y e2 with 2 e_k·(b − c0) = |e_k|² + s0² − s_k².
  const double r1 = 0.5 * (g11 + a0.s * a0.s - a1.s * a1.s), r2 = 0.5 * (g22 + a0.s * a0.s - a2.s * a2.s);
  const double det = g11 * g22 - g12 * g12, x = (r1 * g22 - r2 * g12) / det, y = (r2 * g11 - r1 * g12) / det;
  const glm::dvec3 b = a0.c + x * e1 + y * e2;
  const double h2 = a0.s * a0.s - glm::dot(b - a0.c, b - a0.c);
  if (!(h2 >= 0)) return false;
  const glm::dvec3 off = n * (std::sqrt(h2) / std::sqrt(nn));
  up = b + off;
  down = b - off;
  return true;
}

/// A face named by its atoms, sorted, and the side of their plane its probe is on (0: the side of
/// (a1 − a0) × (a2 − a0) for the sorted atoms). The same from whichever pair finds it.
struct FaceKey {
  std::array<std::uint32_t, 3> atoms{};
  std::uint32_t side = 0;
  bool operator==(const FaceKey&) const = default;
  auto operator<=>(const FaceKey&) const = default;
};

struct FaceKeyHash {
  std::size_t operator()(const FaceKey& k) const {
    std::uint64_t h = (std::uint64_t(k.atoms[0]) << 32 | k.atoms[1]) * 0x9E3779B97F4A7C15ull;
    h ^= (std::uint64_t(k.atoms[2]) << 1 | k.side) + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
    return std::size_t(h ^ (h >> 29));
  }
};

/// The key of the face whose atoms, in this order, run counter-clockwise seen from its probe.
inline FaceKey oriented_key(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  // Sorting network counting swaps: an odd permutation puts the probe on the other side.
  std::uint32_t side = 0;
  if (a > b) std::swap(a, b), side ^= 1;
  if (b > c) std::swap(b, c), side ^= 1;
  if (a > b) std::swap(a, b), side ^= 1;
  return {{a, b, c}, side};
}

/// The counter-clockwise order of a key's atoms (side 0: sorted; 1: the last two swapped).
inline std::array<std::uint32_t, 3> oriented_atoms(const FaceKey& k) {
  return k.side ? std::array<std::uint32_t, 3>{k.atoms[0], k.atoms[2], k.atoms[1]} : k.atoms;
}

inline std::uint64_t pair_code(std::uint32_t i, std::uint32_t j) { return std::uint64_t(std::min(i, j)) << 32 | std::max(i, j); }

}  // namespace tessera::mol::rs
