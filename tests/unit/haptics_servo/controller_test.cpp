// The servo tick: passivity of the coupled hand + coupling, tracking a TEM-1 atom, and the safety
// rules (fault, unplug, release, leaving the workspace, the force limit). Simulated time at 1 kHz,
// the way the servo thread calls it, without a thread.
#include <gtest/gtest.h>

#include <memory>

#include "tessera/haptics/haptic_controller.hpp"
#include "tessera/haptics/virtual_device.hpp"
#include "tessera/io/traj/open_trajectory.hpp"
#include "tessera/mol/haptics/analytic_surface.hpp"
#include "tessera/mol/haptics/atom_path.hpp"
#include "test_paths.hpp"

namespace tessera::haptics {
namespace {

constexpr double kDt = 1e-3;

struct Rig {
  VirtualDevice* dev = nullptr;
  std::unique_ptr<HapticController> ctl;
  double now = 100.0;
  explicit Rig(const VirtualHandParams& hand, const glm::dvec3& start = glm::dvec3(0.0)) {
    auto d = std::make_unique<VirtualDevice>(hand, start);
    dev = d.get();
    ctl = std::make_unique<HapticController>(std::move(d));
  }
  void publish(const HapticInput& in) { ctl->input().publish(in); }
  const HapticOutput& step() {
    now += kDt;
    ctl->tick(now, kDt);
    ctl->output().update();
    return ctl->output().read();
  }
};

// A still target `offset` mm away, the hand not moving (follow_time 0): the only energy is what
// the spring held at the grab, and it must drain for 10 s. A sampled damper can give back a
// sliver in the tick the stylus turns (the force was computed before the turn); the passivity
// controller takes that back the next tick, so a tick never gains more than 1e-4 of what is held.
// Returns the energy left over the energy at the start; *max_rise: the largest one-tick growth as
// a fraction of the energy held.
double run_still_grab(const CouplingParams& coupling, const VirtualHandParams& hand, double* max_rise,
                      double* final_j = nullptr, double offset_mm = 5.0) {
  Rig r(hand, glm::dvec3(offset_mm, 0.0, 0.0));
  HapticInput in;
  in.coupling = coupling;
  in.map = {.scene_center_a = glm::dvec3(0.0), .mm_per_a = 1.0, .device_center_mm = glm::dvec3(0.0)};
  r.publish(in);
  // Press at the start position, then the UI's grab target: a static atom at the origin.
  r.dev->set_buttons(1);
  const HapticOutput& first = r.step();
  const std::vector<glm::dvec3> still(5, glm::dvec3(0.0));
  in.target = std::make_shared<mol::TrackingTarget>(still, 0.0, glm::dvec3(0.0), mol::TrackingParams{});
  in.target_press = first.press;
  r.publish(in);
  const double k = coupling.stiffness_n_per_mm * 1e3;
  const double fmax = std::min(coupling.max_force_n, hand.max_force_n), d0 = fmax / k;
  auto energy = [&] {
    // The hand's energy plus the clamped spring's (quadratic up to the force limit, then linear).
    const double d = glm::length(r.ctl->output().read().cursor_a) * 1e-3;  // mm_per_a 1: Å = mm
    return r.dev->energy_j() + (d <= d0 ? 0.5 * k * d * d : fmax * (d - 0.5 * d0));
  };
  // The target's 5 mm jump is caught up at max_target_speed (10 ms); from then on nothing moves
  // but the hand.
  for (int i = 0; i < 20; ++i) r.step();
  double e_prev = energy(), e0 = e_prev, rise = 0.0;
  for (int i = 0; i < 10000; ++i) {
    r.step();
    const double e = energy();
    rise = std::max(rise, (e - e_prev) / e_prev);
    e_prev = e;
  }
  *max_rise = rise;
  if (final_j) *final_j = e_prev;
  return e_prev / e0;
}

TEST(HapticController, CoupledSystemIsPassiveOverTenSeconds) {
  const VirtualHandParams hand{.follow_time_s = 0.0};
  double rise = 0.0, final_j = 0.0;
  // 3 mm: below the force limit (0.8 N/mm x 3 mm < 3 N), where the spring is all there is.
  run_still_grab({}, hand, &rise, &final_j, 3.0);
  EXPECT_LE(rise, 1e-4) << "energy grew in one tick with no input";
  // It settles where the coupling and the hand's grip balance, x = 3 mm k_h / (k + k_h).
  const double k = CouplingParams{}.stiffness_n_per_mm * 1e3, kh = hand.hand_stiffness_n_per_mm * 1e3;
  const double x = 3e-3 * kh / (k + kh);
  EXPECT_NEAR(final_j, 0.5 * k * x * x + 0.5 * kh * (3e-3 - x) * (3e-3 - x), 1e-9);
  // 5 mm saturates the force at first: the same holds through the clamp.
  EXPECT_LT(run_still_grab({}, hand, &rise), 1.0);
  EXPECT_LE(rise, 1e-4);
}

TEST(HapticController, PassivityControllerTamesAStiffUndampedCoupling) {
  // Light stylus, stiff spring, no damping anywhere: the sampled spring pumps energy in (the
  // observer's reason to exist) ...
  const VirtualHandParams hand{.mass_kg = 0.05, .hand_stiffness_n_per_mm = 0.0, .hand_damping_n_s_per_mm = 0.0,
                               .follow_time_s = 0.0, .max_force_n = 100.0, .max_stiffness_n_per_mm = 10.0};
  CouplingParams c{.stiffness_n_per_mm = 5.0, .damping_n_s_per_mm = 0.0, .max_force_n = 100.0, .passivity = false};
  double rise = 0.0;
  EXPECT_GT(run_still_grab(c, hand, &rise), 10.0) << "without the controller the energy should grow";
  EXPECT_GT(rise, 1e-2);
  // ... and with the controller it never exceeds what the grab stored.
  c.passivity = true;
  const double left = run_still_grab(c, hand, &rise);
  EXPECT_LE(left, 1.0 + 1e-9);
}

HapticInput tracking_input() {
  HapticInput in;
  in.map = {.scene_center_a = glm::dvec3(0.0), .mm_per_a = 1.0, .device_center_mm = glm::dvec3(0.0)};
  return in;
}

TEST(HapticController, ReleasingTheButtonReleasesTheForceOnThatTick) {
  Rig r({}, glm::dvec3(3.0, 0.0, 0.0));
  HapticInput in = tracking_input();
  r.publish(in);
  r.dev->set_buttons(1);
  const std::uint64_t press = r.step().press;
  in.target = std::make_shared<mol::TrackingTarget>(std::vector<glm::dvec3>(3, glm::dvec3(0.0)), 0.0, glm::dvec3(0.0),
                                                    mol::TrackingParams{});
  in.target_press = press;
  r.publish(in);
  EXPECT_GT(glm::length(r.step().force_n), 1.0);  // 3 mm at 0.5 N/mm
  r.dev->set_buttons(0);
  const HapticOutput& out = r.step();
  EXPECT_EQ(out.force_n, glm::dvec3(0.0));
  EXPECT_EQ(r.dev->applied_force_n(), glm::dvec3(0.0));
  EXPECT_FALSE(out.grabbed);
}

TEST(HapticController, UnplugMidGrabZeroesTheForceAndSaysWhy) {
  Rig r({}, glm::dvec3(3.0, 0.0, 0.0));
  HapticInput in = tracking_input();
  r.publish(in);
  r.dev->set_buttons(1);
  r.step();
  r.dev->set_hand(glm::dvec3(10.0, 0.0, 0.0));  // the user pulls away from the press point
  for (int i = 0; i < 50; ++i) r.step();
  EXPECT_GT(glm::length(r.step().force_n), 0.01);  // held at the press point
  r.dev->unplug("SpaceNavigator unplugged");
  const HapticOutput& out = r.step();
  EXPECT_EQ(out.force_n, glm::dvec3(0.0));
  EXPECT_FALSE(out.connected);
  EXPECT_STREQ(out.fault, "SpaceNavigator unplugged");
  EXPECT_EQ(out.faults, 1u);
}

TEST(HapticController, APathLeavingTheWorkspaceReleasesTheGrab) {
  Rig r({}, glm::dvec3(0.0));
  HapticInput in = tracking_input();
  in.clock = {.frame = 0.0, .wall_s = r.now, .fps = 100.0, .last_frame = 1.0};
  r.publish(in);
  r.dev->set_buttons(1);
  const std::uint64_t press = r.step().press;
  // The atom jumps 1000 Å in one frame (a wrapped coordinate nobody unwrapped).
  in.target = std::make_shared<mol::TrackingTarget>(std::vector<glm::dvec3>{glm::dvec3(0.0), glm::dvec3(1000.0, 0, 0)}, 0.0,
                                                    glm::dvec3(0.0), mol::TrackingParams{.motion_scale = 1.0});
  in.target_press = press;
  r.publish(in);
  HapticOutput out;
  for (int i = 0; i < 20; ++i) out = r.step();
  EXPECT_EQ(out.force_n, glm::dvec3(0.0));
  EXPECT_FALSE(out.grabbed);
  EXPECT_NE(std::string(out.fault).find("leaves the device workspace"), std::string::npos);
  EXPECT_LE(r.ctl->max_force_n(), 3.0 + 1e-12);
}

TEST(HapticController, ForceNeverExceedsTheLimit) {
  Rig r({.max_force_n = 2.0}, glm::dvec3(60.0, 0.0, 0.0));
  HapticInput in = tracking_input();
  in.coupling.stiffness_n_per_mm = 5.0;  // 60 mm at 5 N/mm would be 300 N
  r.publish(in);
  r.dev->set_buttons(1);
  const std::uint64_t press = r.step().press;
  in.target = std::make_shared<mol::TrackingTarget>(std::vector<glm::dvec3>(2, glm::dvec3(0.0)), 0.0, glm::dvec3(0.0),
                                                    mol::TrackingParams{});
  in.target_press = press;
  r.publish(in);
  for (int i = 0; i < 3000; ++i) EXPECT_LE(glm::length(r.step().force_n), 2.0 + 1e-12);
  EXPECT_NEAR(r.ctl->max_force_n(), 2.0, 1e-9);
}

// Must reach: the virtual device follows a TEM-1 active-site atom (Ser70 OG) within 0.1 Å in the
// magnified space, at the default stiffness, the trajectory played at the player's default 10
// frames per second, the virtual hand at its defaults (100 g, a light hold that follows).
TEST(HapticController, VirtualDeviceFollowsATem1AtomWithinATenthOfAnAngstrom) {
  const auto dir = test::shared_data("mol/traj/tem1");
  auto reader = io::open_trajectory(dir / "tem1_water_40ps.xtc");
  const std::size_t ser70_og = 716;
  const mol::AtomPath path = mol::extract_atom_path(*reader, ser70_og);
  ASSERT_TRUE(path.status.ok()) << path.status.message;
  ASSERT_EQ(path.positions.size(), 200u);

  for (auto interp : {mol::PathInterpolation::linear, mol::PathInterpolation::cubic}) {
    Bounds b;
    for (const auto& p : path.positions) b.add(p);
    VirtualDevice probe;
    Rig r({});
    HapticInput in;
    in.map = fit_workspace(b, probe.info().caps);
    in.map.mm_per_a = 2.5;  // a ~50 Å protein fitted into a 120 mm workspace
    r.publish(in);
    r.dev->set_buttons(1);
    const std::uint64_t press = r.step().press;
    const glm::dvec3 grab = r.ctl->output().read().press_point_a;
    in.target = std::make_shared<mol::TrackingTarget>(path.positions, 0.0, grab,
                                                      mol::TrackingParams{.interpolation = interp});
    in.target_press = press;
    in.clock = {.frame = 0.0, .wall_s = r.now, .fps = 10.0, .last_frame = 199.0};
    r.publish(in);
    double max_error = 0.0, span = 0.0;
    for (int i = 0; i < 20500; ++i) {
      const HapticOutput& out = r.step();
      max_error = std::max(max_error, out.tracking_error_a);
      span = std::max(span, glm::length(out.target_a - grab));
    }
    EXPECT_GT(span, 4.0) << "the magnified atom should travel several Å";
    // Cubic (the default) is followed within 0.1 Å; linear's velocity kinks at every frame are
    // beyond a 100 g hand's bandwidth at 10 frames/s (docs/haptics.md has both figures).
    if (interp == mol::PathInterpolation::cubic) EXPECT_LT(max_error, 0.1);
    else EXPECT_GT(max_error, 0.2);
    RecordProperty(std::string("max_error_") + to_string(interp), std::to_string(max_error));
    std::printf("%s: max tracking error %.4f Å over a %.2f Å excursion\n", to_string(interp), max_error, span);
  }
}

}  // namespace
}  // namespace tessera::haptics

namespace tessera::haptics {
namespace {

// feel mode through the servo tick: the hand pushes 2 mm into a plane; the device settles where
// the contact spring balances the hand's grip, pushed back along the normal, and stays passive.
TEST(HapticController, FeelModePushesBackAlongThePlaneNormal) {
  const VirtualHandParams hand{.hand_stiffness_n_per_mm = 0.2, .follow_time_s = 0.0};
  Rig r(hand, glm::dvec3(0.0, 0.0, 3.0));
  mol::haptics::PlaneSurface plane(glm::dvec3(0.0), glm::dvec3(0.0, 0.0, 1.0));
  HapticInput in;
  in.coupling.mode = HapticMode::feel;
  in.map = {.scene_center_a = glm::dvec3(0.0), .mm_per_a = 2.0, .device_center_mm = glm::dvec3(0.0)};
  in.contact = std::make_shared<mol::haptics::ProxyContact>(plane, mol::haptics::HapticContactParams{.stiffness = 1.0, .friction = false});
  r.publish(in);
  r.dev->set_hand(glm::dvec3(0.0, 0.0, -2.0));  // 2 mm below the plane (z = 0 in both spaces)
  HapticOutput out;
  for (int i = 0; i < 5000; ++i) out = r.step();
  ASSERT_TRUE(out.in_contact);
  // Contact stiffness 1 N/Å at 2 mm/Å = 0.5 N/mm against the grip 0.2 N/mm pulling to -2 mm:
  // equilibrium z = -2 * 0.2 / (0.5 + 0.2) mm.
  const double z = -2.0 * 0.2 / 0.7;
  EXPECT_NEAR(out.cursor_a.z * 2.0, z, 1e-3);
  EXPECT_NEAR(out.force_n.z, -0.5 * z, 1e-3);
  EXPECT_NEAR(out.force_n.x, 0.0, 1e-9);
  EXPECT_NEAR(out.proxy_a.z, 0.0, 1e-9);  // the proxy stays on the plane
  // Hitting an undamped sampled wall creates a little energy; the controller takes it back.
  EXPECT_GE(r.ctl->passivity().energy_j(), -1e-9);
  EXPECT_GT(r.ctl->passivity().min_deficit_j(), -1e-4);
}

}  // namespace
}  // namespace tessera::haptics
