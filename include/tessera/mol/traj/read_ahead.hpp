#pragma once
// A TrajectoryReader that decodes ahead on several threads, each with a reader of its own on the
// same file: frame j goes to reader j mod N, at most `window` frames ahead of the one asked for.
// For analyses that stream a trajectory once in order (pathlines, per-frame SES), where decoding
// is most of the time: read_frame(i) hands over frame i as soon as it is decoded, while the next
// ones decode meanwhile. Memory: window frames. A read out of order restarts the pipeline there.
// Not thread-safe itself: one consumer, as every reader.
#include <condition_variable>
#include <cstddef>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "tessera/core/status.hpp"
#include "tessera/mol/traj/trajectory.hpp"

namespace tessera::mol {

class ReadAheadReader final : public TrajectoryReader {
 public:
  /// readers: at least one, all on the same file (the first one's frame count and damage count).
  explicit ReadAheadReader(std::vector<std::unique_ptr<TrajectoryReader>> readers, std::size_t window = 8);
  ~ReadAheadReader() override;

  std::size_t frame_count() const override { return frame_count_; }
  std::size_t atom_count() const override { return atom_count_; }
  const char* format() const override { return format_; }
  void read_frame(std::size_t i, Frame& out) override;

 private:
  struct Slot {
    std::size_t frame = ~std::size_t(0);  // which frame this slot holds or is decoding
    bool ready = false;
    Frame data;
    // What decoding threw, as a Status: the consumer throws a fresh Error on its own thread
    // (exception objects are not handed between threads).
    Status error;
  };
  void worker(std::size_t k);
  void restart(std::size_t first);  // callers hold mutex_

  std::vector<std::unique_ptr<TrajectoryReader>> readers_;
  std::size_t frame_count_ = 0, atom_count_ = 0, window_ = 8;
  const char* format_ = "";
  std::vector<Slot> slots_;            // frame j lives in slots_[j % window_]
  std::size_t next_ = 0;               // the frame the consumer asks for next
  std::size_t generation_ = 0;         // moves on a restart: workers drop what they decode
  std::vector<std::size_t> claimed_;   // per worker: next frame it decodes (j ≡ k mod N)
  std::mutex mutex_;
  std::condition_variable work_, done_;
  bool stop_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace tessera::mol
