#pragma once
// Data-parallel loops over index ranges for work that is independent per item (ray casts, per
// element measures). Plain std::thread: no pool to keep alive, fine for calls that take
// milliseconds or more; small ranges run on the calling thread.
#include <algorithm>
#include <cstddef>
#include <thread>
#include <utility>
#include <vector>

namespace tessera {

/// Calls f(begin, end) on disjoint chunks covering [0, n), on up to `max_threads` threads (0: up
/// to hardware_concurrency, at most 16), each chunk at least `min_chunk` items. f must be safe to
/// run concurrently.
template <class F>
void parallel_chunks(std::size_t n, std::size_t min_chunk, std::size_t max_threads, F&& f) {
  const std::size_t hw = max_threads ? max_threads : std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, 16);
  const std::size_t threads = std::min(hw, std::max<std::size_t>(1, n / std::max<std::size_t>(1, min_chunk)));
  if (threads <= 1) {
    if (n) f(std::size_t(0), n);
    return;
  }
  const std::size_t step = (n + threads - 1) / threads;
  std::vector<std::thread> pool;
  for (std::size_t b = step; b < n; b += step) pool.emplace_back([&f, b, e = std::min(n, b + step)] { f(b, e); });
  f(std::size_t(0), std::min(n, step));
  for (auto& t : pool) t.join();
}

/// The same on up to hardware_concurrency threads (at most 16).
template <class F>
void parallel_chunks(std::size_t n, std::size_t min_chunk, F&& f) {
  parallel_chunks(n, min_chunk, 0, std::forward<F>(f));
}

}  // namespace tessera
