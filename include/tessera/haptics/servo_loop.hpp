#pragma once
// The servo thread: calls tick() at a fixed rate (1 kHz), independent of rendering. It asks for
// real-time scheduling (SCHED_FIFO; granted to root or CAP_SYS_NICE, silently declined otherwise),
// sleeps to just before each deadline and spins the rest, so a loaded desktop costs it little
// jitter. The spin adapts: it grows to cover how late the sleeps wake (a virtual machine's idle
// vCPU can take 300 µs), and decays back when they wake on time. Periods are counted in a histogram the UI and `tessera haptics track` read.
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <thread>

#include "tessera/core/params.hpp"

namespace tessera::haptics {

/// Seconds on the steady clock: the one time base of the UI (play clock) and the servo thread.
double steady_seconds();

struct ServoParams {
  double rate_hz = 1000.0;     // ticks per second
  double spin_us = 150.0;      // least busy-wait before each deadline (sleep wake-up is late by tens of µs)
  double max_spin_us = 900.0;  // the adaptive spin's ceiling
  bool realtime = true;        // ask for SCHED_FIFO
};

inline const FieldTable<ServoParams> servo_fields{"haptic_servo", "Haptic servo thread", {
    field<&ServoParams::rate_hz>("rate_hz", range(100.0, 10000.0), "Hz", "ticks per second"),
    field<&ServoParams::spin_us>("spin_us", range(0.0, 2000.0), "µs", "least busy-wait before each deadline"),
    field<&ServoParams::max_spin_us>("max_spin_us", range(0.0, 5000.0), "µs", "the spin grows to cover late wake-ups up to this"),
    field<&ServoParams::realtime>("realtime", "", "ask for SCHED_FIFO (root or CAP_SYS_NICE)"),
}};

/// Period statistics since start(); read from any thread (relaxed counters, a snapshot).
struct ServoStats {
  std::uint64_t ticks = 0;
  double seconds = 0.0;          // wall time since the first tick
  double rate_hz = 0.0;          // ticks / seconds
  double jitter_p99_us = 0.0;    // 99th percentile of |period - nominal|
  double jitter_max_us = 0.0;
  std::uint64_t overruns = 0;    // periods longer than twice nominal
  bool realtime = false;         // SCHED_FIFO granted
  double spin_us = 0.0;          // the adaptive spin now
};

class ServoLoop {
 public:
  /// tick(now_s, dt_s): steady_seconds() now, and seconds since the previous tick (measured, not
  /// nominal; 0 on the first tick).
  using Tick = std::function<void(double t_s, double dt_s)>;
  ServoLoop() = default;
  ServoLoop(const ServoLoop&) = delete;
  ServoLoop& operator=(const ServoLoop&) = delete;
  ~ServoLoop() { stop(); }

  void start(Tick tick, const ServoParams& params = {});
  /// Joins the thread; the last tick has returned when this does.
  void stop();
  bool running() const { return thread_.joinable(); }
  ServoStats stats() const;

 private:
  void run();
  static constexpr int kBins = 4096;  // |period - nominal| in µs, the last bin collects the rest
  Tick tick_;
  ServoParams params_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> realtime_{false};
  std::atomic<std::uint64_t> ticks_{0}, overruns_{0};
  std::atomic<double> seconds_{0.0}, max_jitter_us_{0.0}, spin_now_us_{0.0};
  std::array<std::atomic<std::uint32_t>, kBins> histogram_{};
};

}  // namespace tessera::haptics
