#include "tessera/mol/haptics/proxy_contact.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "mol/haptics/plane_qp.hpp"

namespace tessera::mol::haptics {

namespace {
// Surface pieces a little beyond the reach of a move still get a plane: the cost is nil and it
// keeps a piece just out of reach from appearing between two iterations.
constexpr double reach_margin = 0.1;  // Å
// On the SES, a proxy nearer the surface than this slides along its tangent plane; farther out it
// advances by its clearance (sphere tracing, safe because the distance is a lower bound).
constexpr double contact_band = 0.05;  // Å
constexpr double still = 1e-9;         // Å: a move shorter than this ends the iterations
// On curved non-convex surfaces the re-linearisation converges geometrically; a picometre-scale
// remainder is far below what a hand feels and the next servo step continues from there.
constexpr double settle = 1e-6;  // Å
constexpr std::size_t max_constraints = 16;
constexpr int max_free_moves = 64;  // sphere-tracing advances per move on the SES
constexpr double reset_search = 4.0;  // Å: how deep a reset() proxy is looked for the way out
}  // namespace

ProxyContact::ProxyContact(const ContactSurface& surface, const HapticContactParams& contact, const HapticChargeParams& charge)
    : surface_(&surface), contact_(contact), charge_(charge) {
  laws_.reserve(8);
}

void ProxyContact::set_atom_elements(std::span<const std::uint8_t> elements) { elements_.assign(elements.begin(), elements.end()); }
void ProxyContact::set_atom_charges(std::span<const double> charges) { charges_.assign(charges.begin(), charges.end()); }

void ProxyContact::reset(const glm::dvec3& position) {
  proxy_ = position;
  check_outside_ = true;
  was_in_contact_ = false;
  sliding_ = false;
}

glm::dvec3 ProxyContact::move(const glm::dvec3& from, const glm::dvec3& goal) const {
  return surface_->conservative_planes() ? move_convex(from, goal) : move_general(from, goal);
}

// Union of convex pieces: every tangent plane bounds a half-space free of its piece, so the QP over
// all planes in reach is a convex region of free space around the proxy; each iteration moves to
// its answer and re-linearises there (Salisbury & Tarr), which follows the curvature of the atoms.
glm::dvec3 ProxyContact::move_convex(const glm::dvec3& from, const glm::dvec3& goal) const {
  const double r = contact_.proxy_radius;
  std::array<SurfacePoint, max_constraints> found;
  std::array<Plane, max_constraints> planes;
  glm::dvec3 x = from;
  for (int it = 0; it < std::max(1, contact_.iterations); ++it) {
    const double reach = glm::length(goal - x) + r + reach_margin;
    const ConstraintQuery q = surface_->constraints(x, reach, found);
    for (std::size_t i = 0; i < q.count; ++i) planes[i] = {found[i].normal, glm::dot(found[i].normal, found[i].point) + r};
    glm::dvec3 y = closest_feasible(x, goal, std::span<const Plane>(planes.data(), q.count));
    // Pieces not seen (beyond reach, or beyond the buffer) are at least complete_within away.
    const double limit = q.complete_within - r, len = glm::length(y - x);
    if (len > limit) y = x + (y - x) * (std::max(0.0, limit) / len);
    if (glm::length(y - x) < still) return y;
    x = y;
  }
  return x;
}

// Surfaces with concave patches (the SES): the tangent plane is no safe bound far from its point,
// so the proxy slides in short steps (max_step) and is put back on the surface after each; in
// free space it advances by its clearance, which the distance (a lower bound) makes safe.
glm::dvec3 ProxyContact::move_general(const glm::dvec3& from, const glm::dvec3& goal) const {
  const double r = contact_.proxy_radius;
  const double max_step = std::max(1e-3, contact_.max_step);
  glm::dvec3 x = from;
  SurfacePoint c;
  bool have_c = false;  // c is already the nearest point to x (from the last re-projection)
  // The search is capped: the SES query cost grows with the atoms in reach. Nothing within the cap
  // means the proxy may advance by it, and the cap doubles, so a jump across free space costs a
  // few queries; free advances have their own budget, iterations count the sliding moves.
  double cap = 2.0 * max_step;
  for (int it = 0, free_moves = 0; it < std::max(1, contact_.iterations) && free_moves < max_free_moves;) {
    const double to_goal = glm::length(goal - x);
    if (to_goal < still) return goal;
    if (!have_c) {
      const double search = std::min(to_goal, cap) + r + reach_margin;
      if (!closest(x, search, c)) {
        if (to_goal + r + reach_margin <= search) return goal;  // nothing in reach
        x += (goal - x) * ((search - r) / to_goal);
        cap *= 2.0, ++free_moves;
        continue;
      }
    }
    have_c = false;
    const double clearance = c.distance - r;
    if (clearance >= to_goal) return goal;
    if (clearance > contact_band) {
      x += (goal - x) * (clearance / to_goal);
      ++free_moves;
      continue;
    }
    ++it;
    const Plane plane{c.normal, glm::dot(c.normal, c.point) + r};
    glm::dvec3 y = closest_feasible(x, goal, std::span<const Plane>(&plane, 1));
    const double len = glm::length(y - x);
    if (len > max_step) y = x + (y - x) * (max_step / len);
    // y is within max_step of a proxy near the surface, so the search finds the surface unless
    // y is clear of it; the nearest point then is on the patch the proxy slid along.
    // When the plane held it, the proxy belongs on the surface: put it back from either side
    // (in from a lift-off over a convex patch, out of a concave one); when the goal lay clear of
    // the plane the proxy is leaving and only a penetration is undone.
    const bool held = glm::dot(plane.n, y) - plane.b < 1e-12;
    if (closest(y, max_step + r + contact_band + reach_margin, c)) {
      have_c = true;
      if (c.distance < r || (held && c.distance - r < contact_band)) {
        // Along the normal the nearest point stays the same (exact inside the solid).
        y = c.point + r * c.normal;
        c.distance = r;
      }
    }
    if (glm::length(y - x) < settle) return y;
    x = y;
  }
  return x;
}

bool ProxyContact::closest(const glm::dvec3& x, double search_radius, SurfacePoint& out) const {
  // The servo asks the same point twice in a row often (the proxy put on the surface at the end
  // of one step is where the next step's move starts; without friction the contact point is the
  // held proxy): one remembered answer saves an SES query each time.
  if (cache_valid_ && x == cache_x_) {
    if (cache_found_ && std::abs(cache_point_.distance) <= search_radius) {
      out = cache_point_;
      return true;
    }
    if (!cache_found_ && search_radius <= cache_radius_) return false;
  }
  cache_found_ = surface_->closest(x, search_radius, cache_point_);
  cache_x_ = x, cache_radius_ = search_radius, cache_valid_ = true;
  if (cache_found_) out = cache_point_;
  return cache_found_;
}

FrictionPair ProxyContact::friction_at(std::uint32_t atom, bool opposite_charge) const {
  const int z = atom < elements_.size() ? elements_[atom] : 0;
  FrictionPair f = element_friction(contact_, z);
  double scale = std::max(0.0, contact_.friction_scale);
  if (opposite_charge) scale *= std::max(1.0, charge_.stickiness);
  for (const auto& law : laws_) {
    if (law.channel() == PropertyChannel::friction) {
      f.static_mu += law.amount(atom), f.dynamic_mu += law.amount(atom);
    } else if (law.channel() == PropertyChannel::stickiness) {
      scale *= std::max(0.0, 1.0 + law.amount(atom));
    }
  }
  f.static_mu = std::max(0.0, f.static_mu * scale);
  f.dynamic_mu = std::clamp(f.dynamic_mu * scale, 0.0, f.static_mu);  // sliding never grips harder than stiction
  return f;
}

ContactSample ProxyContact::step(const glm::dvec3& device) {
  ContactSample s;
  s.device = device;
  if (!std::isfinite(device.x) || !std::isfinite(device.y) || !std::isfinite(device.z)) {
    // A bad sample (a glitching driver) must not poison the proxy: hold it, push nothing.
    s.proxy = proxy_;
    s.force = glm::dvec3(0.0);
    return s;
  }
  const double r = contact_.proxy_radius;
  if (check_outside_) {
    // Only reset() can put the proxy inside (a move never enters): push it out along the normal,
    // a few times for overlapping atoms. Deeper than the search, it is left where it is.
    check_outside_ = false;
    SurfacePoint p;
    for (int i = 0; i < 8 && closest(proxy_, r + reset_search, p) && p.distance < r; ++i) proxy_ = p.point + r * p.normal;
  }
  const glm::dvec3 frictionless = move(proxy_, device);
  s.in_contact = glm::length(frictionless - device) > still;
  bool catching_up = false;

  SurfacePoint c;
  bool have_surface = false;
  if (s.in_contact) {
    have_surface = closest(frictionless, r + contact_band + reach_margin, c);
    if (!have_surface || c.distance - r > contact_band) {
      // Still crossing free space towards a far jump of the device (the move's budget ran out):
      // no surface holds the proxy, so no spring force; the next steps catch up.
      s.in_contact = false;
      catching_up = true;
      have_surface = false;
    }
  }
  if (!s.in_contact && charge_.cursor_charge != 0.0) {
    // Free: the charge law still acts within its range of the surface.
    have_surface = closest(device, r + std::max(0.0, charge_.range), c);
  }
  if (have_surface) s.normal = c.normal, s.atom = c.atom;
  const double q_atom = s.atom < charges_.size() ? charges_[s.atom] : 0.0;
  const double q_product = q_atom * charge_.cursor_charge;

  glm::dvec3 x = frictionless;
  if (s.in_contact && was_in_contact_ && contact_.friction) {
    // Friction cone at the previous proxy (Salisbury et al. 1995): its spring force splits into
    // the normal part k·depth (device held back) and the tangential part k·lag.
    const FrictionPair f = friction_at(s.atom, q_product < 0.0);
    const double depth = glm::length(frictionless - device);
    const double lag = glm::length(proxy_ - frictionless);
    // Once sliding, the proxy keeps to the dynamic cone until it falls inside it (the device slows
    // or stops); only a sticking proxy needs the static cone broken. Otherwise every step of a
    // steady slide would re-stick, the proxy lagging at mu_d being inside the mu_s cone.
    const double cone = sliding_ ? f.dynamic_mu : f.static_mu;
    if (lag <= cone * depth * (1.0 + 1e-12)) {
      x = proxy_;
      s.sticking = true;
    } else {
      // Sliding: the proxy trails the frictionless point so that tangential / normal = mu_d.
      const glm::dvec3 goal = frictionless + (proxy_ - frictionless) * (f.dynamic_mu * depth / lag);
      x = move(frictionless, goal);
    }
  }

  if (s.in_contact) {
    // The friction move trails along a chord, and the convex iterations end a hair off curved
    // atoms: put the held proxy on the surface. Moving by the (lower-bound) distance along the
    // normal stays inside a ball free of the solid, so this cannot cross anything.
    SurfacePoint on;
    const double reach = std::max(contact_band, 2.0 * contact_.max_step);
    if (closest(x, r + reach, on) && std::abs(on.distance - r) < reach) {
      x = on.point + r * on.normal;
      s.normal = on.normal, s.atom = on.atom;
    }
  }

  double k = std::max(0.0, contact_.stiffness);
  glm::dvec3 extra(0.0);
  for (const auto& law : laws_) {
    if (law.channel() == PropertyChannel::stiffness_scale) k *= std::max(0.0, 1.0 + law.amount(s.atom));
    else if (law.channel() == PropertyChannel::repulsion && s.in_contact) extra += law.amount(s.atom) * s.normal;
  }
  if (have_surface && q_product != 0.0) {
    const bool in_range = s.in_contact || c.distance - r <= charge_.range;
    if (in_range && q_product > 0.0) {
      extra += std::min(charge_.repulsion_gain * q_product, charge_.max_force) * s.normal;
    } else if (in_range && !s.in_contact && charge_.attraction_gain > 0.0) {
      extra -= std::min(charge_.attraction_gain * -q_product, charge_.max_force) * s.normal;
    }
  }

  sliding_ = s.in_contact && !s.sticking && was_in_contact_ && contact_.friction;
  s.proxy = x;
  s.depth = s.in_contact ? glm::length(frictionless - device) : 0.0;
  s.force = (catching_up ? glm::dvec3(0.0) : k * (x - device)) + extra;
  proxy_ = x;
  was_in_contact_ = s.in_contact;
  return s;
}

}  // namespace tessera::mol::haptics
