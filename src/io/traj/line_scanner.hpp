#pragma once
// Sequential line reader over a BinaryFile with the byte offset of every line, for indexing text
// trajectories (PDB, GRO) in 1 MiB chunks without loading the file.
#include <charconv>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

#include "io/traj/binary_file.hpp"

namespace tessera::io::traj {

class LineScanner {
 public:
  explicit LineScanner(const BinaryFile& file, std::uint64_t start = 0) : file_(file), base_(start), next_(start) {}

  /// Next line without its '\n' (and '\r'); false at end of file. offset: where the line starts.
  bool next(std::string_view& line, std::uint64_t& offset) {
    for (;;) {
      const char* b = buf_.data() + pos_;
      const char* e = buf_.data() + len_;
      if (const void* nl = std::memchr(b, '\n', std::size_t(e - b))) {
        const char* n = static_cast<const char*>(nl);
        offset = base_ + pos_;
        line = std::string_view(b, std::size_t(n - b));
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        pos_ = std::size_t(n - buf_.data()) + 1;
        return true;
      }
      if (eof_) {
        if (pos_ == len_) return false;
        offset = base_ + pos_;
        line = std::string_view(b, std::size_t(e - b));
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        pos_ = len_;
        return true;
      }
      // Keep the partial line, read more behind it.
      std::size_t keep = len_ - pos_;
      std::memmove(buf_.data(), buf_.data() + pos_, keep);
      base_ += pos_;
      pos_ = 0;
      if (buf_.size() < keep + kChunk) buf_.resize(keep + kChunk);
      std::size_t got = file_.read_at(next_, buf_.data() + keep, kChunk);
      next_ += got;
      len_ = keep + got;
      if (got < kChunk) eof_ = true;
    }
  }
  /// Offset just past the last line returned.
  std::uint64_t position() const { return base_ + pos_; }

 private:
  static constexpr std::size_t kChunk = 1 << 20;
  const BinaryFile& file_;
  std::vector<char> buf_ = std::vector<char>(kChunk);
  std::size_t pos_ = 0, len_ = 0;
  std::uint64_t base_ = 0, next_ = 0;
  bool eof_ = false;
};

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

inline bool parse_float(std::string_view s, float& v) {
  s = trim(s);
  if (s.empty()) return false;
  if (s.front() == '+') s.remove_prefix(1);
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

inline bool parse_int(std::string_view s, long long& v) {
  s = trim(s);
  if (s.empty()) return false;
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

}  // namespace tessera::io::traj
