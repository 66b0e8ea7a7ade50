// build_ses against numbers derived here independently of its formulas: surfaces of revolution
// for two atoms (a free torus, a spindle), Girard / L'Huilier, Pappus and a 1-D cap-union integral
// for three atoms touched from both sides (with and without the two probes cutting each other),
// and a grid count of an exact SES indicator for the volumes; NanoShaper 1.5 on crambin.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <set>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "rs_oracle.hpp"
#include "tessera/io/mol/xyzr.hpp"
#include "tessera/mol/surface/ses.hpp"
#include "test_paths.hpp"

using namespace tessera;

namespace {

mol::SesResult ses_of(const std::vector<glm::dvec4>& atoms, double rp, int threads = 0) {
  const mol::ReducedSurface rs = test::oracle_reduced_surface(atoms, rp);
  mol::SesParams params;
  params.max_threads = threads;
  return mol::build_ses(rs, params);
}

double simpson(const std::function<double(double)>& f, double a, double b, int n = 200000) {
  if (!(b > a)) return 0;
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += f(a + i * h) * (i % 2 ? 4 : 2);
  return s * h / 3;
}

// A point is outside the SES iff a free probe position (one intersecting no atom) lies within r_p.
// The free position nearest to x is x itself, its radial push onto one SAS sphere, its nearest
// point on the circle where two SAS spheres meet, or a point where three meet: try them all.
bool outside_ses(const glm::dvec3& x, const std::vector<glm::dvec4>& atoms, double rp) {
  auto is_free = [&](const glm::dvec3& q) {
    for (const auto& a : atoms)
      if (glm::distance(q, glm::dvec3(a)) < (a.w + rp) * (1 - 1e-12)) return false;
    return true;
  };
  auto near = [&](const glm::dvec3& q) { return is_free(q) && glm::distance(q, x) < rp; };
  if (is_free(x)) return true;
  const std::size_t n = atoms.size();
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3 a(atoms[i]), d = x - a;
    if (glm::length(d) > 0 && near(a + (atoms[i].w + rp) * glm::normalize(d))) return true;
    for (std::size_t j = i + 1; j < n; ++j) {
      const glm::dvec3 b(atoms[j]), w = glm::normalize(b - a);
      const double L = glm::distance(a, b), si = atoms[i].w + rp, sj = atoms[j].w + rp;
      const double z = (L * L + si * si - sj * sj) / (2 * L), R2 = si * si - z * z;
      if (R2 <= 0) continue;
      const glm::dvec3 c = a + z * w, q = x - c - glm::dot(x - c, w) * w;
      if (glm::length(q) > 0 && near(c + std::sqrt(R2) * glm::normalize(q))) return true;
      for (std::size_t k = j + 1; k < n; ++k) {
        const auto pr = test::oracle_probes(atoms[i], atoms[j], atoms[k], rp);
        if (pr.ok && (near(pr.up) || near(pr.down))) return true;
      }
    }
  }
  return false;
}

// Volume inside the SES by counting cell centres of a grid of spacing h over the atoms' box.
double grid_volume(const std::vector<glm::dvec4>& atoms, double rp, double h) {
  glm::dvec3 lo(1e30), hi(-1e30);
  for (const auto& a : atoms) lo = glm::min(lo, glm::dvec3(a) - a.w), hi = glm::max(hi, glm::dvec3(a) + a.w);
  const glm::ivec3 n = glm::ivec3(glm::ceil((hi - lo) / h));
  long inside = 0;
  for (int i = 0; i < n.x; ++i)
    for (int j = 0; j < n.y; ++j)
      for (int k = 0; k < n.z; ++k)
        inside += !outside_ses(lo + h * (glm::dvec3(i, j, k) + 0.5), atoms, rp);
  return double(inside) * h * h * h;
}

// Two atoms on the z axis (a0 at 0, a1 at L) with a free probe circle: the SES is the surface of
// revolution of the profile ρ(z): sphere 0, the probe circle's inner side, sphere 1.
struct Revolution {
  double area = 0, volume = 0;
};
Revolution two_atom_revolution(double r0, double r1, double L, double rp) {
  const double s0 = r0 + rp, s1 = r1 + rp;
  const double zt = (L * L + s0 * s0 - s1 * s1) / (2 * L), R = std::sqrt(s0 * s0 - zt * zt);
  const double zc0 = r0 * zt / s0, zc1 = L + r1 * (zt - L) / s1;  // contact points
  Revolution out;
  // Sphere zones: 2π r · height; volumes ∫ π (r² − (z − c)²) dz.
  out.area = 2 * M_PI * r0 * (zc0 + r0) + 2 * M_PI * r1 * (L + r1 - zc1);
  auto ball = [](double r, double c, double a, double b) {
    auto F = [&](double z) { return M_PI * (r * r * (z - c) - std::pow(z - c, 3) / 3); };
    return F(b) - F(a);
  };
  out.volume = ball(r0, 0, -r0, zc0) + ball(r1, L, zc1, L + r1);
  // Saddle: ρ = R − sqrt(r² − (z − zt)²), kept where ρ > 0 (a spindle's middle is solvent).
  const double gap = R < rp ? std::sqrt(rp * rp - R * R) : 0;
  auto rho = [&](double z) { return R - std::sqrt(rp * rp - (z - zt) * (z - zt)); };
  auto dA = [&](double z) { return 2 * M_PI * rho(z) * rp / std::sqrt(rp * rp - (z - zt) * (z - zt)); };
  auto dV = [&](double z) { return M_PI * rho(z) * rho(z); };
  const std::array<std::array<double, 2>, 2> parts{{{zc0, std::min(zc1, zt - gap)}, {std::max(zc0, zt + gap), zc1}}};
  for (int k = 0; k < (gap > 0 ? 2 : 1); ++k) {
    const auto [a, b] = gap > 0 ? parts[k] : std::array<double, 2>{zc0, zc1};
    out.area += simpson(dA, a, b);
    out.volume += simpson(dV, a, b);
  }
  return out;
}

// L'Huilier: the spherical excess from the three side lengths.
double lhuilier(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const double x = std::acos(glm::dot(b, c)), y = std::acos(glm::dot(c, a)), z = std::acos(glm::dot(a, b)), s = (x + y + z) / 2;
  return 4 * std::atan(std::sqrt(std::tan(s / 2) * std::tan((s - x) / 2) * std::tan((s - y) / 2) * std::tan((s - z) / 2)));
}

// Three atoms of radius ra at the corners of an equilateral triangle of circumradius rho0 (plane
// z = 0), both probe positions free: expected SES area from its pieces.
double three_atom_area(double ra, double rho0, double rp) {
  const double s = ra + rp, L = rho0 * std::sqrt(3.0), h = std::sqrt(s * s - rho0 * rho0);
  // Convex: the sphere less two caps of angular radius β (cos β = L / 2s) whose axes are 60° apart;
  // at polar angle θ from one axis the other cap covers 2 acos((cos β − cos θ cos γ)/(sin θ sin γ)).
  const double beta = std::acos(L / (2 * s)), gamma = M_PI / 3;
  const double convex = ra * ra * simpson([&](double t) {
    const double st = std::sin(t);
    if (st < 1e-15) return 0.0;
    const double x = std::clamp((std::cos(beta) - std::cos(t) * std::cos(gamma)) / (st * std::sin(gamma)), -1.0, 1.0);
    return st * (2 * M_PI - 2 * std::acos(x));
  }, beta, M_PI);
  // Torus (Pappus): meridian arc between the contact points, ρ its distance from the pair's axis,
  // swept outside the triangle from one probe to the other.
  const double R = std::sqrt(s * s - L * L / 4), phi = 2 * M_PI - 2 * std::atan2(h, rho0 / 2);
  const double psi0 = std::atan2(-R, -L / 2), psi1 = std::atan2(-R, L / 2);
  const double torus = phi * rp * simpson([&](double psi) { return R + rp * std::sin(psi); }, psi0, psi1, 2000);
  // Concave: the probe above sees the atoms at unit directions (a_k − p)/s.
  std::array<glm::dvec3, 3> u;
  for (int k = 0; k < 3; ++k) u[k] = glm::dvec3(rho0 * std::cos(2 * M_PI * k / 3), rho0 * std::sin(2 * M_PI * k / 3), -h) / s;
  const double concave = rp * rp * lhuilier(u[0], u[1], u[2]);
  return 3 * convex + 3 * torus + 2 * concave;
}

std::vector<glm::dvec4> three_atoms(double ra, double rho0) {
  std::vector<glm::dvec4> atoms;
  for (int k = 0; k < 3; ++k) atoms.push_back({rho0 * std::cos(2 * M_PI * k / 3), rho0 * std::sin(2 * M_PI * k / 3), 0, ra});
  return atoms;
}

double relative(double a, double b) { return std::abs(a - b) / std::abs(b); }

}  // namespace

TEST(Ses, TwoAtomsWithAFreeTorusMatchTheSurfaceOfRevolution) {
  const double rp = 1.4, r0 = 1.7, r1 = 1.2, L = 3.6;
  const std::vector<glm::dvec4> atoms{{0, 0, 0, r0}, {0, 0, L, r1}};
  const mol::SesResult ses = ses_of(atoms, rp);
  ASSERT_TRUE(ses.status.ok()) << ses.status.message;
  ASSERT_EQ(ses.tori.size(), 1u);
  EXPECT_FALSE(ses.tori[0].spindle);
  EXPECT_DOUBLE_EQ(ses.tori[0].sweep, 2 * M_PI);
  const Revolution ref = two_atom_revolution(r0, r1, L, rp);
  EXPECT_LT(relative(ses.area, ref.area), 1e-10) << ses.area << " vs " << ref.area;
  EXPECT_LT(relative(ses.volume, ref.volume), 1e-10) << ses.volume << " vs " << ref.volume;
  EXPECT_NEAR(ses.atom_area[0] + ses.atom_area[1], ses.area, 1e-10 * ses.area);
}

TEST(Ses, SpindleTorusKeepsOnlyTheOutsideOfTheSpindle) {
  const double rp = 1.4, ra = 1.5, L = 5.2;  // R = sqrt(2.9² − 2.6²) ≈ 1.28 < r_p
  const std::vector<glm::dvec4> atoms{{0, 0, 0, ra}, {0, 0, L, ra}};
  const mol::SesResult ses = ses_of(atoms, rp);
  ASSERT_TRUE(ses.status.ok()) << ses.status.message;
  ASSERT_EQ(ses.tori.size(), 1u);
  EXPECT_TRUE(ses.tori[0].spindle);
  const Revolution ref = two_atom_revolution(ra, ra, L, rp);
  EXPECT_LT(relative(ses.area, ref.area), 1e-10) << ses.area << " vs " << ref.area;
  EXPECT_LT(relative(ses.volume, ref.volume), 1e-10) << ses.volume << " vs " << ref.volume;
  const double grid = grid_volume(atoms, rp, 0.04);
  EXPECT_LT(relative(ses.volume, grid), 3e-3) << ses.volume << " vs grid " << grid;
}

TEST(Ses, ThreeAtomsTouchedFromBothSides) {
  const double rp = 1.4, ra = 1.6, rho0 = 2.2;  // probes at ±2.04: they do not meet
  const auto atoms = three_atoms(ra, rho0);
  const mol::SesResult ses = ses_of(atoms, rp);
  ASSERT_TRUE(ses.status.ok()) << ses.status.message;
  ASSERT_EQ(ses.concave.size(), 2u);
  ASSERT_EQ(ses.tori.size(), 3u);
  ASSERT_EQ(ses.convex.size(), 3u);
  EXPECT_EQ(ses.singular, 0);
  EXPECT_LT(relative(ses.area, three_atom_area(ra, rho0, rp)), 1e-8) << ses.area << " vs " << three_atom_area(ra, rho0, rp);
  const double grid = grid_volume(atoms, rp, 0.04);
  EXPECT_LT(relative(ses.volume, grid), 3e-3) << ses.volume << " vs grid " << grid;
}

TEST(Ses, ThreeAtomsWhoseTwoProbesCutEachOther) {
  const double rp = 1.4, ra = 1.6, rho0 = 2.7, s = ra + rp, h = std::sqrt(s * s - rho0 * rho0);
  ASSERT_LT(h, rp);  // the probes at ±h overlap: each removes a cap from the other's triangle
  const double cap_angle = std::acos(h / rp);
  ASSERT_LT(cap_angle, std::atan2(rho0 / 2, h));  // and the cap lies inside the triangle
  const auto atoms = three_atoms(ra, rho0);
  const mol::SesResult ses = ses_of(atoms, rp);
  ASSERT_TRUE(ses.status.ok()) << ses.status.message;
  ASSERT_EQ(ses.concave.size(), 2u);
  EXPECT_EQ(ses.singular, 2);
  for (const auto& c : ses.concave) {
    ASSERT_EQ(c.cutting_count, 1u);
    const glm::dvec4 q = ses.cutting_probes[c.cutting_begin];
    EXPECT_NEAR(glm::distance(glm::dvec3(q), c.probe), 2 * h, 1e-12);
  }
  const double expected = three_atom_area(ra, rho0, rp) - 2 * 2 * M_PI * rp * rp * (1 - h / rp);
  EXPECT_LT(relative(ses.area, expected), 1e-8) << ses.area << " vs " << expected;
  const double grid = grid_volume(atoms, rp, 0.04);
  EXPECT_LT(relative(ses.volume, grid), 3e-3) << ses.volume << " vs grid " << grid;
}

TEST(Ses, FacesAcrossASpindleEdgeCutEachOther) {
  // Atoms 0 and 1 far apart (spindle torus, R ≈ 1.28 < r_p), atom 2 between: the two faces' probes
  // overlap across the spindle and each takes a part of the other's triangle (not all of a cap).
  const double rp = 1.4;
  const std::vector<glm::dvec4> atoms{{-2.6, 0, 0, 1.5}, {2.6, 0, 0, 1.5}, {0, 2.0, 0, 1.5}};
  const mol::SesResult ses = ses_of(atoms, rp);
  ASSERT_TRUE(ses.status.ok()) << ses.status.message;
  ASSERT_EQ(ses.concave.size(), 2u);
  int spindles = 0;
  for (const auto& t : ses.tori) spindles += t.spindle;
  EXPECT_EQ(spindles, 1);
  EXPECT_EQ(ses.singular, 2);
  const double grid = grid_volume(atoms, rp, 0.04);
  EXPECT_LT(relative(ses.volume, grid), 3e-3) << ses.volume << " vs grid " << grid;
  double sum = 0;
  for (double a : ses.atom_area) sum += a;
  EXPECT_NEAR(sum, ses.area, 1e-10 * ses.area);
}

TEST(Ses, IsolatedAtomIsItsSphere) {
  const mol::SesResult ses = ses_of({{1, 2, 3, 1.5}, {20, 0, 0, 1.0}}, 1.4);
  ASSERT_TRUE(ses.status.ok());
  EXPECT_EQ(ses.convex.size(), 2u);
  EXPECT_NEAR(ses.area, 4 * M_PI * (1.5 * 1.5 + 1), 1e-12);
  EXPECT_NEAR(ses.volume, 4 * M_PI / 3 * (1.5 * 1.5 * 1.5 + 1), 1e-11);
}

TEST(Ses, RejectsANonPositiveProbe) {
  mol::ReducedSurface rs = test::oracle_reduced_surface(std::vector<glm::dvec4>{{0, 0, 0, 1}}, 1.4);
  rs.probe_radius = 0;
  EXPECT_EQ(mol::build_ses(rs).status.code, StatusCode::invalid_input);
}

class SesCrambin : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    atoms_ = io::read_xyzr(test::shared_data("mol/pdb/1crn.xyzr"));
    rs_ = test::oracle_reduced_surface(atoms_, 1.4);
    const auto t0 = std::chrono::steady_clock::now();
    ses_ = mol::build_ses(rs_);
    ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
  static inline std::vector<glm::dvec4> atoms_;
  static inline mol::ReducedSurface rs_;
  static inline mol::SesResult ses_;
  static inline double ms_ = 0;
};

TEST_F(SesCrambin, MatchesNanoShaper) {
  ASSERT_TRUE(ses_.status.ok()) << ses_.status.message;
  std::printf("crambin SES: area %.3f Å² (outer %.3f), volume %.3f Å³ (outer %.3f), %zu convex, %d toroidal pairs (%zu tori), "
              "%zu concave, %d singular, %zu cutting probes, %.1f ms\n",
              ses_.area, ses_.outer_area, ses_.volume, ses_.outer_volume, ses_.convex.size(), ses_.toroidal_pairs, ses_.tori.size(),
              ses_.concave.size(), ses_.singular, ses_.cutting_probes.size(), ms_);
  for (std::size_t c = 0; c < ses_.components.size(); ++c)
    std::printf("  component %zu: outer %d, area %.3f, volume %.3f\n", c, int(ses_.components[c].outer), ses_.components[c].area,
                ses_.components[c].volume);
  EXPECT_LT(relative(ses_.area, 2371.0), 5e-3);
  EXPECT_LT(relative(ses_.volume, 5144.1), 5e-3);
  std::set<std::uint32_t> convex_atoms;
  for (const auto& c : ses_.convex) convex_atoms.insert(c.atom);
  EXPECT_EQ(convex_atoms.size(), 221u);
  EXPECT_EQ(ses_.toroidal_pairs, 671);
  EXPECT_EQ(ses_.concave.size(), 460u);
  // NanoShaper's 16 are the faces of the 8 triples touched from both sides; of those only one pair
  // (faces 137, 138) reach into each other's triangle. The 19 faces cut are the two faces of each
  // of the 11 spindle RS-edges (they overlap across the spindle), 137/138 among them.
  EXPECT_EQ(ses_.double_sided, 16);
  EXPECT_EQ(ses_.singular, 19);
  EXPECT_EQ(ses_.convex.size(), 224u);  // 3 atoms line both the outside and the cavity
}

TEST_F(SesCrambin, CutTrianglesAreTheFacesOfSpindleEdges) {
  std::set<std::uint32_t> of_spindle;
  for (const auto& t : ses_.tori)
    if (t.spindle && rs_.edges[t.edge].faces[0] != mol::rs_none)
      for (auto f : rs_.edges[t.edge].faces) of_spindle.insert(f);
  std::set<std::uint32_t> cut;
  for (const auto& c : ses_.concave) {
    if (c.singular) cut.insert(c.face);
    EXPECT_EQ(c.singular, c.cutting_count > 0);
    for (std::uint32_t k = 0; k < c.cutting_count; ++k)
      EXPECT_LT(glm::distance(glm::dvec3(ses_.cutting_probes[c.cutting_begin + k]), c.probe), 2 * rs_.probe_radius);
  }
  EXPECT_EQ(cut, of_spindle);
}

TEST_F(SesCrambin, AtomAreasSumToTheArea) {
  double sum = 0;
  for (double a : ses_.atom_area) sum += a;
  EXPECT_NEAR(sum, ses_.area, 1e-9 * ses_.area);
  double patches = 0;
  for (const auto& p : ses_.convex) patches += p.area;
  for (const auto& p : ses_.tori) patches += p.area;
  for (const auto& p : ses_.concave) patches += p.area;
  EXPECT_NEAR(patches, ses_.area, 1e-9 * ses_.area);
}

TEST_F(SesCrambin, SameResultOnOneAndTwoThreads) {
  mol::SesParams one, two;
  one.max_threads = 1;
  two.max_threads = 2;
  const mol::SesResult a = mol::build_ses(rs_, one), b = mol::build_ses(rs_, two);
  EXPECT_EQ(a.area, b.area);
  EXPECT_EQ(a.volume, b.volume);
  EXPECT_EQ(a.atom_area, b.atom_area);
  EXPECT_EQ(a.cutting_probes.size(), b.cutting_probes.size());
  EXPECT_EQ(a.area, ses_.area);
}

TEST_F(SesCrambin, InvariantUnderRigidMotion) {
  const glm::dmat4 m = glm::translate(glm::dmat4(1.0), glm::dvec3(31.0, -7.5, 120.25)) *
                       glm::rotate(glm::dmat4(1.0), 0.83, glm::normalize(glm::dvec3(1, -2, 0.5)));
  std::vector<glm::dvec4> moved;
  for (const auto& a : atoms_) moved.push_back(glm::dvec4(glm::dvec3(m * glm::dvec4(glm::dvec3(a), 1.0)), a.w));
  const mol::SesResult b = ses_of(moved, 1.4);
  ASSERT_TRUE(b.status.ok());
  EXPECT_EQ(b.concave.size(), ses_.concave.size());
  EXPECT_NEAR(b.area, ses_.area, 1e-8 * ses_.area);
  EXPECT_NEAR(b.volume, ses_.volume, 1e-8 * ses_.volume);
  EXPECT_EQ(b.singular, ses_.singular);
}
