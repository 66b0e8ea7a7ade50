// Tubelet geometry (thesis §3.7.3, docs/tubelets.md): radii from the minor eigenvalues, the local
// frame from the left ellipse, rho_right wrapped so a tube never turns by half a turn at an
// eigenvector sign flip, the cut reach dl of eq. 3.10, and joints without cracks: where two
// tubelets meet, the surface of one on the shared cutting plane is the surface of the other.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "tessera/dti/synthetic_tracks.hpp"
#include "tessera/dti/tubelets.hpp"

using namespace tessera;
using namespace tessera::dti;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A tensor with eigenvalues l along the frame columns (e1, e2, e3).
Tensor6 tensor(const Eigen::Matrix3d& frame, const Eigen::Vector3d& l) {
  return Tensor6::from_matrix(frame * l.asDiagonal() * frame.transpose());
}

Eigen::Matrix3d frame_about_x(double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()).toRotationMatrix();
}

SyntheticTracks straight(int points, double step, double twist_per_point, const Eigen::Vector3d& l) {
  SyntheticTracks s;
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < points; ++i) {
    pts.emplace_back(float(i * step), 0.0f, 0.0f);
    s.tensors.push_back(tensor(frame_about_x(i * twist_per_point), l));
  }
  s.tracks.add(pts);
  return s;
}

Eigen::Vector3d world_dir(const Tubelet& t, const Eigen::Vector3d& local) { return t.orientation * local; }

}  // namespace

TEST(Tubelets, StraightTrackWithCircularSectionIsACylinder) {
  const Eigen::Vector3d l(1.6e-3, 0.4e-3, 0.4e-3);
  const SyntheticTracks s = straight(3, 2.0, 0.0, l);
  const auto tb = build_tubelets(s.tracks, s.tensors, {.normalisation = RadiusNormalisation::per_track});
  ASSERT_EQ(tb.size(), 2u);
  for (const Tubelet& t : tb) {
    EXPECT_NEAR(t.length, 2.0, 1e-6);
    EXPECT_NEAR(t.r1_left, 0.5, 1e-6);  // 1 mm * sqrt(0.4 / 1.6)
    EXPECT_NEAR(t.r2_right, 0.5, 1e-6);
    EXPECT_NEAR(world_dir(t, {1, 0, 0}).x(), 1.0, 1e-9);
    EXPECT_NEAR(t.normal_left.x(), -1.0, 1e-9);
    EXPECT_NEAR(t.normal_right.x(), 1.0, 1e-9);
    EXPECT_NEAR(t.dl_left, 0.0, 1e-9);
    EXPECT_NEAR(t.length_total(), 2.0, 1e-6);
    EXPECT_NEAR(tubelet_radius(t, 0.3, 1.1), 0.5, 1e-9);
  }
  EXPECT_NEAR(tb[0].center.x(), 1.0, 1e-6);
  EXPECT_NEAR(tb[1].center.x(), 3.0, 1e-6);
}

TEST(Tubelets, RadiiFollowTheMinorEigenvaluesAndTheMapping) {
  const Eigen::Vector3d l(2.0e-3, 0.8e-3, 0.2e-3);
  const SyntheticTracks s = straight(2, 1.0, 0.0, l);
  const auto sq = build_tubelets(s.tracks, s.tensors, {.radius_scale = 2.0});
  ASSERT_EQ(sq.size(), 1u);
  EXPECT_NEAR(sq[0].r1_left, 2.0 * std::sqrt(0.4), 1e-6);
  EXPECT_NEAR(sq[0].r2_left, 2.0 * std::sqrt(0.1), 1e-6);
  const auto lin = build_tubelets(s.tracks, s.tensors, {.radius_scale = 2.0, .mapping = RadiusMapping::linear_eigenvalue});
  EXPECT_NEAR(lin[0].r1_left, 0.8, 1e-6);
  EXPECT_NEAR(lin[0].r2_left, 0.2, 1e-6);
  const auto floor = build_tubelets(s.tracks, s.tensors, {.radius_scale = 0.1, .min_radius = 0.05});
  EXPECT_NEAR(floor[0].r2_left, 0.05, 1e-9);  // 0.1 * sqrt(0.1) = 0.032 is raised to the floor
  // Axis 1 (r1, from e2) lies along the local y, which is e2 (here world y) for the left end.
  EXPECT_NEAR(std::abs(world_dir(sq[0], {0, 1, 0}).y()), 1.0, 1e-6);
}

// A typical white-matter tensor gets the documented 0.2-0.5 mm with the defaults.
TEST(Tubelets, DefaultsGiveSubMillimetreRadiiForBrainTensors) {
  SyntheticTracks s = straight(2, 1.0, 0.0, {1.7e-3, 0.4e-3, 0.3e-3});
  s.tensors.push_back(tensor(Eigen::Matrix3d::Identity(), {3.0e-3, 3.0e-3, 3.0e-3}));  // CSF elsewhere
  s.tracks.add({Eigen::Vector3f(0, 5, 0)});
  const auto tb = build_tubelets(s.tracks, s.tensors);
  ASSERT_EQ(tb.size(), 1u);
  EXPECT_NEAR(tb[0].r1_left, std::sqrt(0.4 / 3.0), 1e-6);
  EXPECT_GT(tb[0].r2_left, 0.2);
  EXPECT_LT(tb[0].r1_left, 0.5);
}

// e2 turns by 3 deg per point: each rho_right is 3 deg, whatever signs the solver gave e2/e3.
TEST(Tubelets, SlowlyTurningSectionGivesSmallRho) {
  const SyntheticTracks s = straight(31, 0.5, 3.0 * kPi / 180.0, {1.7e-3, 0.7e-3, 0.2e-3});
  const auto tb = build_tubelets(s.tracks, s.tensors);
  ASSERT_EQ(tb.size(), 30u);
  for (const Tubelet& t : tb) EXPECT_NEAR(t.rho_right, 3.0 * kPi / 180.0, 1e-4);
}

// A turn of 100 deg between two points is the same ellipse as -80 deg: the tube takes the short way.
TEST(Tubelets, RhoIsWrappedIntoTheHalfTurnAroundZero) {
  const SyntheticTracks s = straight(2, 1.0, 100.0 * kPi / 180.0, {1.7e-3, 0.7e-3, 0.2e-3});
  const auto tb = build_tubelets(s.tracks, s.tensors);
  ASSERT_EQ(tb.size(), 1u);
  EXPECT_NEAR(tb[0].rho_right, -80.0 * kPi / 180.0, 1e-4);
  EXPECT_GT(tb[0].rho_right, -kPi / 2);
  EXPECT_LE(tb[0].rho_right, kPi / 2);
}

// A bend by alpha: each cutting plane bisects the joint, so a circular tube of radius r reaches
// r tan(alpha / 2) past the ellipse centre (eq. 3.10's dl) and l_total = l + dl_l + dl_r.
TEST(Tubelets, BentTrackCutsOnTheBisectingPlane) {
  const double alpha = 40.0 * kPi / 180.0;
  SyntheticTracks s;
  const Eigen::Vector3d d1(1, 0, 0), d2(std::cos(alpha), std::sin(alpha), 0);
  const Eigen::Vector3d p1 = 3.0 * d1, p2 = p1 + 3.0 * d2;
  s.tracks.add({Eigen::Vector3f(0, 0, 0), p1.cast<float>(), p2.cast<float>()});
  for (const Eigen::Vector3d& e1 : {d1, d1, d2}) {
    Eigen::Matrix3d f;
    f << e1, Eigen::Vector3d::UnitZ().cross(e1), Eigen::Vector3d::UnitZ();
    s.tensors.push_back(tensor(f, {1.6e-3, 0.4e-3, 0.4e-3}));
  }
  const auto tb = build_tubelets(s.tracks, s.tensors, {.normalisation = RadiusNormalisation::per_track});
  ASSERT_EQ(tb.size(), 2u);
  EXPECT_NEAR(tb[0].dl_left, 0.0, 1e-9);
  EXPECT_NEAR(tb[0].dl_right, 0.5 * std::tan(alpha / 2), 1e-6);
  EXPECT_NEAR(tb[1].dl_left, 0.5 * std::tan(alpha / 2), 1e-6);
  EXPECT_NEAR(tb[0].length_total(), 3.0 + 0.5 * std::tan(alpha / 2), 1e-6);
  const Eigen::Vector3d n0 = world_dir(tb[0], tb[0].normal_right), n1 = world_dir(tb[1], tb[1].normal_left);
  EXPECT_NEAR((n0 + n1).norm(), 0.0, 1e-9);  // one plane, seen from either side
  EXPECT_NEAR(n0.dot((d1 + d2).normalized()), 1.0, 1e-9);
}

// On a twisting elliptical helix: the right end ellipse of tubelet k, carried onto the joint plane,
// is the left end ellipse of k+1 carried there (axes parallel, same lengths), the two cutting
// planes are one plane, and points of k's surface on that plane are on k+1's surface.
TEST(Tubelets, ConsecutiveTubeletsJoinOnTheirSharedPlane) {
  SyntheticTracks s;
  add_helix(s, {.radius = 6.0, .pitch = 5.0, .turns = 1.25, .points_per_turn = 16, .twist_turns = 1.5,
                .eigenvalues = {1.7e-3, 0.9e-3, 0.15e-3}});
  const auto tb = build_tubelets(s.tracks, s.tensors, {.radius_scale = 1.5});
  ASSERT_EQ(tb.size(), std::size_t(s.tracks.size(0) - 1));
  int sampled = 0;
  for (std::size_t k = 0; k + 1 < tb.size(); ++k) {
    const Tubelet& a = tb[k];
    const Tubelet& b = tb[k + 1];
    EXPECT_NEAR(a.r1_right, b.r1_left, 1e-9);
    EXPECT_NEAR(a.r2_right, b.r2_left, 1e-9);
    EXPECT_GT(a.r1_left, 1.5 * a.r2_left);  // clearly elliptical
    const Eigen::Vector3d joint = a.center + world_dir(a, {0.5 * a.length, 0, 0});
    EXPECT_NEAR((joint - (b.center - world_dir(b, {0.5 * b.length, 0, 0}))).norm(), 0.0, 1e-5);
    const Eigen::Vector3d n = world_dir(a, a.normal_right);
    EXPECT_NEAR((n + world_dir(b, b.normal_left)).norm(), 0.0, 1e-9);
    // Ellipse axes carried onto the plane normal to n.
    const Eigen::Vector3d ua = Eigen::Quaterniond::FromTwoVectors(world_dir(a, {1, 0, 0}), n) *
                               world_dir(a, {0, std::cos(a.rho_right), std::sin(a.rho_right)});
    const Eigen::Vector3d ub = Eigen::Quaterniond::FromTwoVectors(world_dir(b, {1, 0, 0}), n) * world_dir(b, {0, 1, 0});
    EXPECT_NEAR(std::abs(ua.dot(ub)), 1.0, 1e-9) << "joint " << k;
    // The cut curves: along 24 directions in the plane, the point of a's surface (bisection on
    // eq. 3.9) lies on b's surface and between both tubelets' planes.
    const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
    for (int i = 0; i < 24; ++i) {
      const double psi = 2.0 * kPi * i / 24.0;
      const Eigen::Vector3d dir = std::cos(psi) * u + std::sin(psi) * v;
      double lo = 0.0, hi = 4.0 * std::max(a.r1_right, a.r2_right);
      for (int it = 0; it < 80; ++it) {
        const double mid = 0.5 * (lo + hi);
        (tubelet_radial_distance(a, joint + mid * dir) < 0 ? lo : hi) = mid;
      }
      const Eigen::Vector3d p = joint + lo * dir;
      EXPECT_NEAR(tubelet_radial_distance(b, p), 0.0, 1e-6) << "joint " << k << " direction " << i;
      EXPECT_TRUE(tubelet_between_planes(a, p, 1e-6));
      EXPECT_TRUE(tubelet_between_planes(b, p, 1e-6));
      ++sampled;
    }
  }
  EXPECT_GT(sampled, 400);
}

TEST(Tubelets, GpuRecordIs92BytesAgainstTheThesis644) {
  EXPECT_EQ(TubeletArrays::bytes_per_tubelet, 92u);
  SyntheticTracks s;
  add_helix(s, {});
  const auto tb = build_tubelets(s.tracks, s.tensors);
  const TubeletArrays a = to_arrays(tb, glm::dvec3(1.0, 2.0, 3.0));
  ASSERT_EQ(a.size(), tb.size());
  EXPECT_EQ(a.colors.size(), 2 * tb.size());
  EXPECT_NEAR(a.center_length[0].x, tb[0].center.x() - 1.0, 1e-4);
  EXPECT_NEAR(glm::length(a.orientation[3]), 1.0f, 1e-6f);
}

TEST(Tubelets, ColoursByDirectionAndWestin) {
  const Eigen::Matrix3d f = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();  // e1 = y
  const Rgba d = tensor_color(tensor(f, {1.7e-3, 0.3e-3, 0.2e-3}), TubeletColoring::direction);
  EXPECT_GT(green(d), 250);
  EXPECT_LT(red(d), 5);
  const Rgba lin = tensor_color(tensor(f, {1.7e-3, 0.1e-3, 0.1e-3}), TubeletColoring::westin);
  EXPECT_GT(green(lin), 200);
  EXPECT_LT(red(lin), 60);
  const Rgba pla = tensor_color(tensor(f, {1.0e-3, 1.0e-3, 0.05e-3}), TubeletColoring::westin);
  EXPECT_GT(red(pla), 200);
  EXPECT_GT(green(pla), 200);
  const Rgba sph = tensor_color(tensor(f, {1.0e-3, 1.0e-3, 1.0e-3}), TubeletColoring::westin);
  EXPECT_GT(red(sph), 250);
  EXPECT_LT(green(sph), 5);
}

TEST(Tubelets, StreamlinesHaveOneSegmentPerPointPair) {
  SyntheticTracks s;
  add_helix(s, {.turns = 1.0, .points_per_turn = 10});
  add_helix(s, {.turns = 0.5, .points_per_turn = 10});
  const StreamlineArrays l = build_streamlines(s.tracks, s.tensors, TubeletColoring::direction);
  EXPECT_EQ(l.colors.size(), (s.tracks.size(0) - 1) + (s.tracks.size(1) - 1));
  EXPECT_EQ(l.positions.size(), 2 * l.colors.size());
}
