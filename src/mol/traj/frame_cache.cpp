#include "tessera/mol/traj/frame_cache.hpp"

#include <algorithm>

namespace tessera::mol {

FrameSource::FrameSource(std::unique_ptr<TrajectoryReader> reader, FrameSourceParams params)
    : reader_(std::move(reader)), params_(params) {
  if (!reader_) throw Error(StatusCode::invalid_input, "FrameSource needs a reader");
  params_.cache_frames = std::max<std::size_t>(params_.cache_frames, 2);
  params_.prefetch = std::min(params_.prefetch, params_.cache_frames - 1);
  frame_count_ = reader_->frame_count();
  atom_count_ = reader_->atom_count();
  damage_ = reader_->damage();
  worker_ = std::thread([this] { worker_loop(); });
}

FrameSource::~FrameSource() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    queue_.clear();
  }
  wake_.notify_all();
  worker_.join();
}

std::shared_ptr<const Frame> FrameSource::find_locked(std::size_t i) {
  for (auto it = cache_.begin(); it != cache_.end(); ++it)
    if ((*it)->index == i) {
      auto f = *it;
      cache_.erase(it);
      cache_.push_back(f);
      return f;
    }
  return nullptr;
}

void FrameSource::insert_locked(std::shared_ptr<const Frame> f) {
  for (auto& c : cache_)
    if (c->index == f->index) return;
  if (cache_.size() >= params_.cache_frames) cache_.erase(cache_.begin());
  cache_.push_back(std::move(f));
}

std::shared_ptr<const Frame> FrameSource::decode(std::size_t i, std::uint64_t generation) {
  auto f = std::make_shared<Frame>();
  Transform transform;
  {
    std::lock_guard lock(mutex_);
    transform = transform_;
  }
  {
    std::lock_guard lock(reader_mutex_);
    reader_->read_frame(i, *f);
  }
  if (transform) transform(*f);
  std::lock_guard lock(mutex_);
  if (generation == transform_generation_) insert_locked(f);
  return f;
}

std::shared_ptr<const Frame> FrameSource::request(std::size_t i, int direction) {
  if (frame_count_ == 0) throw Error(StatusCode::invalid_input, "trajectory has no frames");
  i = std::min(i, frame_count_ - 1);
  std::shared_ptr<const Frame> f;
  std::uint64_t generation;
  {
    std::lock_guard lock(mutex_);
    stats_.cancelled += queue_.size();
    queue_.clear();
    for (std::size_t k = 1; k <= params_.prefetch; ++k) {
      long long j = (long long)i + (long long)k * (direction < 0 ? -1 : 1);
      if (j < 0 || j >= (long long)frame_count_) break;
      queue_.push_back(std::size_t(j));
    }
    f = find_locked(i);
    f ? ++stats_.hits : ++stats_.misses;
    generation = transform_generation_;
  }
  wake_.notify_one();
  if (f) return f;
  return decode(i, generation);
}

std::shared_ptr<const Frame> FrameSource::try_get(std::size_t i) {
  if (frame_count_ == 0) return nullptr;
  i = std::min(i, frame_count_ - 1);
  std::lock_guard lock(mutex_);
  if (auto f = find_locked(i)) return f;
  if (std::find(queue_.begin(), queue_.end(), i) == queue_.end()) queue_.push_front(i);
  wake_.notify_one();
  return nullptr;
}

void FrameSource::set_transform(Transform transform) {
  std::lock_guard lock(mutex_);
  transform_ = std::move(transform);
  ++transform_generation_;
  cache_.clear();
}

Status FrameSource::worker_status() const {
  std::lock_guard lock(mutex_);
  return worker_status_;
}

FrameSource::Stats FrameSource::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

void FrameSource::worker_loop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stop_ || !queue_.empty(); });
    if (stop_) return;
    std::size_t i = queue_.front();
    queue_.pop_front();
    bool cached = std::any_of(cache_.begin(), cache_.end(), [&](auto& c) { return c->index == i; });
    if (cached) continue;
    std::uint64_t generation = transform_generation_;
    lock.unlock();
    try {
      decode(i, generation);
      lock.lock();
      ++stats_.prefetched;
    } catch (const std::exception& e) {
      lock.lock();
      worker_status_ = Status::error(StatusCode::parse_error, e.what());
    }
  }
}

}  // namespace tessera::mol
