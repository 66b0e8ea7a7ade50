#include "tessera/io/atomic_file.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <mutex>
#include <set>
#include <streambuf>
#include <string>

#include "tessera/core/status.hpp"
#include "tessera/io/input_file.hpp"

namespace tessera::io {

namespace fs = std::filesystem;

namespace {

// ---- temporaries in flight, removed by a signal handler ----
// A fixed table so the handler touches no allocator and no lock: unlink() and raise() are
// async-signal-safe, and lock-free atomics may be read in a handler.
constexpr std::size_t kSlots = 64;
struct TempSlot {
  std::atomic<int> state{0};  // 0 free, 1 claimed (being filled), 2 live
  char path[4096];
};
std::array<TempSlot, kSlots> g_slots;
std::atomic<bool> g_handlers_installed{false};
struct sigaction g_previous[3];
constexpr int kSignals[3] = {SIGINT, SIGTERM, SIGHUP};

extern "C" void on_fatal_signal(int sig) {
  for (auto& s : g_slots)
    if (s.state.load(std::memory_order_acquire) == 2) ::unlink(s.path);
  for (int k = 0; k < 3; ++k)
    if (kSignals[k] == sig) ::sigaction(sig, &g_previous[k], nullptr);
  ::raise(sig);  // the previous disposition (by default: terminate with this signal)
}

void install_handlers() {
  bool expected = false;
  if (!g_handlers_installed.compare_exchange_strong(expected, true)) return;
  for (int k = 0; k < 3; ++k) {
    struct sigaction old {};
    ::sigaction(kSignals[k], nullptr, &old);
    g_previous[k] = old;
    // Only where nobody else handles the signal: a GUI or test harness with its own handler keeps it.
    if (old.sa_handler != SIG_DFL || (old.sa_flags & SA_SIGINFO)) continue;
    struct sigaction sa {};
    sa.sa_handler = on_fatal_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    ::sigaction(kSignals[k], &sa, nullptr);
  }
}

class TempRegistration {
 public:
  explicit TempRegistration(const std::string& path) {
    if (path.size() >= sizeof(TempSlot::path)) return;
    for (auto& s : g_slots) {
      int expected = 0;
      if (s.state.compare_exchange_strong(expected, 1, std::memory_order_acq_rel)) {
        std::memcpy(s.path, path.c_str(), path.size() + 1);
        s.state.store(2, std::memory_order_release);
        slot_ = &s;
        return;
      }
    }
  }
  ~TempRegistration() {
    if (slot_) slot_->state.store(0, std::memory_order_release);
  }
  TempRegistration(const TempRegistration&) = delete;
  TempRegistration& operator=(const TempRegistration&) = delete;

 private:
  TempSlot* slot_ = nullptr;
};

// ---- an ostream over a file descriptor that keeps errno ----
class FdBuf : public std::streambuf {
 public:
  explicit FdBuf(int fd) : fd_(fd) { setp(buf_, buf_ + sizeof buf_); }
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    if (n >= std::streamsize(sizeof buf_)) {  // big blocks straight through
      if (!drain() || !write_all(s, std::size_t(n))) return 0;
      return n;
    }
    return std::streambuf::xsputn(s, n);
  }

 private:
  bool write_all(const char* p, std::size_t n) {
    while (n > 0) {
      const ssize_t w = ::write(fd_, p, n);
      if (w < 0) {
        if (errno == EINTR) continue;
        error_ = errno;
        return false;
      }
      p += w;
      n -= std::size_t(w);
    }
    return true;
  }
  bool drain() {
    if (error_) return false;
    const std::size_t n = std::size_t(pptr() - pbase());
    setp(buf_, buf_ + sizeof buf_);
    return write_all(buf_, n);
  }
  int fd_;
  int error_ = 0;
  char buf_[1 << 16];
};

std::string os_reason(int e) { return e ? std::string(std::strerror(e)) : std::string("unknown error"); }

[[noreturn]] void fail_write(const fs::path& path, const std::string& what, int e) {
  throw Error(StatusCode::io_error, "cannot write " + path.string() + ": " + what + os_reason(e));
}

void sweep_once(const fs::path& dir) {
  static std::mutex mutex;
  static std::set<std::string> done;
  static pid_t owner = 0;
  {
    std::lock_guard lock(mutex);
    if (owner != ::getpid()) {  // a forked child is a new run: it sweeps again
      done.clear();
      owner = ::getpid();
    }
    if (!done.insert(dir.string()).second) return;
  }
  remove_stale_temps(dir);
}

std::atomic<unsigned> g_counter{0};

}  // namespace

bool is_atomic_temp_name(std::string_view name, long* pid) {
  // <name>.tessera-<pid>-<n>.tmp
  if (!name.ends_with(".tmp")) return false;
  const auto at = name.rfind(".tessera-");
  if (at == std::string_view::npos || at == 0) return false;
  std::string_view rest = name.substr(at + 9, name.size() - at - 9 - 4);
  const auto dash = rest.find('-');
  if (dash == std::string_view::npos || dash == 0 || dash + 1 >= rest.size()) return false;
  long p = 0;
  for (std::size_t i = 0; i < rest.size(); ++i) {
    if (i == dash) continue;
    if (rest[i] < '0' || rest[i] > '9') return false;
    if (i < dash) {
      p = p * 10 + (rest[i] - '0');
      if (p > (1L << 31)) return false;
    }
  }
  if (pid) *pid = p;
  return true;
}

std::size_t remove_stale_temps(const fs::path& dir) {
  const fs::path d = dir.empty() ? fs::path(".") : dir;
  DIR* dp = ::opendir(d.c_str());
  if (!dp) return 0;
  std::size_t removed = 0;
  const uid_t me = ::geteuid();
  while (const dirent* e = ::readdir(dp)) {
    long pid = 0;
    if (!is_atomic_temp_name(e->d_name, &pid)) continue;
    const fs::path p = d / e->d_name;
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0 || !S_ISREG(st.st_mode) || st.st_uid != me) continue;
    if (pid == long(::getpid())) continue;  // ours, in flight
    if (pid > 0 && (::kill(pid_t(pid), 0) == 0 || errno != ESRCH)) continue;  // its writer may still run
    if (::unlink(p.c_str()) == 0) ++removed;
  }
  ::closedir(dp);
  return removed;
}

void write_file_atomic(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  install_handlers();
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  struct stat target {};
  const bool exists = ::stat(path.c_str(), &target) == 0;
  if (exists && S_ISDIR(target.st_mode)) throw Error(StatusCode::io_error, "cannot write " + path.string() + ": is a directory");
  if (exists && !S_ISREG(target.st_mode))
    throw Error(StatusCode::io_error, "cannot write " + path.string() + ": is not a regular file (a device, FIFO or socket)");
  sweep_once(dir);

  fs::path tmp = path;
  tmp += ".tessera-" + std::to_string(::getpid()) + "-" + std::to_string(g_counter.fetch_add(1)) + ".tmp";
  TempRegistration reg(tmp.string());  // before the file exists: a signal in between unlinks nothing
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) fail_write(path, "", errno);
  bool fd_open = true;
  try {
    FdBuf buf(fd);
    std::ostream out(&buf);
    write(out);
    out.flush();
    if (buf.error() || !out) {
      const int e = buf.error();
      fail_write(path, "", e ? e : EIO);
    }
    if (exists) ::fchmod(fd, target.st_mode & 07777);  // keep the original's permissions
    if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) fail_write(path, "", errno);
    fd_open = false;
    if (::close(fd) != 0) fail_write(path, "", errno);
  } catch (...) {
    if (fd_open) ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    throw Error(StatusCode::io_error, "cannot replace " + path.string() + ": " + os_reason(e));
  }
}

void write_file_atomic(const fs::path& path, std::string_view contents) {
  write_file_atomic(path, [&](std::ostream& out) { out.write(contents.data(), std::streamsize(contents.size())); });
}

std::string read_file(const fs::path& path) { return read_input_file(path); }

void refuse_overwriting_input(const fs::path& output, std::span<const fs::path> inputs) {
  struct stat out {};
  if (::stat(output.c_str(), &out) != 0) return;  // a new file cannot be an input
  for (const auto& in : inputs) {
    struct stat st {};
    if (::stat(in.c_str(), &st) != 0) continue;
    if (st.st_dev == out.st_dev && st.st_ino == out.st_ino)
      throw Error(StatusCode::invalid_input, "output " + output.string() + " is the input file " + in.string() +
                                                 (in == output ? "" : " (the same file through a link)") + "; refusing to overwrite it");
  }
}

}  // namespace tessera::io
