// The hand-over between the UI thread and the servo thread: no torn values, no lost ownership,
// the real 1 kHz loop running the controller while the "UI" publishes and reads as fast as it can.
// Built a second time under ThreadSanitizer (scripts/tsan.sh), where a data race fails the run.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <memory>
#include <thread>

#include "tessera/haptics/haptic_controller.hpp"
#include "tessera/haptics/servo_loop.hpp"
#include "tessera/haptics/virtual_device.hpp"

namespace tessera::haptics {
namespace {

struct Stamp {
  std::array<std::uint64_t, 16> v{};
};

TEST(TripleBuffer, ReaderNeverSeesATornOrOlderValue) {
  TripleBuffer<Stamp> tb;
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (std::uint64_t i = 1; i <= 200000; ++i) {
      Stamp& s = tb.write_slot();
      s.v.fill(i);
      tb.publish();
    }
    done = true;
  });
  std::uint64_t last = 0, changes = 0;
  bool torn = false, backwards = false;
  for (bool finished = false; !finished;) {
    finished = done.load();  // after the writer's last publish: this round's update sees it
    if (tb.update()) ++changes;
    const Stamp& s = tb.read();
    for (auto x : s.v) torn |= (x != s.v[0]);
    backwards |= s.v[0] < last;
    last = s.v[0];
  }
  writer.join();
  EXPECT_FALSE(torn);
  EXPECT_FALSE(backwards);
  EXPECT_EQ(last, 200000u);  // the final value always arrives
  EXPECT_GT(changes, 0u);
}

TEST(SampleRing, DeliversEverySampleInOrderUntilFull) {
  SampleRing<std::uint64_t, 1024> ring;
  std::atomic<bool> done{false};
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < 100000;)
      if (ring.push(i)) ++i;
    done = true;
  });
  std::uint64_t next = 0;
  bool in_order = true;
  while (!done.load() || next < 100000)
    ring.drain([&](std::uint64_t x) {
      in_order &= (x == next);
      ++next;
    });
  producer.join();
  EXPECT_TRUE(in_order);
  EXPECT_EQ(next, 100000u);
}

TEST(ServoLoop, RunsTheControllerWhileTheUiPublishes) {
  auto dev = std::make_unique<VirtualDevice>();
  VirtualDevice* vd = dev.get();
  HapticController ctl(std::move(dev));
  ServoLoop loop;
  loop.start([&](double now, double dt) { ctl.tick(now, dt); }, {.realtime = false});
  const std::vector<glm::dvec3> path{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  std::uint64_t seen_press = 0, samples = 0;
  bool grabbed_seen = false;
  const double t_end = steady_seconds() + 0.4;
  int round = 0;
  while (steady_seconds() < t_end) {
    ++round;
    vd->set_hand(glm::dvec3(0.01 * (round % 100), 0, 0));
    vd->set_buttons((round / 200) % 2);  // press and release every few hundred rounds
    if (ctl.output().update()) {
      const HapticOutput& out = ctl.output().read();
      grabbed_seen |= out.grabbed;
      if (out.press != seen_press) {
        // Answer the press the way the workspace does: a fresh target tagged with its number.
        seen_press = out.press;
        HapticInput& in = ctl.input().write_slot();
        in.target = std::make_shared<mol::TrackingTarget>(path, 0.0, out.press_point_a, mol::TrackingParams{});
        in.target_press = seen_press;
        in.clock = {.frame = 0.0, .wall_s = steady_seconds(), .fps = 10.0, .last_frame = 3.0};
        ctl.input().publish();
      }
    }
    samples += ctl.samples().drain([](const HapticSample&) {}) > 0;
    std::this_thread::yield();
  }
  loop.stop();
  const ServoStats st = loop.stats();
  EXPECT_GT(st.ticks, 100u);  // a loose floor: rates are a benchmark's business, not a test's
  EXPECT_GT(seen_press, 0u);
  EXPECT_TRUE(grabbed_seen);
  EXPECT_GT(samples, 0u);
}

}  // namespace
}  // namespace tessera::haptics
