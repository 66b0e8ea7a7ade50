#include "io/traj/binary_file.hpp"

#include <cerrno>
#include <algorithm>
#include <cstring>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "tessera/core/status.hpp"
#include "tessera/io/input_file.hpp"

namespace tessera::io::traj {

BinaryFile::BinaryFile(const std::filesystem::path& path) : path_(path) {
  // The input policy first: a FIFO or device is refused before open(), which would block on one.
  check_input_file(path);
  // O_NONBLOCK: should the path become a FIFO between the check and here, open still returns.
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd_ < 0) throw Error(StatusCode::io_error, path.string() + ": cannot open: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    throw Error(StatusCode::io_error, path.string() + ": is not a regular file");
  }
  size_ = static_cast<std::uint64_t>(st.st_size);
  mtime_ns_ = static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec;
}

BinaryFile::~BinaryFile() {
  if (map_) ::munmap(const_cast<unsigned char*>(map_), map_size_);
  if (fd_ >= 0) ::close(fd_);
}

const unsigned char* BinaryFile::view(std::uint64_t offset, std::size_t n) const {
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || std::uint64_t(st.st_size) < offset + n) return nullptr;
  if (!map_) {
    if (size_ == 0) return nullptr;
    void* m = ::mmap(nullptr, size_, PROT_READ, MAP_SHARED, fd_, 0);
    if (m == MAP_FAILED) return nullptr;
    map_ = static_cast<const unsigned char*>(m);
    map_size_ = size_;
  }
  if (offset + n > map_size_) return nullptr;  // grown since open: read_at covers it
  viewed_ += n;
  if (viewed_ > kViewBudget) {
    ::madvise(const_cast<unsigned char*>(map_), map_size_, MADV_DONTNEED);
    viewed_ = n;
  }
  return map_ + offset;
}

std::size_t BinaryFile::read_at(std::uint64_t offset, void* dst, std::size_t n) const {
  std::size_t done = 0;
  auto* out = static_cast<char*>(dst);
  while (done < n) {
    ssize_t r = ::pread(fd_, out + done, n - done, static_cast<off_t>(offset + done));
    if (r < 0) {
      if (errno == EINTR) continue;
      throw Error(StatusCode::io_error, path_.string() + ": read failed: " + std::strerror(errno));
    }
    if (r == 0) break;
    done += static_cast<std::size_t>(r);
  }
  return done;
}

void BinaryFile::read_exact(std::uint64_t offset, void* dst, std::size_t n, const char* what) const {
  if (read_at(offset, dst, n) != n)
    throw ParseError(SourceLocation{path_.string()},
                     "byte " + std::to_string(offset) + ": file ends inside " + what + " (" +
                         std::to_string(n) + " bytes expected)");
}

}  // namespace tessera::io::traj
