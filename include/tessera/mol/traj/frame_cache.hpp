#pragma once
// Out-of-core playback (thesis §3.4): a FrameSource owns one TrajectoryReader, keeps a small LRU
// of decoded frames and decodes the next frames in the play direction on a worker thread. Frames
// are shared as std::shared_ptr<const Frame>, so renderers and analyses on other threads read the
// current and neighbouring frames without copying; memory is O(cache_frames * atoms), independent
// of the trajectory length.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "tessera/mol/traj/trajectory.hpp"

namespace tessera::mol {

struct FrameSourceParams {
  std::size_t cache_frames = 8;  // decoded frames kept (LRU), at least 2
  std::size_t prefetch = 3;      // frames decoded ahead of the requested one, in the play direction
};

class FrameSource {
 public:
  /// Applied to every frame after decoding, before it is shared (alignment, make-whole).
  using Transform = std::function<void(Frame&)>;

  explicit FrameSource(std::unique_ptr<TrajectoryReader> reader, FrameSourceParams params = {});
  ~FrameSource();  // stops and joins the worker
  FrameSource(const FrameSource&) = delete;
  FrameSource& operator=(const FrameSource&) = delete;

  std::size_t frame_count() const { return frame_count_; }
  std::size_t atom_count() const { return atom_count_; }
  const TrajectoryDamage& damage() const { return damage_; }

  /// Frame i (clamped to the last frame): from the cache, or decoded on the calling thread.
  /// Replaces the prefetch queue with i+direction, i+2*direction, ... so frames queued for an
  /// earlier position are dropped when the user scrubs on. Throws what the reader throws.
  std::shared_ptr<const Frame> request(std::size_t i, int direction = +1);
  /// Cached frame or nullptr; never blocks on decoding (schedules i when missing).
  std::shared_ptr<const Frame> try_get(std::size_t i);
  /// Drops cached frames and sets the per-frame transform (empty: none). It runs on the worker
  /// thread, possibly until this source is destroyed: capture what it uses by value.
  void set_transform(Transform transform);
  /// The last error the worker met while prefetching (ok when none).
  Status worker_status() const;

  struct Stats {
    std::size_t hits = 0, misses = 0, prefetched = 0, cancelled = 0;
  };
  Stats stats() const;

 private:
  std::shared_ptr<const Frame> find_locked(std::size_t i);
  void insert_locked(std::shared_ptr<const Frame> f);
  std::shared_ptr<const Frame> decode(std::size_t i, std::uint64_t generation);
  void worker_loop();

  std::unique_ptr<TrajectoryReader> reader_;
  FrameSourceParams params_;
  std::size_t frame_count_ = 0, atom_count_ = 0;
  TrajectoryDamage damage_;

  std::mutex reader_mutex_;  // the reader is single-threaded
  mutable std::mutex mutex_;  // cache, queue, transform, stats
  std::condition_variable wake_;
  std::vector<std::shared_ptr<const Frame>> cache_;  // most recently used last
  std::deque<std::size_t> queue_;
  Transform transform_;
  std::uint64_t transform_generation_ = 0;
  Status worker_status_;
  Stats stats_;
  bool stop_ = false;
  std::thread worker_;
};

}  // namespace tessera::mol
