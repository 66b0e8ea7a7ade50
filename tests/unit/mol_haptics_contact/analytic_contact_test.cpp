// God-object contact against analytic planes and spheres: exact forces, projections, corners,
// creases and no tunnelling through a thin sheet of atoms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "tessera/mol/haptics/analytic_surface.hpp"
#include "tessera/mol/haptics/proxy_contact.hpp"
#include "tessera/mol/haptics/ses_surface.hpp"
#include "tessera/mol/haptics/sphere_union_surface.hpp"

using namespace tessera::mol::haptics;

namespace {

HapticContactParams frictionless(double k = 0.8) {
  HapticContactParams p;
  p.stiffness = k;
  p.friction = false;
  return p;
}

// The solid is the union of two half-spaces: the free region is an inside corner.
class TwoPlanes final : public ContactSurface {
 public:
  TwoPlanes(PlaneSurface a, PlaneSurface b) : a_(a), b_(b) {}
  bool closest(const glm::dvec3& x, double r, SurfacePoint& out) const override {
    SurfacePoint pa, pb;
    const bool ha = a_.closest(x, r, pa), hb = b_.closest(x, r, pb);
    if (!ha && !hb) return false;
    out = !hb || (ha && pa.distance < pb.distance) ? pa : pb;
    return true;
  }
  ConstraintQuery constraints(const glm::dvec3& x, double r, std::span<SurfacePoint> out) const override {
    ConstraintQuery q{0, r};
    if (a_.closest(x, r, out[q.count])) ++q.count;
    if (b_.closest(x, r, out[q.count])) ++q.count;
    return q;
  }
  bool conservative_planes() const override { return true; }

 private:
  PlaneSurface a_, b_;
};

}  // namespace

TEST(HapticPlane, PenetrationGivesExactSpringForceAndOrthogonalProjection) {
  const PlaneSurface plane({0, 0, 0}, {0, 0, 1});
  ProxyContact contact(plane, frictionless(0.8));
  contact.reset({0, 0, 1});
  const ContactSample s = contact.step({0.3, -0.2, -0.7});
  EXPECT_TRUE(s.in_contact);
  EXPECT_NEAR(s.proxy.x, 0.3, 1e-12);
  EXPECT_NEAR(s.proxy.y, -0.2, 1e-12);
  EXPECT_NEAR(s.proxy.z, 0.0, 1e-12);
  EXPECT_NEAR(s.force.x, 0.0, 1e-12);
  EXPECT_NEAR(s.force.y, 0.0, 1e-12);
  EXPECT_NEAR(s.force.z, 0.8 * 0.7, 1e-12);
  EXPECT_NEAR(s.depth, 0.7, 1e-12);
  EXPECT_EQ(s.normal, glm::dvec3(0, 0, 1));
}

TEST(HapticPlane, FreeProxyFollowsTheDeviceWithZeroForce) {
  const PlaneSurface plane({0, 0, 0}, {0, 0, 1});
  ProxyContact contact(plane, frictionless());
  contact.reset({0, 0, 5});
  const ContactSample s = contact.step({1, 2, 0.5});
  EXPECT_FALSE(s.in_contact);
  EXPECT_EQ(s.proxy, glm::dvec3(1, 2, 0.5));
  EXPECT_EQ(s.force, glm::dvec3(0.0));
}

TEST(HapticPlane, FrictionlessTangentialMotionKeepsTheProxyUnderTheDevice) {
  const PlaneSurface plane({0, 0, 2}, {0, 0, 1});
  ProxyContact contact(plane, frictionless(1.0));
  contact.reset({0, 0, 3});
  for (int i = 0; i <= 200; ++i) {
    const glm::dvec3 device(0.01 * i, 0.005 * i, 1.5);
    const ContactSample s = contact.step(device);
    ASSERT_NEAR(s.proxy.x, device.x, 1e-12) << i;
    ASSERT_NEAR(s.proxy.y, device.y, 1e-12) << i;
    ASSERT_NEAR(s.proxy.z, 2.0, 1e-12) << i;
    ASSERT_NEAR(glm::length(s.force - glm::dvec3(0, 0, 0.5)), 0.0, 1e-12) << i;
  }
}

TEST(HapticPlane, ProxyRadiusInflatesTheSurface) {
  const PlaneSurface plane({0, 0, 0}, {0, 0, 1});
  HapticContactParams p = frictionless(2.0);
  p.proxy_radius = 0.25;
  ProxyContact contact(plane, p);
  contact.reset({0, 0, 1});
  const ContactSample s = contact.step({0, 0, 0.1});
  EXPECT_NEAR(s.proxy.z, 0.25, 1e-12);
  EXPECT_NEAR(s.force.z, 2.0 * 0.15, 1e-12);
}

TEST(HapticSphere, ProxyConvergesToTheRadialProjection) {
  const SphereSurface ball({1, 1, 1}, 2.0);
  ProxyContact contact(ball, frictionless(0.5));
  contact.reset({1, 1, 4});
  const glm::dvec3 device = glm::dvec3(1, 1, 1) + glm::dvec3(0.9, -0.4, 1.1);  // 1.476 from the centre
  ContactSample s;
  for (int i = 0; i < 3; ++i) s = contact.step(device);
  const glm::dvec3 n = glm::normalize(device - glm::dvec3(1, 1, 1));
  const glm::dvec3 expected = glm::dvec3(1, 1, 1) + 2.0 * n;
  EXPECT_LT(glm::length(s.proxy - expected), 1e-9);
  const double depth = 2.0 - glm::length(device - glm::dvec3(1, 1, 1));
  EXPECT_LT(glm::length(s.force - 0.5 * depth * n), 1e-9);
  EXPECT_LT(glm::length(s.normal - n), 1e-9);
}

TEST(HapticCorner, ProxyStaysOutsideBothPlanesOfAnInsideCorner) {
  const TwoPlanes corner(PlaneSurface({0, 0, 0}, {0, 0, 1}), PlaneSurface({0, 0, 0}, {1, 0, 0}));
  ProxyContact contact(corner, frictionless(1.0));
  contact.reset({1, 0.2, 1});
  const ContactSample s = contact.step({-0.5, 0.3, -0.3});
  EXPECT_NEAR(s.proxy.x, 0.0, 1e-12);
  EXPECT_NEAR(s.proxy.y, 0.3, 1e-12);
  EXPECT_NEAR(s.proxy.z, 0.0, 1e-12);
  EXPECT_NEAR(s.force.x, 0.5, 1e-12);
  EXPECT_NEAR(s.force.z, 0.3, 1e-12);
  // Pushing into one wall only: slides along it.
  const ContactSample t = contact.step({0.4, 0.3, -0.3});
  EXPECT_NEAR(t.proxy.x, 0.4, 1e-12);
  EXPECT_NEAR(t.proxy.z, 0.0, 1e-12);
}

TEST(HapticCrease, ProxyInTheCreaseOfTwoAtomsStaysOutsideBoth) {
  const std::vector<glm::dvec4> atoms{{-1.5, 0, 0, 2.0}, {1.5, 0, 0, 2.0}};
  const SphereUnionSurface vdw(atoms);
  ProxyContact contact(vdw, frictionless(1.0));
  contact.reset({0, 0, 4});
  ContactSample s;
  for (int i = 0; i < 5; ++i) s = contact.step({0, 0, 0.2});
  const double crease = std::sqrt(4.0 - 1.5 * 1.5);
  EXPECT_LT(glm::length(s.proxy - glm::dvec3(0, 0, crease)), 1e-9);
  EXPECT_NEAR(s.force.z, crease - 0.2, 1e-9);
  for (const double x : {0.05, 0.2, -0.3}) {
    for (int i = 0; i < 5; ++i) s = contact.step({x, 0.1, 0.2});
    for (const auto& a : atoms) EXPECT_GE(glm::length(s.proxy - glm::dvec3(a)), 2.0 - 1e-9) << x;
  }
}

namespace {
// A one-layer sheet of spheres (R 1.2 on a 1.5 Å square lattice in z = 0): closed, 1.12 Å thick
// at the holes between four atoms.
std::vector<glm::dvec4> sheet() {
  std::vector<glm::dvec4> a;
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j) a.emplace_back(1.5 * i, 1.5 * j, 0.0, 1.2);
  return a;
}
double min_gap(const std::vector<glm::dvec4>& atoms, const glm::dvec3& p) {
  double g = 1e30;
  for (const auto& a : atoms) g = std::min(g, glm::length(p - glm::dvec3(a)) - a.w);
  return g;
}
}  // namespace

TEST(HapticTunnel, FastPushThroughAThinSheetOfAtomsIsStopped) {
  const auto atoms = sheet();
  const SphereUnionSurface vdw(atoms);
  const SesSurface ses(atoms, 1.4);
  for (const ContactSurface* surface : {static_cast<const ContactSurface*>(&vdw), static_cast<const ContactSurface*>(&ses)}) {
    ProxyContact contact(*surface, frictionless(1.0));
    contact.reset({0.75, 0.75, 3.0});  // above a hole between four atoms
    for (int i = 0; i < 50; ++i) {
      const ContactSample s = contact.step({0.75 + 0.02 * i, 0.75, -4.0});  // 7 Å beyond in one tick
      ASSERT_GT(s.proxy.z, 0.5) << i;
      ASSERT_GE(min_gap(atoms, s.proxy), -1e-9) << i;
      ASSERT_GT(s.force.z, 4.0) << i;
    }
  }
}

TEST(HapticRobustness, ANonFiniteDeviceSampleHoldsTheProxy) {
  const PlaneSurface plane({0, 0, 0}, {0, 0, 1});
  ProxyContact contact(plane, frictionless(1.0));
  contact.reset({0, 0, 1});
  contact.step({0.2, 0, -0.5});
  const ContactSample bad = contact.step({std::nan(""), 0, 0});
  EXPECT_EQ(bad.force, glm::dvec3(0.0));
  EXPECT_EQ(bad.proxy, glm::dvec3(0.2, 0, 0));
  const ContactSample good = contact.step({0.3, 0, -0.5});
  EXPECT_NEAR(good.proxy.x, 0.3, 1e-12);
  EXPECT_NEAR(good.force.z, 0.5, 1e-12);
}

TEST(HapticRobustness, AProxyPlacedInsideIsPushedOut) {
  const std::vector<glm::dvec4> atoms{{0, 0, 0, 2.0}, {2.5, 0, 0, 2.0}};
  const SphereUnionSurface vdw(atoms);
  const SesSurface ses(atoms, 1.4);
  for (const ContactSurface* surface : {static_cast<const ContactSurface*>(&vdw), static_cast<const ContactSurface*>(&ses)}) {
    ProxyContact contact(*surface, frictionless(1.0));
    contact.reset({-0.5, 0.3, 1.0});  // inside the first atom
    ContactSample s;
    for (int i = 0; i < 5; ++i) s = contact.step({-0.5, 0.3, 1.0});
    SurfacePoint p;
    ASSERT_TRUE(surface->closest(s.proxy, 3.0, p));
    EXPECT_NEAR(p.distance, 0.0, 1e-6);
    EXPECT_TRUE(s.in_contact);
    EXPECT_GT(glm::dot(s.force, p.normal), 0.5);
  }
}
