#pragma once
// Lock-free hand-over of the latest value between one writer thread and one reader thread (the
// UI publishing what the servo needs, the servo publishing what the UI draws). Neither side ever
// waits: the writer fills its own slot and swaps it into the middle; the reader swaps the middle
// out when it is newer. Old values are released on the writer's side when it reuses the slot, so
// the servo thread frees nothing the UI allocated.
#include <atomic>
#include <cstdint>

namespace tessera::haptics {

template <class T>
class TripleBuffer {
 public:
  TripleBuffer() = default;
  explicit TripleBuffer(const T& initial) : slots_{initial, initial, initial} {}

  /// Writer: the slot to fill, then publish().
  T& write_slot() { return slots_[write_]; }
  void publish() { write_ = middle_.exchange(static_cast<std::uint8_t>(write_ | kFresh), std::memory_order_acq_rel) & kIndex; }
  void publish(const T& value) {
    write_slot() = value;
    publish();
  }

  /// Reader: takes the newest published value if there is one; true when it changed.
  bool update() {
    if (!(middle_.load(std::memory_order_acquire) & kFresh)) return false;
    read_ = middle_.exchange(read_, std::memory_order_acq_rel) & kIndex;
    return true;
  }
  const T& read() const { return slots_[read_]; }

 private:
  static constexpr std::uint8_t kIndex = 3, kFresh = 4;
  T slots_[3]{};
  std::uint8_t write_ = 0, read_ = 2;
  std::atomic<std::uint8_t> middle_{1};
};

/// Single-producer single-consumer ring for samples the UI plots (force, tracking error): the
/// servo pushes every tick, the UI drains once a frame; when full the newest sample is dropped.
template <class T, std::size_t N>
class SampleRing {
  static_assert((N & (N - 1)) == 0, "N must be a power of two");

 public:
  bool push(const T& v) {
    const std::size_t h = head_.load(std::memory_order_relaxed);
    if (h - tail_.load(std::memory_order_acquire) == N) return false;
    data_[h & (N - 1)] = v;
    head_.store(h + 1, std::memory_order_release);
    return true;
  }
  template <class F>
  std::size_t drain(F&& f) {
    std::size_t t = tail_.load(std::memory_order_relaxed);
    const std::size_t h = head_.load(std::memory_order_acquire);
    for (; t != h; ++t) f(data_[t & (N - 1)]);
    tail_.store(t, std::memory_order_release);
    return h;
  }

 private:
  T data_[N]{};
  std::atomic<std::size_t> head_{0}, tail_{0};
};

}  // namespace tessera::haptics
