// The SES contact surface against closed forms (one atom, the saddle between two), against the
// brute-force candidate search and the reduced surface's own probes on crambin, and the proxy
// stroking crambin's SES: every contact point touches a free probe.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "test_paths.hpp"
#include "tessera/io/mol/structure.hpp"
#include "tessera/mol/haptics/proxy_contact.hpp"
#include "tessera/mol/haptics/ses_surface.hpp"
#include "tessera/mol/haptics/sphere_union_surface.hpp"
#include "tessera/mol/surface/reduced_surface.hpp"

using namespace tessera;
using namespace tessera::mol::haptics;

TEST(HapticSes, OneAtomIsItsVdwSphere) {
  const std::vector<glm::dvec4> atom{{1, 2, 3, 1.7}};
  const SesSurface ses(atom, 1.4);
  for (const glm::dvec3 dir : {glm::dvec3(0, 0, 1), glm::normalize(glm::dvec3(1, -2, 0.5))})
    for (const double r : {0.6, 1.2, 1.7, 2.5, 3.9}) {
      SurfacePoint p;
      ASSERT_TRUE(ses.closest(glm::dvec3(1, 2, 3) + r * dir, 3.0, p)) << r;
      EXPECT_NEAR(p.distance, r - 1.7, 1e-12) << r;
      EXPECT_LT(glm::length(p.point - (glm::dvec3(1, 2, 3) + 1.7 * dir)), 1e-12) << r;
      EXPECT_LT(glm::length(p.normal - dir), 1e-12) << r;
      EXPECT_EQ(p.atom, 0u);
    }
}

TEST(HapticSes, ProxyRadiusInflatesTheSes) {
  const std::vector<glm::dvec4> atom{{0, 0, 0, 1.7}};
  const SesSurface ses(atom, 1.4);
  HapticContactParams p;
  p.friction = false;
  p.proxy_radius = 0.5;
  p.stiffness = 1.0;
  ProxyContact contact(ses, p);
  contact.reset({0, 0, 6});
  ContactSample s;
  const glm::dvec3 device(0.3, 0.0, 1.0);
  for (int i = 0; i < 10; ++i) s = contact.step(device);
  const glm::dvec3 n = glm::normalize(device);
  EXPECT_LT(glm::length(s.proxy - 2.2 * n), 1e-6);
  EXPECT_NEAR(glm::dot(s.force, n), 2.2 - glm::length(device), 1e-6);
}

TEST(HapticSes, SaddleBetweenTwoAtomsSitsWhereTheTorusSays) {
  // Two atoms R at distance D < 2 (R + r_p): on the mid-plane the SES is the torus's inner
  // equator, at sqrt((R + r_p)² − (D/2)²) − r_p from the axis.
  const double R = 1.5, D = 3.6, rp = 1.4;
  const std::vector<glm::dvec4> atoms{{-D / 2, 0, 0, R}, {D / 2, 0, 0, R}};
  const double saddle = std::sqrt((R + rp) * (R + rp) - D * D / 4) - rp;  // 0.8738
  for (const auto mode : {SesCandidates::reduced_surface, SesCandidates::brute_force}) {
    const SesSurface ses(atoms, rp, mode);
    for (const double y : {0.2, 0.5, saddle, 1.2, 1.6}) {
      SurfacePoint p;
      ASSERT_TRUE(ses.closest({0, y, 0}, 2.0, p)) << y;
      EXPECT_NEAR(p.distance, y - saddle, 1e-12) << y;
      EXPECT_LT(glm::length(p.point - glm::dvec3(0, saddle, 0)), 1e-12) << y;
      EXPECT_LT(glm::length(p.normal - glm::dvec3(0, 1, 0)), 1e-12) << y;
    }
    // The proxy pushed into the groove stops on the saddle with the exact spring force.
    HapticContactParams params;
    params.friction = false;
    params.stiffness = 0.7;
    ProxyContact contact(ses, params);
    contact.reset({0, 4, 0});
    ContactSample s;
    for (int i = 0; i < 10; ++i) s = contact.step({0, -0.5, 0});
    EXPECT_LT(glm::length(s.proxy - glm::dvec3(0, saddle, 0)), 1e-9);
    EXPECT_NEAR(s.force.y, 0.7 * (saddle + 0.5), 1e-9);
    // The vdW spheres leave a 0.6 Å gap between them: a point proxy on the bare vdW surface slips
    // through it to the device, which the SES closes.
    const SphereUnionSurface vdw(atoms);
    ProxyContact bare(vdw, params);
    bare.reset({0, 4, 0});
    for (int i = 0; i < 10; ++i) s = bare.step({0, -0.5, 0});
    EXPECT_FALSE(s.in_contact);
    EXPECT_EQ(s.proxy, glm::dvec3(0, -0.5, 0));
  }
}

namespace {
std::vector<glm::dvec4> crambin() {
  io::StructureReadParams p;
  p.detect_bonds = false;
  p.compute_secondary = false;
  const auto m = io::read_structure(test::shared_data("mol/pdb/1crn.pdb"), p);
  std::vector<glm::dvec4> a;
  for (std::size_t i = 0; i < m.atom_count(); ++i) a.emplace_back(glm::dvec3(m.positions[i]), double(m.radius[i]));
  return a;
}

// Every SES point lies on the sphere of a free probe: q + r_p n is at least R_i + r_p from every
// atom, and q itself is outside every vdW sphere.
void expect_touches_free_probe(const std::vector<glm::dvec4>& atoms, const SurfacePoint& p, double rp, double tol) {
  const glm::dvec3 probe = p.point + rp * p.normal;
  for (const auto& a : atoms) {
    const glm::dvec3 c(a);
    ASSERT_GE(glm::length(probe - c), a.w + rp - tol);
    ASSERT_GE(glm::length(p.point - c), a.w - tol);
  }
}
}  // namespace

TEST(HapticSes, CrambinAgreesWithBruteForceAndTouchesFreeProbes) {
  const auto atoms = crambin();
  ASSERT_EQ(atoms.size(), 327u);
  const SesSurface fast(atoms, 1.4), brute(atoms, 1.4, SesCandidates::brute_force);
  ASSERT_EQ(fast.candidates(), SesCandidates::reduced_surface);
  const SphereUnionSurface vdw(atoms);
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, atoms.size() - 1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared = 0, inside = 0;
  for (int i = 0; i < 600; ++i) {
    const auto& a = atoms[pick(rng)];
    glm::dvec3 dir(u(rng), u(rng), u(rng));
    if (glm::length(dir) < 1e-3) continue;
    const glm::dvec3 x = glm::dvec3(a) + (a.w + 1.5 * u(rng)) * glm::normalize(dir);  // within 1.5 Å of its sphere
    SurfacePoint pf, pb, pv;
    const bool hf = fast.closest(x, 1.5, pf), hb = brute.closest(x, 1.5, pb);
    ASSERT_EQ(hf, hb) << i;
    if (!hf) continue;
    ++compared;
    inside += pf.distance < 0.0;
    ASSERT_NEAR(pf.distance, pb.distance, 1e-9) << i;
    ASSERT_LT(glm::length(pf.point - pb.point), 1e-6) << i;
    expect_touches_free_probe(atoms, pf, 1.4, 1e-9);
    // The SES solid holds the vdW solid: its signed distance is never larger.
    if (vdw.closest(x, 10.0, pv)) {
      ASSERT_LE(pf.distance, pv.distance + 1e-9) << i;
    }
  }
  EXPECT_GT(compared, 300);
  EXPECT_GT(inside, 50);
}

TEST(HapticSes, ReducedSurfaceContactPointsAreOnTheSes) {
  // An independent oracle: the RS builder's probes touch three atoms each; their contact points
  // and the middle of their concave patch are SES points whose free probe is that RS probe.
  const auto atoms = crambin();
  const SesSurface ses(atoms, 1.4, SesCandidates::brute_force);
  const auto rs = mol::build_reduced_surface(atoms, {.probe_radius = 1.4});
  ASSERT_TRUE(rs.status.ok());
  ASSERT_GT(rs.faces.size(), 400u);
  int checked = 0;
  for (std::size_t f = 0; f < rs.faces.size(); f += 7) {
    const auto& face = rs.faces[f];
    glm::dvec3 mid(0.0);
    for (auto a : face.atoms) {
      const glm::dvec3 c(atoms[a]);
      mid += face.probe + 1.4 * glm::normalize(c - face.probe);
    }
    const glm::dvec3 q = face.probe + 1.4 * glm::normalize(mid / 3.0 - face.probe);
    SurfacePoint p;
    ASSERT_TRUE(ses.closest(q, 0.5, p)) << f;
    EXPECT_NEAR(p.distance, 0.0, 1e-9) << f;
    // Pushed 0.3 Å into the solid along the patch normal, the free centre is still that probe.
    ASSERT_TRUE(ses.closest(q - 0.3 * glm::normalize(face.probe - q), 0.5, p)) << f;
    EXPECT_NEAR(p.distance, -0.3, 1e-9) << f;
    EXPECT_LT(glm::length(p.point + 1.4 * p.normal - face.probe), 1e-6) << f;
    ++checked;
  }
  EXPECT_GT(checked, 60);
}

TEST(HapticSes, ProxyStrokingCrambinStaysOnTheSes) {
  // The hand follows a great circle round crambin, 0.3 Å inside its vdW surface (so inside the
  // SES too), 0.03 Å per step; friction on (per-element defaults).
  const auto atoms = crambin();
  const SesSurface ses(atoms, 1.4);
  const SphereUnionSurface vdw(atoms);
  glm::dvec3 centre(0.0);
  for (const auto& a : atoms) centre += glm::dvec3(a);
  centre /= double(atoms.size());
  std::vector<glm::dvec3> path;
  for (int i = 0; i < 2000; ++i) {
    const double t = 0.002 * i;
    const glm::dvec3 u(std::cos(t), std::sin(t) * 0.8, std::sin(t) * 0.6);
    glm::dvec3 x = centre + 40.0 * u;
    SurfacePoint p;
    for (int k = 0; k < 400 && vdw.closest(x, 100.0, p) && p.distance > 1e-3; ++k) x -= std::max(p.distance, 1e-3) * u;
    path.push_back(x - 0.3 * u);
  }
  ProxyContact contact(ses);
  contact.reset(centre + 40.0 * glm::dvec3(1, 0, 0));
  ContactSample s;
  int touching = 0;
  double travelled = 0.0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const glm::dvec3 before = s.proxy;
    s = contact.step(path[i]);
    if (i > 0) travelled += glm::length(s.proxy - before);
    if (!s.in_contact) continue;
    ++touching;
    SurfacePoint p;
    ASSERT_TRUE(ses.closest(s.proxy, 0.5, p)) << i;
    ASSERT_NEAR(p.distance, 0.0, 1e-5) << i;
    expect_touches_free_probe(atoms, p, 1.4, 1e-6);
    for (const auto& a : atoms) ASSERT_GE(glm::length(s.proxy - glm::dvec3(a)), a.w - 1e-6) << i;
  }
  EXPECT_GT(touching, 1900);
  EXPECT_GT(travelled, 40.0);  // it really slid, across many atoms
}
