#include "tessera/mol/traj/read_ahead.hpp"

#include <algorithm>
#include <string>

#include "tessera/core/status.hpp"

namespace tessera::mol {

ReadAheadReader::ReadAheadReader(std::vector<std::unique_ptr<TrajectoryReader>> readers, std::size_t window)
    : readers_(std::move(readers)) {
  if (readers_.empty() || !readers_[0]) throw Error(StatusCode::invalid_input, "read-ahead: no reader");
  frame_count_ = readers_[0]->frame_count();
  atom_count_ = readers_[0]->atom_count();
  format_ = readers_[0]->format();
  damage_ = readers_[0]->damage();
  for (const auto& r : readers_)
    if (!r || r->frame_count() != frame_count_ || r->atom_count() != atom_count_)
      throw Error(StatusCode::invalid_input, "read-ahead: the readers do not see the same trajectory");
  window_ = std::max(window, readers_.size());
  slots_.resize(window_);
  claimed_.resize(readers_.size());
  restart(0);
  for (std::size_t k = 0; k < readers_.size(); ++k) threads_.emplace_back([this, k] { worker(k); });
}

ReadAheadReader::~ReadAheadReader() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  work_.notify_all();
  for (auto& t : threads_) t.join();
}

void ReadAheadReader::restart(std::size_t first) {
  ++generation_;
  next_ = first;
  for (auto& s : slots_) s.frame = ~std::size_t(0), s.ready = false, s.error = Status::success();
  // Worker k takes the frames j >= first with j ≡ first + k (mod N).
  for (std::size_t k = 0; k < claimed_.size(); ++k) claimed_[k] = first + k;
  work_.notify_all();
}

void ReadAheadReader::worker(std::size_t k) {
  const std::size_t n = readers_.size();
  std::unique_lock lock(mutex_);
  Frame scratch;
  for (;;) {
    // A frame to decode: this worker's next one, inside the window and its slot free.
    work_.wait(lock, [&] {
      if (stop_) return true;
      const std::size_t j = claimed_[k];
      if (j >= frame_count_ || j >= next_ + window_) return false;
      const Slot& s = slots_[j % window_];
      return s.frame == ~std::size_t(0) || (s.frame < next_);  // empty, or already consumed
    });
    if (stop_) return;
    const std::size_t j = claimed_[k], gen = generation_;
    Slot& slot = slots_[j % window_];
    slot.frame = j;
    slot.ready = false;
    std::swap(scratch, slot.data);  // reuse the storage of the frame consumed from this slot
    lock.unlock();
    const Status error = capture_status([&] { readers_[k]->read_frame(j, scratch); });
    lock.lock();
    if (gen != generation_) continue;  // restarted meanwhile: this frame is not wanted
    std::swap(scratch, slot.data);
    slot.error = error;
    slot.ready = true;
    claimed_[k] = j + n;
    done_.notify_all();
  }
}

void ReadAheadReader::read_frame(std::size_t i, Frame& out) {
  if (i >= frame_count_) throw Error(StatusCode::invalid_input, "frame " + std::to_string(i) + " is beyond the trajectory");
  std::unique_lock lock(mutex_);
  if (i != next_) restart(i);
  Slot& s = slots_[i % window_];
  done_.wait(lock, [&] { return s.frame == i && s.ready; });
  std::swap(out, s.data);  // the caller's old storage goes back into the slot for reuse
  const Status error = s.error;
  next_ = i + 1;
  lock.unlock();
  work_.notify_all();
  throw_if_failed(error);
}

}  // namespace tessera::mol
