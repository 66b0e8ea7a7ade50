// Friction cone (stick below mu_s, slide at mu_d), friction by element, the charge law and the
// per-atom property laws, on a plane and on one large atom (locally a plane under the proxy).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tessera/mol/haptics/analytic_surface.hpp"
#include "tessera/mol/haptics/proxy_contact.hpp"
#include "tessera/mol/haptics/sphere_union_surface.hpp"

using namespace tessera::mol::haptics;

namespace {
HapticContactParams with_friction(double mu_s, double mu_d, double k = 1.0) {
  HapticContactParams p;
  p.stiffness = k;
  p.mu_s_other = mu_s, p.mu_d_other = mu_d;
  p.mu_s_carbon = mu_s, p.mu_d_carbon = mu_d;
  return p;
}
double tangential_ratio(const ContactSample& s) {
  const double fn = glm::dot(s.force, s.normal);
  return glm::length(s.force - fn * s.normal) / fn;
}
}  // namespace

TEST(HapticFriction, SticksBelowStaticAndSlidesAtTheDynamicRatio) {
  const PlaneSurface plane({0, 0, 0}, {0, 0, 1});
  ProxyContact contact(plane, with_friction(0.5, 0.3, 2.0));
  contact.reset({0, 0, 1});
  ContactSample s = contact.step({0, 0, -1});  // depth 1, first touch
  ASSERT_TRUE(s.in_contact);
  s = contact.step({0.45, 0, -1});  // tangential / normal = 0.45 < mu_s
  EXPECT_TRUE(s.sticking);
  EXPECT_EQ(s.proxy, glm::dvec3(0, 0, 0));
  EXPECT_NEAR(tangential_ratio(s), 0.45, 1e-12);
  s = contact.step({0.6, 0, -1});  // 0.6 > mu_s: breaks free and trails at mu_d
  EXPECT_FALSE(s.sticking);
  EXPECT_NEAR(s.proxy.x, 0.6 - 0.3, 1e-12);
  EXPECT_NEAR(tangential_ratio(s), 0.3, 1e-12);
  for (int i = 1; i <= 50; ++i) {  // a steady slide stays on the dynamic cone
    s = contact.step({0.6 + 0.02 * i, 0.01 * i, -1});
    ASSERT_FALSE(s.sticking) << i;
    ASSERT_NEAR(tangential_ratio(s), 0.3, 1e-9) << i;
    ASSERT_NEAR(s.force.z, 2.0, 1e-12) << i;
    ASSERT_NEAR(s.proxy.z, 0.0, 1e-12) << i;
  }
  const glm::dvec3 held = s.proxy;
  s = contact.step(s.device);  // the hand stops: the proxy sticks where it is
  EXPECT_TRUE(s.sticking);
  EXPECT_EQ(s.proxy, held);
}

TEST(HapticFriction, FrictionOffSlidesFreely) {
  const PlaneSurface plane({0, 0, 0}, {0, 0, 1});
  HapticContactParams p = with_friction(0.5, 0.3);
  p.friction = false;
  ProxyContact contact(plane, p);
  contact.reset({0, 0, 1});
  contact.step({0, 0, -1});
  const ContactSample s = contact.step({0.45, 0, -1});
  EXPECT_FALSE(s.sticking);
  EXPECT_NEAR(s.proxy.x, 0.45, 1e-12);
}

namespace {
// One atom of radius 500 Å: under the proxy it is a plane to 1e-3 Å over the 1 Å moved here.
const std::vector<glm::dvec4> big_atom{{0, 0, -500, 500}};

ContactSample press_and_pull(const ContactSurface& surface, HapticContactParams p, std::uint8_t element,
                             HapticChargeParams charge = {}, std::vector<double> charges = {}, double pull = 0.5) {
  ProxyContact contact(surface, p, charge);
  const std::vector<std::uint8_t> elements{element};
  contact.set_atom_elements(elements);
  contact.set_atom_charges(charges);
  contact.reset({0, 0, 1});
  contact.step({0, 0, -1});
  return contact.step({pull, 0, -1});
}
}  // namespace

TEST(HapticFriction, FrictionFollowsTheElementOfTheAtomTouched) {
  const SphereUnionSurface vdw(big_atom);
  HapticContactParams p;  // defaults: O 0.70 / 0.47, C 0.30 / 0.20
  const ContactSample on_oxygen = press_and_pull(vdw, p, 8);
  const ContactSample on_carbon = press_and_pull(vdw, p, 6);
  EXPECT_EQ(on_oxygen.atom, 0u);
  EXPECT_TRUE(on_oxygen.sticking);
  EXPECT_FALSE(on_carbon.sticking);
  EXPECT_NEAR(tangential_ratio(on_carbon), 0.20, 2e-3);
  EXPECT_EQ(element_friction(p, 8).static_mu, 0.70);
  EXPECT_EQ(element_friction(p, 26).static_mu, p.mu_s_other);
}

TEST(HapticCharge, SameSignRepelsAlongTheNormalWithTheStatedMagnitude) {
  const SphereUnionSurface vdw(big_atom);
  HapticContactParams p;
  p.stiffness = 0.5;
  p.friction = false;
  HapticChargeParams q;
  q.cursor_charge = 1.0;
  q.repulsion_gain = 0.8;
  const std::vector<double> charge{0.5};
  const ContactSample s = press_and_pull(vdw, p, 6, q, charge, 0.0);
  EXPECT_NEAR(s.force.z, 0.5 * 1.0 + 0.8 * 0.5, 1e-9);  // spring + gain |q_a q_c|
  // Clamped at max_force.
  q.max_force = 0.1;
  EXPECT_NEAR(press_and_pull(vdw, p, 6, q, charge, 0.0).force.z, 0.5 + 0.1, 1e-9);
  // Zero cursor charge: the spring alone.
  q.cursor_charge = 0.0;
  EXPECT_NEAR(press_and_pull(vdw, p, 6, q, charge, 0.0).force.z, 0.5, 1e-9);

  // Free but within range: pushed off; beyond range: nothing.
  q = {};
  q.cursor_charge = -1.0, q.repulsion_gain = 2.0, q.range = 1.0;
  const std::vector<double> negative{-0.25};
  ProxyContact contact(vdw, p, q);
  contact.set_atom_charges(negative);
  contact.reset({0, 0, 3});
  ContactSample near = contact.step({0, 0, 0.6});
  EXPECT_FALSE(near.in_contact);
  EXPECT_NEAR(near.force.z, 2.0 * 0.25, 1e-9);
  EXPECT_NEAR(glm::length(contact.step({0, 0, 1.5}).force), 0.0, 1e-12);
}

TEST(HapticCharge, OppositeSignIsSticky) {
  const SphereUnionSurface vdw(big_atom);
  HapticContactParams p;  // carbon: mu_s 0.30 slides at a 0.5 pull ...
  HapticChargeParams q;
  q.cursor_charge = -1.0;
  q.stickiness = 3.0;  // ... but 0.90 with opposite charges holds it
  const std::vector<double> positive{0.4};
  EXPECT_FALSE(press_and_pull(vdw, p, 6, {}, positive).sticking);
  EXPECT_TRUE(press_and_pull(vdw, p, 6, q, positive).sticking);
  // Sliding harder on the opposite charge trails at 3 × mu_d.
  const ContactSample slide = press_and_pull(vdw, p, 6, q, positive, 1.2);
  EXPECT_FALSE(slide.sticking);
  EXPECT_NEAR(tangential_ratio(slide), 3.0 * 0.20, 2e-3);
  // Same sign: no extra friction.
  q.cursor_charge = 1.0;
  EXPECT_FALSE(press_and_pull(vdw, p, 6, q, positive).sticking);
}

TEST(HapticCharge, OppositeSignAttractsWithinRangeWhenAsked) {
  const SphereUnionSurface vdw(big_atom);
  HapticContactParams p;
  p.friction = false;
  HapticChargeParams q;
  q.cursor_charge = 1.0, q.attraction_gain = 0.6, q.range = 1.0;
  const std::vector<double> negative{-0.5};
  ProxyContact contact(vdw, p, q);
  contact.set_atom_charges(negative);
  contact.reset({0, 0, 3});
  const ContactSample near = contact.step({0, 0, 0.7});
  EXPECT_FALSE(near.in_contact);
  EXPECT_NEAR(near.force.z, -0.6 * 0.5, 1e-9);  // towards the surface
  EXPECT_NEAR(glm::length(contact.step({0, 0, 1.2}).force), 0.0, 1e-12);  // beyond range
  q.attraction_gain = 0.0;  // the default: off
  ProxyContact off(vdw, p, q);
  off.set_atom_charges(negative);
  off.reset({0, 0, 3});
  EXPECT_NEAR(glm::length(off.step({0, 0, 0.7}).force), 0.0, 1e-12);
}

TEST(HapticPropertyLaw, MapsTheValueWindowOntoTheChosenChannel) {
  const SphereUnionSurface vdw(big_atom);
  HapticContactParams p;
  p.stiffness = 1.0;
  p.friction = false;
  const std::vector<double> b_factor{25.0};
  {
    ProxyContact contact(vdw, p);
    contact.add_property_law(PropertyForceLaw(b_factor, 0.0, 50.0, PropertyChannel::stiffness_scale, 1.0));
    contact.reset({0, 0, 1});
    EXPECT_NEAR(contact.step({0, 0, -1}).force.z, 1.5, 1e-9);  // t = 0.5: k × 1.5
  }
  {
    ProxyContact contact(vdw, p);
    contact.add_property_law(PropertyForceLaw(b_factor, 0.0, 20.0, PropertyChannel::repulsion, 0.3));
    contact.reset({0, 0, 1});
    EXPECT_NEAR(contact.step({0, 0, -1}).force.z, 1.0 + 0.3, 1e-9);  // clamped to t = 1
  }
  // Friction channel: carbon's 0.30 plus 0.5 × 0.8 holds a 0.5 pull.
  HapticContactParams f;
  ProxyContact contact(vdw, f);
  const std::vector<std::uint8_t> carbon{6};
  contact.set_atom_elements(carbon);
  contact.add_property_law(PropertyForceLaw(b_factor, 0.0, 50.0, PropertyChannel::friction, 0.8));
  contact.reset({0, 0, 1});
  contact.step({0, 0, -1});
  EXPECT_TRUE(contact.step({0.5, 0, -1}).sticking);
  // Stickiness channel: carbon's 0.30 × (1 + 2 × 0.5) = 0.60 holds the same pull.
  ProxyContact sticky(vdw, f);
  sticky.set_atom_elements(carbon);
  sticky.add_property_law(PropertyForceLaw(b_factor, 0.0, 50.0, PropertyChannel::stickiness, 2.0));
  sticky.reset({0, 0, 1});
  sticky.step({0, 0, -1});
  EXPECT_TRUE(sticky.step({0.55, 0, -1}).sticking);
  EXPECT_FALSE(sticky.step({0.75, 0, -1}).sticking);
  EXPECT_EQ(PropertyForceLaw(b_factor, 50.0, 0.0, PropertyChannel::friction, 1.0).amount(0), 0.5);  // inverted window
  EXPECT_EQ(PropertyForceLaw(b_factor, 0.0, 50.0, PropertyChannel::friction, 1.0).amount(7), 0.0);   // no such atom
}
