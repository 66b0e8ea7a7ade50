// Streamline tracking on fields with known fibres: circle arcs and a helix are followed to
// within 0.1 voxel by RK4 and RKF4(5); output is the same for any thread count; seeds outside
// the volume are reported; a seed mask of the wrong size is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tessera/dti/synthetic_fields.hpp"
#include "tessera/dti/tracking.hpp"

namespace tessera::dti {
namespace {

const Eigen::Vector3d kCentre(24, 24, 0);

TensorVolume arcs() {
  SyntheticFieldParams p;
  p.dims = {48, 48, 8};
  return circle_arc_field(p, kCentre, 6, 22);
}

TrackingParams accurate(Integrator integrator) {
  TrackingParams p;
  p.integrator = integrator;
  p.max_length_mm = 60;
  p.threads = 1;
  return p;
}

/// Largest distance of the track's points from the circle of radius r0 in plane z0 (mm).
double circle_error(const Tracks& t, std::size_t i, double r0, double z0) {
  double worst = 0;
  for (auto k = t.offsets[i]; k < t.offsets[i + 1]; ++k) {
    const Eigen::Vector3d p = t.points[k].cast<double>();
    const double r = std::hypot(p.x() - kCentre.x(), p.y() - kCentre.y());
    worst = std::max(worst, std::hypot(r - r0, p.z() - z0));
  }
  return worst;
}

class ArcTracking : public ::testing::TestWithParam<std::pair<Integrator, TensorInterpolation>> {};

TEST_P(ArcTracking, StaysWithinATenthOfAVoxelOfTheCircle) {
  const TensorVolume field = arcs();
  TrackingParams p = accurate(GetParam().first);
  p.interpolation = GetParam().second;
  SeedSpec seeds;
  seeds.kind = SeedSpec::Kind::points;
  for (double r : {9.3, 14.0, 18.6}) seeds.points.push_back(kCentre + Eigen::Vector3d(r, 0, 3.5));
  const TrackingResult res = track_streamlines(field, seeds, p);
  ASSERT_TRUE(res.status.ok()) << res.status.message;
  ASSERT_EQ(res.tracks.track_count(), 3u);
  for (std::size_t t = 0; t < 3; ++t) {
    const double r0 = seeds.points[t].x() - kCentre.x();
    const double err = circle_error(res.tracks, t, r0, 3.5);
    std::printf("arc r=%.1f: %zu points, max deviation %.4f voxel\n", r0, res.tracks.size(t), err);
    EXPECT_LT(err, 0.1) << "r=" << r0;
    EXPECT_EQ(res.stops[t].forward, StopReason::length);
    EXPECT_EQ(res.stops[t].backward, StopReason::length);
    EXPECT_GE(res.tracks.size(t), 230u);  // 2 x 60 mm at 0.5 mm
  }
}

INSTANTIATE_TEST_SUITE_P(Integrators, ArcTracking,
                         ::testing::Values(std::pair{Integrator::rk4, TensorInterpolation::trilinear},
                                           std::pair{Integrator::rkf45, TensorInterpolation::trilinear},
                                           std::pair{Integrator::rk4, TensorInterpolation::log_euclidean}));

TEST(Tracking, EulerDriftsOffTheCircleSoTheBoundDiscriminates) {
  // Euler's radial drift per step is h^2 / 2r: 240 steps on r = 9.3 leave the circle by ~3 mm.
  SeedSpec seeds;
  seeds.kind = SeedSpec::Kind::points;
  seeds.points = {kCentre + Eigen::Vector3d(9.3, 0, 3.5)};
  const TrackingResult res = track_streamlines(arcs(), seeds, accurate(Integrator::euler));
  ASSERT_EQ(res.tracks.track_count(), 1u);
  EXPECT_GT(circle_error(res.tracks, 0, 9.3, 3.5), 0.5);
}

TEST(Tracking, HelixIsFollowedByRk4AndRkf45) {
  SyntheticFieldParams fp;
  fp.dims = {40, 40, 40};
  const Eigen::Vector3d c(20, 20, 0);
  const double pitch = 24;
  const TensorVolume field = helix_field(fp, c, 5, 19, pitch);
  for (Integrator integrator : {Integrator::rk4, Integrator::rkf45}) {
    TrackingParams p = accurate(integrator);
    p.max_length_mm = 40;
    SeedSpec seeds;
    seeds.kind = SeedSpec::Kind::points;
    const double r0 = 12.2, z0 = 20;
    seeds.points.push_back(c + Eigen::Vector3d(r0, 0, z0));
    const TrackingResult res = track_streamlines(field, seeds, p);
    ASSERT_EQ(res.tracks.track_count(), 1u);
    // Along the helix through the seed, r = r0 and z - pitch * theta / 2 pi is constant
    // (theta unwrapped along the track).
    double worst = 0, zmin = 1e300, zmax = -1e300, theta = 0, last = 0;
    for (auto k = res.tracks.offsets[0]; k < res.tracks.offsets[1]; ++k) {
      const Eigen::Vector3d q = res.tracks.points[k].cast<double>() - c;
      const double a = std::atan2(q.y(), q.x());
      theta = k == res.tracks.offsets[0] ? a : theta + std::remainder(a - last, 2 * M_PI);
      last = a;
      worst = std::max(worst, std::abs(std::hypot(q.x(), q.y()) - r0));
      const double z_off = q.z() - pitch * theta / (2 * M_PI);
      zmin = std::min(zmin, z_off);
      zmax = std::max(zmax, z_off);
    }
    std::printf("helix (%s): %zu points, radial %.4f, axial spread %.4f voxel\n",
                integrator == Integrator::rk4 ? "rk4" : "rkf45", res.tracks.size(0), worst, zmax - zmin);
    EXPECT_LT(worst, 0.1);
    EXPECT_LT(zmax - zmin, 0.1);
    EXPECT_GE(res.tracks.size(0), 150u);
  }
}

TEST(Tracking, OutputIsIdenticalForOneAndFourThreads) {
  const TensorVolume field = arcs();
  SeedSpec seeds;  // every voxel above FA 0.2
  TrackingParams p;
  p.max_length_mm = 20;
  p.min_length_mm = 5;
  p.threads = 1;
  const TrackingResult a = track_streamlines(field, seeds, p);
  p.threads = 4;
  const TrackingResult b = track_streamlines(field, seeds, p);
  ASSERT_TRUE(a.status.ok());
  EXPECT_GT(a.tracks.track_count(), 1000u);
  EXPECT_EQ(a.tracks.offsets, b.tracks.offsets);
  EXPECT_TRUE(a.tracks.points == b.tracks.points);
  EXPECT_EQ(a.seed_of, b.seed_of);
  EXPECT_EQ(a.stats.stopped_by_fa, b.stats.stopped_by_fa);
  for (const auto& q : a.tracks.points) EXPECT_TRUE(q.allFinite());
}

TEST(Tracking, SeedsOutsideTheVolumeAreCountedNotTracked) {
  const TensorVolume field = arcs();
  SeedSpec seeds;
  seeds.kind = SeedSpec::Kind::sphere;
  seeds.centre = Eigen::Vector3d(46, 24, 3.5);  // straddles the x = 47.5 face
  seeds.radius_mm = 3;
  const TrackingResult r = track_streamlines(field, seeds, accurate(Integrator::rk4));
  ASSERT_TRUE(r.status.ok());
  EXPECT_GT(r.stats.seeds_outside, 0u);
  EXPECT_LT(r.stats.seeds_outside, r.stats.seeds_tried);
  std::size_t inside = 0;
  for (const auto& s : r.seeds) inside += field.grid.contains_voxel(field.grid.to_voxel(s));
  EXPECT_EQ(r.stats.seeds_outside, r.stats.seeds_tried - inside);
  EXPECT_EQ(r.stats.accepted + r.stats.rejected_short, inside);

  SeedSpec box;
  box.kind = SeedSpec::Kind::box;
  box.corner_a = Eigen::Vector3d(-5, -5, -5);
  box.corner_b = Eigen::Vector3d(-2, -2, -2);
  const TrackingResult o = track_streamlines(field, box, accurate(Integrator::rk4));
  EXPECT_EQ(o.stats.seeds_outside, o.stats.seeds_tried);
  EXPECT_EQ(o.tracks.track_count(), 0u);
}

TEST(Tracking, StopsAreCounted) {
  const TensorVolume field = arcs();  // isotropic (FA 0) inside r < 6 and outside r > 22
  SeedSpec seeds;
  seeds.kind = SeedSpec::Kind::points;
  seeds.points = {kCentre + Eigen::Vector3d(14, 0, 3.5)};
  TrackingParams p = accurate(Integrator::rk4);
  p.max_length_mm = 500;
  p.max_angle_deg = 1.0;  // a 0.5 mm step on r = 14 turns 2 degrees
  TrackingResult r = track_streamlines(field, seeds, p);
  EXPECT_EQ(r.stats.stopped_by_angle, 2u);
  p.max_angle_deg = 45;
  seeds.points = {Eigen::Vector3d(24 + 21.5, 24, 3.5)};  // radial escape impossible; arcs run into the corners
  r = track_streamlines(field, seeds, p);
  EXPECT_EQ(r.stats.stopped_by_fa + r.stats.stopped_by_outside + r.stats.stopped_by_length, 2u);
  SeedSpec straight;  // FA seeds but the tensors point out of the volume in z: a z-aligned field
  TensorVolume z = field;
  for (auto& t : z.tensors) t = Tensor6{0.3e-3f, 0, 0, 0.3e-3f, 0, 1.7e-3f};
  straight.kind = SeedSpec::Kind::points;
  straight.points = {Eigen::Vector3d(10, 10, 3.5)};
  r = track_streamlines(z, straight, p);
  EXPECT_EQ(r.stats.stopped_by_outside, 2u);
  z.mask[z.grid.index(10, 10, 6)] = 0;
  r = track_streamlines(z, straight, p);
  EXPECT_EQ(r.stats.stopped_by_mask, 1u);
}

TEST(Tracking, CancelledProgressGivesCancelled) {
  Progress progress;
  progress.cancel();
  const TrackingResult r = track_streamlines(arcs(), SeedSpec{}, TrackingParams{}, progress);
  EXPECT_EQ(r.status.code, StatusCode::cancelled);
}

TEST(Tracking, SeedMaskOfTheWrongSizeIsRefusedWithBothSizes) {
  const TensorVolume field = arcs();
  ScalarVolume mask;
  mask.grid.dims = {10, 10, 10};
  mask.values.assign(1000, 1.0f);
  SeedSpec seeds;
  seeds.kind = SeedSpec::Kind::mask;
  seeds.mask_volume = &mask;
  const TrackingResult r = track_streamlines(field, seeds);
  EXPECT_EQ(r.status.code, StatusCode::invalid_input);
  EXPECT_NE(r.status.message.find("10x10x10"), std::string::npos) << r.status.message;
  EXPECT_NE(r.status.message.find("48x48x8"), std::string::npos) << r.status.message;
  SeedSpec raw;
  raw.kind = SeedSpec::Kind::mask;
  raw.mask.assign(7, 1);
  EXPECT_EQ(track_streamlines(field, raw).status.code, StatusCode::invalid_input);
  raw.mask.assign(field.grid.voxel_count(), 0);
  raw.mask[field.grid.index(38, 24, 3)] = 1;
  const TrackingResult ok = track_streamlines(field, raw);
  EXPECT_TRUE(ok.status.ok());
  EXPECT_EQ(ok.stats.seeds_tried, 1u);
}

}  // namespace
}  // namespace tessera::dti
