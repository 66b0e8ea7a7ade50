#pragma once
// Per-node / per-element attributes as typed arrays, sized with the model (new nodes or shells
// get the default value). Analyses return data instead; this is for state that edits carry along
// (feature flags, fixed nodes, original positions).
#include <cstdint>
#include <glm/glm.hpp>
#include <map>
#include <string>
#include <vector>

namespace tessera::fe {

class AttributeSet {
 public:
  std::vector<double>& doubles(const std::string& name) { return fit(doubles_[name]); }
  std::vector<std::int32_t>& ints(const std::string& name) { return fit(ints_[name]); }
  std::vector<glm::dvec3>& vec3s(const std::string& name) { return fit(vec3s_[name]); }
  bool has(const std::string& name) const { return doubles_.count(name) || ints_.count(name) || vec3s_.count(name); }
  void remove(const std::string& name) { doubles_.erase(name); ints_.erase(name); vec3s_.erase(name); }

  /// Model side: keep every array `size` long.
  void resize(std::size_t size) {
    size_ = size;
    for (auto& [n, v] : doubles_) v.resize(size);
    for (auto& [n, v] : ints_) v.resize(size);
    for (auto& [n, v] : vec3s_) v.resize(size, glm::dvec3(0.0));
  }
  /// Model side: keep only entries where keep[i] (after removing elements).
  void compact(const std::vector<bool>& keep) {
    size_ = 0;
    for (bool k : keep) size_ += k ? 1 : 0;
    auto apply = [&](auto& v) {
      std::size_t o = 0;
      for (std::size_t i = 0; i < v.size() && i < keep.size(); ++i) if (keep[i]) v[o++] = v[i];
      v.resize(o);
    };
    for (auto& [n, v] : doubles_) apply(v);
    for (auto& [n, v] : ints_) apply(v);
    for (auto& [n, v] : vec3s_) apply(v);
  }

 private:
  template <class V> V& fit(V& v) { if (v.size() != size_) v.resize(size_); return v; }
  std::size_t size_ = 0;
  std::map<std::string, std::vector<double>> doubles_;
  std::map<std::string, std::vector<std::int32_t>> ints_;
  std::map<std::string, std::vector<glm::dvec3>> vec3s_;
};

}  // namespace tessera::fe
