#pragma once
// What the haptic proxy touches (docs/haptics.md "Surface feel"): a surface that answers,
// for a query point, the nearest surface point, its outward normal and signed distance, and the
// local constraints (tangent planes) the god-object solver (proxy_contact.hpp) moves against.
// Scene space, Å. Queries run on the 1 kHz servo thread: implementations never allocate or throw
// there, and may keep per-query scratch, so one surface object serves one querying thread.
#include <cstddef>
#include <cstdint>
#include <span>

#include <glm/glm.hpp>

namespace tessera::mol::haptics {

inline constexpr std::uint32_t no_atom = ~0u;

/// A point of the surface seen from a query point x.
struct SurfacePoint {
  double distance = 0.0;           // signed, Å: > 0 outside the solid; never larger than the truth
  glm::dvec3 point{0.0};           // nearest surface point (x = point + distance * normal)
  glm::dvec3 normal{0.0, 0.0, 1.0};  // outward unit normal there (away from the molecule)
  std::uint32_t atom = no_atom;    // atom whose vdW sphere is nearest `point`; no_atom for analytic surfaces
};

/// How much of the surface a constraints() call saw.
struct ConstraintQuery {
  std::size_t count = 0;        // constraints written to out
  double complete_within = 0.0;  // every piece of the surface closer than this to x is among them
};

class ContactSurface {
 public:
  virtual ~ContactSurface() = default;

  /// The nearest surface point when |signed distance| <= search_radius; false when the surface is
  /// farther than that (or x lies deeper inside than that).
  virtual bool closest(const glm::dvec3& x, double search_radius, SurfacePoint& out) const = 0;

  /// Local constraints for the proxy solver, nearest first: each is the tangent plane
  /// normal·(y − point) >= 0 of one surface piece within search_radius. Default: closest() alone,
  /// complete within search_radius (right for a surface of one convex piece).
  virtual ConstraintQuery constraints(const glm::dvec3& x, double search_radius, std::span<SurfacePoint> out) const;

  /// True when every constraint's half-space lies wholly outside the solid (the solid is a union
  /// of convex pieces and each plane supports its piece): the solver may then move straight to the
  /// answer of the linearised problem without tunnelling. False for the SES (its concave patches).
  virtual bool conservative_planes() const { return false; }
};

}  // namespace tessera::mol::haptics
