#include "tessera/haptics/servo_loop.hpp"

#include <pthread.h>
#include <sched.h>

#include <chrono>
#include <algorithm>
#include <cmath>

namespace tessera::haptics {

using Clock = std::chrono::steady_clock;

double steady_seconds() { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); }

void ServoLoop::start(Tick tick, const ServoParams& params) {
  stop();
  tick_ = std::move(tick);
  params_ = params;
  stop_.store(false);
  ticks_.store(0);
  overruns_.store(0);
  seconds_.store(0.0);
  max_jitter_us_.store(0.0);
  for (auto& b : histogram_) b.store(0, std::memory_order_relaxed);
  thread_ = std::thread([this] { run(); });
}

void ServoLoop::stop() {
  if (!thread_.joinable()) return;
  stop_.store(true);
  thread_.join();
}

void ServoLoop::run() {
  if (params_.realtime) {
    sched_param sp{};
    sp.sched_priority = sched_get_priority_min(SCHED_FIFO) + 10;
    realtime_.store(pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp) == 0);
  }
  const double nominal_s = 1.0 / params_.rate_hz;
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(nominal_s));
  auto micros = [](double us) { return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double, std::micro>(us)); };
  // The spin follows the jitter itself: every 256 ticks, when the 99th percentile of the period
  // error is above 100 µs the spin grows (a virtual machine may take 300 µs to wake an idle vCPU,
  // and a busy one is descheduled less), when it is below 30 µs it shrinks back towards spin_us.
  double spin_us = params_.spin_us;
  std::array<float, 256> window{};
  std::size_t n_window = 0;
  const Clock::time_point t0 = Clock::now();
  Clock::time_point next = t0, last = t0;
  bool first = true;
  while (!stop_.load(std::memory_order_relaxed)) {
    const Clock::time_point now = Clock::now();
    const double dt = first ? 0.0 : std::chrono::duration<double>(now - last).count();
    if (!first) {
      const double jitter_us = std::abs(dt - nominal_s) * 1e6;
      const int bin = std::min(kBins - 1, static_cast<int>(jitter_us));
      histogram_[bin].fetch_add(1, std::memory_order_relaxed);
      if (jitter_us > max_jitter_us_.load(std::memory_order_relaxed)) max_jitter_us_.store(jitter_us, std::memory_order_relaxed);
      if (dt > 2.0 * nominal_s) overruns_.fetch_add(1, std::memory_order_relaxed);
      window[n_window++ % window.size()] = float(jitter_us);
      if (n_window % window.size() == 0) {
        std::nth_element(window.begin(), window.begin() + 253, window.end());  // 99th percentile of 256
        const double p99 = window[253];
        const double top = std::max(params_.spin_us, params_.max_spin_us);
        if (p99 > 100.0) spin_us = std::min(top, spin_us + 100.0);
        else if (p99 < 30.0) spin_us = std::max(params_.spin_us, spin_us - 10.0);
        spin_now_us_.store(spin_us, std::memory_order_relaxed);
      }
    }
    last = now;
    tick_(std::chrono::duration<double>(now.time_since_epoch()).count(), dt);
    first = false;
    ticks_.fetch_add(1, std::memory_order_relaxed);
    seconds_.store(std::chrono::duration<double>(Clock::now() - t0).count(), std::memory_order_relaxed);
    next += period;
    const Clock::time_point after = Clock::now();
    if (after > next + period) next = after;  // fell behind: resynchronise rather than burst
    const Clock::duration spin = micros(spin_us);
    if (next - after > spin) std::this_thread::sleep_until(next - spin);
    while (Clock::now() < next) {
    }
  }
}

ServoStats ServoLoop::stats() const {
  ServoStats s;
  s.ticks = ticks_.load(std::memory_order_relaxed);
  s.seconds = seconds_.load(std::memory_order_relaxed);
  s.rate_hz = s.seconds > 0.0 ? double(s.ticks > 0 ? s.ticks - 1 : 0) / s.seconds : 0.0;
  s.overruns = overruns_.load(std::memory_order_relaxed);
  s.jitter_max_us = max_jitter_us_.load(std::memory_order_relaxed);
  s.realtime = realtime_.load(std::memory_order_relaxed);
  s.spin_us = spin_now_us_.load(std::memory_order_relaxed);
  std::uint64_t total = 0;
  for (const auto& b : histogram_) total += b.load(std::memory_order_relaxed);
  if (total > 0) {
    const std::uint64_t want = (total * 99 + 99) / 100;
    std::uint64_t acc = 0;
    for (int i = 0; i < kBins; ++i) {
      acc += histogram_[i].load(std::memory_order_relaxed);
      if (acc >= want) {
        s.jitter_p99_us = i + 1;  // upper edge of the bin
        break;
      }
    }
  }
  return s;
}

}  // namespace tessera::haptics
