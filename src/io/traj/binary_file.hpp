#pragma once
// Positional reads (pread) on a trajectory file: no shared file cursor, so the index scan and frame
// reads need no seeking state, and a short read at the end is reported, never undefined.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace tessera::io::traj {

class BinaryFile {
 public:
  explicit BinaryFile(const std::filesystem::path& path);  // throws Error(io_error)
  ~BinaryFile();
  BinaryFile(const BinaryFile&) = delete;
  BinaryFile& operator=(const BinaryFile&) = delete;

  std::uint64_t size() const { return size_; }
  std::int64_t mtime_ns() const { return mtime_ns_; }
  const std::filesystem::path& path() const { return path_; }
  std::string name() const { return path_.filename().string(); }

  /// Reads up to n bytes at offset; returns how many were read (less only at end of file).
  std::size_t read_at(std::uint64_t offset, void* dst, std::size_t n) const;
  /// Reads exactly n bytes or throws ParseError naming the offset and `what`.
  void read_exact(std::uint64_t offset, void* dst, std::size_t n, const char* what) const;

  /// The bytes at [offset, offset + n) in place, through a read-only mapping of the file (made on
  /// first use), or nullptr when that range is not in the file as it is now: the size is checked
  /// with fstat on every call, so a file truncated after opening takes the read_at path and its
  /// error, never SIGBUS. Saves the kernel's copy into a buffer, which was half the time of a
  /// DCD frame. Once 64 MiB have been viewed the mapping's pages are dropped from this process
  /// (the page cache keeps them), so playing a long trajectory keeps RSS bounded; dropping them
  /// frame by frame instead made every frame fault them back in (2-4x slower than pread).
  const unsigned char* view(std::uint64_t offset, std::size_t n) const;
  static constexpr std::uint64_t kViewBudget = 64ull << 20;

 private:
  std::filesystem::path path_;
  mutable const unsigned char* map_ = nullptr;
  mutable std::uint64_t map_size_ = 0;
  mutable std::uint64_t viewed_ = 0;  // bytes viewed since the mapping's pages were last dropped
  int fd_ = -1;
  std::uint64_t size_ = 0;
  std::int64_t mtime_ns_ = 0;
};

inline std::uint32_t bswap32(std::uint32_t v) { return __builtin_bswap32(v); }
inline std::uint64_t bswap64(std::uint64_t v) { return __builtin_bswap64(v); }

/// Big-endian (XDR) loads from a byte buffer.
inline std::uint32_t load_be32(const unsigned char* p) {
  std::uint32_t v;
  __builtin_memcpy(&v, p, 4);
  return bswap32(v);
}
inline std::int32_t load_be_i32(const unsigned char* p) { return static_cast<std::int32_t>(load_be32(p)); }
inline float load_be_f32(const unsigned char* p) {
  std::uint32_t v = load_be32(p);
  float f;
  __builtin_memcpy(&f, &v, 4);
  return f;
}
inline double load_be_f64(const unsigned char* p) {
  std::uint64_t v;
  __builtin_memcpy(&v, p, 8);
  v = bswap64(v);
  double d;
  __builtin_memcpy(&d, &v, 8);
  return d;
}

}  // namespace tessera::io::traj
