#pragma once
// A small least-recently-used cache of per-frame results keyed by trajectory frame index: while
// a trajectory plays back and forth over a stretch, each frame's result is computed once.
#include <cstddef>
#include <list>
#include <utility>

namespace tessera::app {

template <class T>
class FrameLru {
 public:
  explicit FrameLru(std::size_t capacity = 16) : capacity_(capacity ? capacity : 1) {}

  /// The value of frame `frame`: cached (and made the most recent), else compute() and kept,
  /// dropping the least recently used beyond the capacity.
  template <class Compute>
  const T& require(std::size_t frame, Compute&& compute) {
    for (auto it = entries_.begin(); it != entries_.end(); ++it)
      if (it->first == frame) {
        entries_.splice(entries_.begin(), entries_, it);
        return entries_.front().second;
      }
    entries_.emplace_front(frame, compute());
    ++compute_count_;
    if (entries_.size() > capacity_) entries_.pop_back();
    return entries_.front().second;
  }
  void clear() { entries_.clear(); }
  std::size_t size() const { return entries_.size(); }
  std::size_t capacity() const { return capacity_; }
  std::size_t compute_count() const { return compute_count_; }  // how often a frame was computed (tests)

 private:
  std::size_t capacity_;
  std::list<std::pair<std::size_t, T>> entries_;  // most recent first; a list of a few entries
  std::size_t compute_count_ = 0;
};

}  // namespace tessera::app
