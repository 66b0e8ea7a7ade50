// The grabbed atom's target: interpolation between frames, magnification about the grab point,
// smoothing, and the path read from a trajectory (unwrapped across the cell).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tessera/mol/haptics/atom_path.hpp"
#include "tessera/mol/haptics/tracking_target.hpp"

namespace tessera::mol {
namespace {

std::vector<glm::dvec3> zigzag() { return {{0, 0, 0}, {1, 0, 0}, {1, 2, 0}, {3, 2, 1}, {3, 0, 1}}; }

TEST(TrackingTarget, LinearIsExactAtFramesAndMidpoints) {
  const auto p = zigzag();
  const TrackingTarget t(p, 0.0, p[0], {.motion_scale = 1.0, .interpolation = PathInterpolation::linear});
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(t.atom_at(double(i)), p[i]);
  const glm::dvec3 mid = t.atom_at(2.5);
  EXPECT_NEAR(mid.x, 2.0, 1e-12);
  EXPECT_NEAR(mid.y, 2.0, 1e-12);
  EXPECT_NEAR(mid.z, 0.5, 1e-12);
  EXPECT_EQ(t.atom_at(-3.0), p.front());  // clamped, never extrapolated
  EXPECT_EQ(t.atom_at(99.0), p.back());
  EXPECT_EQ(t.atom_at(std::nan("")), p.front());
}

TEST(TrackingTarget, MagnifiesMotionAboutTheGrabPoint) {
  const auto p = zigzag();
  const glm::dvec3 grab_point(10, 20, 30);
  const TrackingTarget t(p, 1.0, grab_point, {.motion_scale = 4.0, .interpolation = PathInterpolation::linear});
  EXPECT_EQ(t.at(1.0), grab_point);  // grabbed where the stylus was
  for (double f : {0.0, 0.3, 2.0, 3.7}) {
    const glm::dvec3 want = grab_point + 4.0 * (t.atom_at(f) - p[1]);
    EXPECT_NEAR(glm::length(t.at(f) - want), 0.0, 1e-12) << f;
  }
}

TEST(TrackingTarget, CubicPassesThroughFramesWithContinuousVelocity) {
  const auto p = zigzag();
  const TrackingTarget t(p, 0.0, p[0], {.motion_scale = 1.0, .interpolation = PathInterpolation::cubic});
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_NEAR(glm::length(t.atom_at(double(i)) - p[i]), 0.0, 1e-12);
  for (int i = 1; i + 1 < int(p.size()); ++i) {
    const glm::dvec3 before = t.derivative(i - 1e-9), after = t.derivative(i + 1e-9);
    EXPECT_NEAR(glm::length(before - after), 0.0, 1e-6) << "velocity jumps at frame " << i;
    // Catmull-Rom tangent: half the chord between the neighbours.
    EXPECT_NEAR(glm::length(after - 0.5 * (p[i + 1] - p[i - 1])), 0.0, 1e-6);
  }
  // The derivative is the derivative: a finite difference agrees.
  const double f = 2.3, h = 1e-6;
  const glm::dvec3 fd = (t.at(f + h) - t.at(f - h)) / (2 * h);
  EXPECT_NEAR(glm::length(fd - t.derivative(f)), 0.0, 1e-6);
  // Linear: velocity jumps at a corner.
  const TrackingTarget lin(p, 0.0, p[0], {.motion_scale = 1.0, .interpolation = PathInterpolation::linear});
  EXPECT_GT(glm::length(lin.derivative(1 - 1e-9) - lin.derivative(1 + 1e-9)), 1.0);
}

TEST(SmoothPath, KeepsLinesAndFlattensNoise) {
  std::vector<glm::dvec3> line, noisy;
  for (int i = 0; i < 50; ++i) {
    line.push_back({0.5 * i, -0.25 * i, 1.0});
    noisy.push_back({0.0, (i % 2) ? 1.0 : -1.0, 0.0});
  }
  const auto l = smooth_path(line, 3);
  for (std::size_t i = 0; i < line.size(); ++i) EXPECT_NEAR(glm::length(l[i] - line[i]), 0.0, 1e-12);
  const auto n = smooth_path(noisy, 5);  // 11 frames: ±1 averages to ±1/11
  for (std::size_t i = 5; i + 5 < n.size(); ++i) EXPECT_NEAR(std::abs(n[i].y), 1.0 / 11.0, 1e-12);
  EXPECT_EQ(smooth_path(noisy, 0), noisy);
  EXPECT_EQ(n.front(), noisy.front());  // the ends keep their place
}

// An in-memory trajectory: one atom crossing the periodic wall of a 10 Å cell.
class WrappingReader final : public TrajectoryReader {
 public:
  std::size_t frame_count() const override { return 12; }
  std::size_t atom_count() const override { return 2; }
  const char* format() const override { return "test"; }
  void read_frame(std::size_t i, Frame& out) override {
    out.index = i;
    out.time_ps = 0.5 * double(i);
    out.box.present = true;
    out.box.lengths = {10.f, 10.f, 10.f};
    const float x = std::fmod(8.0f + 0.7f * float(i), 10.0f);  // 8.0, 8.7, ... wraps to 0.x
    out.positions = {{1, 1, 1}, {x, 5, 5}};
    if (i == broken_) throw Error(StatusCode::parse_error, "frame 9 at byte 99: truncated");
  }
  std::size_t broken_ = 1000;
};

TEST(AtomPath, IsUnwrappedAcrossThePeriodicWall) {
  WrappingReader r;
  const AtomPath path = extract_atom_path(r, 1);
  ASSERT_TRUE(path.status.ok()) << path.status.message;
  ASSERT_EQ(path.positions.size(), 12u);
  EXPECT_NEAR(path.frame_dt_ps, 0.5, 1e-12);
  EXPECT_EQ(path.unwrapped_jumps, 1u);
  for (std::size_t i = 0; i < 12; ++i) EXPECT_NEAR(path.positions[i].x, 8.0 + 0.7 * double(i), 1e-4) << i;
}

TEST(AtomPath, StopsAtTheLastGoodFrameAndSaysSo) {
  WrappingReader r;
  r.broken_ = 9;
  const AtomPath path = extract_atom_path(r, 1);
  EXPECT_EQ(path.status.code, StatusCode::parse_error);
  EXPECT_EQ(path.positions.size(), 9u);
  EXPECT_NE(path.status.message.find("path ends at frame 9"), std::string::npos) << path.status.message;
  const AtomPath bad = extract_atom_path(r, 7);
  EXPECT_EQ(bad.status.code, StatusCode::invalid_input);
  EXPECT_TRUE(bad.positions.empty());
}

}  // namespace
}  // namespace tessera::mol
