// Kabsch fit, interpolation and periodic make-whole on procedurally built coordinates.
#include <cmath>
#include <random>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "tessera/mol/analysis/align.hpp"
#include "tessera/mol/traj/frame.hpp"
#include "tessera/mol/analysis/rmsf.hpp"

namespace tessera {
namespace {

std::vector<glm::vec3> cloud(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-10, 10);
  std::vector<glm::vec3> p(static_cast<std::size_t>(n));
  for (auto& v : p) v = {u(rng), u(rng), u(rng)};
  return p;
}

TEST(Kabsch, RecoversRigidMotionWithZeroRmsd) {
  auto ref = cloud(200, 1);
  glm::mat4 m = glm::rotate(glm::mat4(1), 1.1f, glm::normalize(glm::vec3(1, 2, 3)));
  std::vector<glm::vec3> mob;
  for (auto& p : ref) mob.push_back(glm::vec3(m * glm::vec4(p, 1)) + glm::vec3(5, -3, 12));
  auto fit = mol::kabsch_fit({mob, ref});
  EXPECT_LT(fit.rmsd, 1e-4);
  EXPECT_NEAR(glm::determinant(fit.transform.rotation), 1.0, 1e-9);
  mol::apply_transform(fit.transform, mob);
  EXPECT_LT(mol::rmsd_no_fit(mob, ref, {}), 1e-4);
}

TEST(Kabsch, NeverReflectsAndSelectionRestrictsTheFit) {
  auto ref = cloud(50, 2);
  std::vector<glm::vec3> mirror = ref;
  for (auto& p : mirror) p.x = -p.x;
  auto fit = mol::kabsch_fit({mirror, ref});
  EXPECT_NEAR(glm::determinant(fit.transform.rotation), 1.0, 1e-9);  // a proper rotation
  EXPECT_GT(fit.rmsd, 0.5);
  // Fitting on the first 10 atoms only: those match perfectly even if the rest moved.
  auto mob = ref;
  for (std::size_t i = 10; i < mob.size(); ++i) mob[i] += glm::vec3(3, 0, 0);
  std::vector<std::uint32_t> sel(10);
  for (std::uint32_t i = 0; i < 10; ++i) sel[i] = i;
  EXPECT_LT(mol::kabsch_fit({mob, ref}, {sel}).rmsd, 1e-5);
  const std::vector<std::uint32_t> bad{999};
  EXPECT_EQ(mol::kabsch_fit({mob, ref}, {bad}).status.code, StatusCode::invalid_input);
}

TEST(Frame, InterpolateIsLinearAndEndpointsExact) {
  mol::Frame a, b, out;
  a.positions = cloud(10, 3);
  b.positions = cloud(10, 4);
  a.time_ps = 10;
  b.time_ps = 20;
  mol::interpolate(a, b, 0.0f, out);
  EXPECT_EQ(out.positions, a.positions);
  mol::interpolate(a, b, 0.25f, out);
  EXPECT_NEAR(out.time_ps, 12.5, 1e-9);
  for (std::size_t i = 0; i < 10; ++i) EXPECT_NEAR(out.positions[i].y, 0.75f * a.positions[i].y + 0.25f * b.positions[i].y, 1e-5);
}

TEST(Frame, MakeWholeJoinsMoleculesSplitAcrossTriclinicBox) {
  mol::Frame f;
  f.box.present = true;
  f.box.lengths = {30, 30, 30};
  f.box.angles_deg = {60, 60, 90};  // rhombic dodecahedron, as adk_oplsaa / tem1
  const glm::mat3 m = f.box.matrix();
  // A water-like triple near the origin, with one atom shifted by a lattice vector.
  f.positions = {{1, 1, 1}, {1.9f, 1.2f, 1}, {0.7f, 1.8f, 1.1f}};
  auto intact = f.positions;
  f.positions[1] += m[0] - m[2];
  f.positions[2] += m[1];
  std::vector<std::uint32_t> groups = {0, 3};
  mol::make_whole(f, groups);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(glm::distance(f.positions[i], intact[i]), 0.0f, 1e-4);
  // The box matrix reproduces its lengths and angles.
  EXPECT_NEAR(glm::length(m[1]), 30, 1e-4);
  EXPECT_NEAR(std::acos(glm::dot(m[0], m[1]) / 900.0f) * 180 / M_PI, 90, 1e-3);
  EXPECT_NEAR(std::acos(glm::dot(m[1], m[2]) / 900.0f) * 180 / M_PI, 60, 1e-3);
}

TEST(Rmsf, ColoursRunFromBlueToRed) {
  std::vector<double> r = {0.0, 1.0, 2.0};
  auto c = mol::rmsf_colors(r);
  EXPECT_EQ(c[0], pack_rgbaf(0, 0, 1));
  EXPECT_EQ(c[1], pack_rgbaf(1, 1, 1));
  EXPECT_EQ(c[2], pack_rgbaf(1, 0, 0));
  EXPECT_NEAR(mol::rmsf_to_b_factor(1.0), 26.3189, 1e-3);
}

}  // namespace
}  // namespace tessera
