#pragma once
// God-object / virtual-proxy contact (Zilles & Salisbury 1995; Ruspini et al. 1997; for implicit
// surfaces Salisbury & Tarr 1997), with the friction cone of Salisbury et al. 1995 and the
// surface-property laws of thesis §3.5.2 (friction by atom type, charge sticky / repel, any
// per-atom value). docs/haptics.md "Surface feel".
//
// The proxy is a point (or a sphere of proxy_radius) that the device drags but the surface stops:
// each step it moves from where it was towards the device, constrained to stay on or outside the
// surface, and the device feels the spring force = stiffness × (proxy − device). Because it moves
// from its previous position and never across a constraint, it cannot tunnel through a thin sheet
// or come out on the far side of a deep push.
//
// Servo-thread code: step() never allocates (all buffers are sized by the constructor or the
// set_* calls) and never throws. Not thread-safe; one ProxyContact per servo loop.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/mol/haptics/contact_params.hpp"
#include "tessera/mol/haptics/contact_surface.hpp"
#include "tessera/mol/haptics/property_force_law.hpp"

namespace tessera::mol::haptics {

struct ContactSample {
  glm::dvec3 proxy{0.0};   // Å
  glm::dvec3 device{0.0};  // Å
  glm::dvec3 force{0.0};   // N: spring plus charge and property forces, on the device
  glm::dvec3 normal{0.0, 0.0, 1.0};  // outward surface normal at the contact (or the nearest surface)
  std::uint32_t atom = no_atom;      // atom under the proxy (its vdW sphere is nearest the contact)
  double depth = 0.0;      // Å: |proxy − device| while in contact, else 0
  bool in_contact = false; // the surface holds the proxy back from the device
  bool sticking = false;   // friction holds the proxy in place this step
};

class ProxyContact {
 public:
  /// The surface must outlive the ProxyContact.
  explicit ProxyContact(const ContactSurface& surface, const HapticContactParams& contact = {},
                        const HapticChargeParams& charge = {});

  void set_params(const HapticContactParams& contact) { contact_ = contact; }
  void set_charge_params(const HapticChargeParams& charge) { charge_ = charge; }
  /// Atomic numbers per atom (friction by element); empty = every atom is "other". Copied.
  void set_atom_elements(std::span<const std::uint8_t> elements);
  /// Partial charges per atom, e (the charge law). Copied.
  void set_atom_charges(std::span<const double> charges);
  /// Adds a per-atom property law; all laws act together.
  void add_property_law(PropertyForceLaw law) { laws_.push_back(std::move(law)); }
  void clear_property_laws() { laws_.clear(); }

  /// Places the proxy (and forgets stiction), e.g. on the device position when haptics start.
  /// It should be outside the surface; if it is inside (up to 4 Å deep), the next step first
  /// pushes it out along the normal.
  void reset(const glm::dvec3& position);
  ContactSample step(const glm::dvec3& device);

  const glm::dvec3& proxy() const { return proxy_; }
  const HapticContactParams& params() const { return contact_; }

 private:
  glm::dvec3 move(const glm::dvec3& from, const glm::dvec3& goal) const;
  glm::dvec3 move_convex(const glm::dvec3& from, const glm::dvec3& goal) const;
  glm::dvec3 move_general(const glm::dvec3& from, const glm::dvec3& goal) const;
  FrictionPair friction_at(std::uint32_t atom, bool opposite_charge) const;
  /// surface_->closest with a one-entry memory of the last point asked.
  bool closest(const glm::dvec3& x, double search_radius, SurfacePoint& out) const;

  const ContactSurface* surface_;
  HapticContactParams contact_;
  HapticChargeParams charge_;
  std::vector<std::uint8_t> elements_;
  std::vector<double> charges_;
  std::vector<PropertyForceLaw> laws_;
  glm::dvec3 proxy_{0.0};
  bool was_in_contact_ = false;
  bool sliding_ = false;  // last step slid: the dynamic cone holds until the proxy falls inside it
  bool check_outside_ = true;  // reset() was called: the proxy may be inside
  mutable glm::dvec3 cache_x_{0.0};
  mutable SurfacePoint cache_point_;
  mutable double cache_radius_ = 0.0;
  mutable bool cache_valid_ = false, cache_found_ = false;
};

}  // namespace tessera::mol::haptics
