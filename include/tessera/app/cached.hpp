#pragma once
// Derived data computed on request and kept until its key (the revisions it was computed from)
// moves: geometry-central's require*() pattern in place of optional + dirty flags.
#include <cstddef>
#include <optional>
#include <utility>

namespace tessera::app {

template <class T, class Key>
class Cached {
 public:
  /// The value for `key`: the cached one when the key has not moved, else compute() anew.
  template <class Compute>
  const T& require(const Key& key, Compute&& compute) {
    if (!value_ || key_ != key) {
      value_.reset();  // free the old value before building the new one (large meshes)
      value_.emplace(compute());
      key_ = key;
      ++compute_count_;
    }
    return *value_;
  }
  void reset() { value_.reset(); }
  bool has_value() const { return value_.has_value(); }
  std::size_t compute_count() const { return compute_count_; }  // how often it was (re)computed

 private:
  std::optional<T> value_;
  Key key_{};
  std::size_t compute_count_ = 0;
};

}  // namespace tessera::app
