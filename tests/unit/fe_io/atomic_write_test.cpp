// Faults during writes: SIGKILL at several points of a 100 MB write leaves the old file or the whole
// new one, SIGTERM removes the temporary at once, a killed run's temporary is removed by the next
// write into the folder, a full disk and OS errors name the reason and leave no partial file.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "tessera/core/status.hpp"
#include "tessera/io/atomic_file.hpp"
#include "test_paths.hpp"

using namespace tessera;
namespace fs = std::filesystem;

namespace {

constexpr std::size_t kChunk = 1 << 20, kChunks = 100;  // 100 MB

fs::path fresh_dir(const std::string& sub) {
  auto d = test::out_dir("atomic_write") / sub;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
std::vector<fs::path> temps_in(const fs::path& d) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(d))
    if (io::is_atomic_temp_name(e.path().filename().string())) out.push_back(e.path());
  return out;
}
char pattern(std::size_t chunk) { return char('A' + chunk % 26); }
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
bool is_whole_new(const fs::path& p) {
  if (fs::file_size(p) != kChunk * kChunks) return false;
  std::ifstream in(p, std::ios::binary);
  std::string buf(kChunk, '\0');
  for (std::size_t c = 0; c < kChunks; ++c) {
    in.read(buf.data(), std::streamsize(kChunk));
    if (buf.find_first_not_of(pattern(c)) != std::string::npos) return false;
  }
  return true;
}

/// Child: writes the 100 MB file chunk by chunk, reporting each chunk on `report` and waiting for
/// the parent's go on `go`, so the parent kills it at an exact point.
[[noreturn]] void writer_child(const fs::path& target, int report, int go) {
  try {
    io::write_file_atomic(target, [&](std::ostream& out) {
      const std::string chunk_text(kChunk, ' ');
      for (std::size_t c = 0; c < kChunks; ++c) {
        std::string t(kChunk, pattern(c));
        out.write(t.data(), std::streamsize(t.size()));
        out.flush();
        char b = 1;
        if (::write(report, &b, 1) != 1 || ::read(go, &b, 1) != 1) ::_exit(3);
      }
    });
  } catch (...) {
    ::_exit(2);
  }
  ::_exit(0);
}

/// Runs the writer and sends `sig` after `chunks` chunks (0: let it finish). Returns the wait status.
int write_and_signal(const fs::path& target, std::size_t chunks, int sig) {
  int rep[2], go[2];
  if (::pipe(rep) != 0 || ::pipe(go) != 0) return -1;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(rep[0]);
    ::close(go[1]);
    writer_child(target, rep[1], go[0]);
  }
  ::close(rep[1]);
  ::close(go[0]);
  char b;
  for (std::size_t c = 1; c <= kChunks; ++c) {
    if (::read(rep[0], &b, 1) != 1) break;
    if (c == chunks) {
      ::kill(pid, sig);
      break;
    }
    if (::write(go[1], &b, 1) != 1) break;
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ::close(rep[0]);
  ::close(go[1]);
  return status;
}

/// "The next run": another process writes some other file into the folder.
void next_run(const fs::path& d) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    try { io::write_file_atomic(d / "other.txt", "next run\n"); } catch (...) { ::_exit(2); }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

}  // namespace

TEST(AtomicWrite, SigkillLeavesOldOrWholeNewAndTheNextRunRemovesTheTemp) {
  const auto d = fresh_dir("kill");
  const auto target = d / "big.bin";
  const std::string old_text = "the old file\n";
  io::write_file_atomic(target, old_text);
  for (std::size_t at : {std::size_t(1), std::size_t(30), std::size_t(70), kChunks}) {
    SCOPED_TRACE("SIGKILL after chunk " + std::to_string(at));
    const int status = write_and_signal(target, at, SIGKILL);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    EXPECT_EQ(slurp(target), old_text) << "killed before the rename: the old file stays";
    EXPECT_EQ(temps_in(d).size(), 1u) << "SIGKILL cannot be handled: the temporary stays until the next run";
    next_run(d);
    EXPECT_TRUE(temps_in(d).empty()) << "the next write into the folder removes the dead run's temporary";
  }
  const int status = write_and_signal(target, 0, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_TRUE(is_whole_new(target));
  EXPECT_TRUE(temps_in(d).empty());
  fs::remove_all(d);  // 100 MB
}

TEST(AtomicWrite, SigtermAndSigintRemoveTheTempAtOnce) {
  const auto d = fresh_dir("term");
  const auto target = d / "big.bin";
  io::write_file_atomic(target, "old\n");
  for (int sig : {SIGTERM, SIGINT}) {
    const int status = write_and_signal(target, 20, sig);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the handler re-raises the signal";
    EXPECT_EQ(WTERMSIG(status), sig);
    EXPECT_TRUE(temps_in(d).empty()) << "signal " << sig;
    EXPECT_EQ(slurp(target), "old\n");
  }
  fs::remove_all(d);
}

TEST(AtomicWrite, StaleTempsOfDeadProcessesAreRemovedOthersKept) {
  const auto d = fresh_dir("stale");
  io::write_file_atomic(d / "a.bin.tessera-2147483640-0.tmp", "dead");  // no such pid
  io::write_file_atomic(d / ("a.bin.tessera-" + std::to_string(::getpid()) + "-9.tmp"), "mine, in flight");
  io::write_file_atomic(d / "a.bin.tessera-1-0.tmp", "pid 1 is alive");
  io::write_file_atomic(d / "a.bin.tmp123456", "not our pattern");
  EXPECT_EQ(io::remove_stale_temps(d), 1u);
  EXPECT_FALSE(fs::exists(d / "a.bin.tessera-2147483640-0.tmp"));
  EXPECT_TRUE(fs::exists(d / "a.bin.tessera-1-0.tmp"));
  EXPECT_TRUE(fs::exists(d / "a.bin.tmp123456"));
  long pid = 0;
  EXPECT_TRUE(io::is_atomic_temp_name("x.png.tessera-42-7.tmp", &pid));
  EXPECT_EQ(pid, 42);
  EXPECT_FALSE(io::is_atomic_temp_name("x.png.tessera-42.tmp"));
  EXPECT_FALSE(io::is_atomic_temp_name("x.tessera-4a-1.tmp"));
}

TEST(AtomicWrite, FileSizeLimitGivesTheOsReasonAndNoPartialFile) {
  // RLIMIT_FSIZE makes write() fail with EFBIG on any file system: the fault is injected in a child.
  const auto d = fresh_dir("fsize");
  io::write_file_atomic(d / "out.bin", "original\n");
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    rlimit lim{1 << 20, 1 << 20};
    ::setrlimit(RLIMIT_FSIZE, &lim);
    try {
      io::write_file_atomic(d / "out.bin", std::string(3 << 20, 'x'));
      ::_exit(10);
    } catch (const Error& e) {
      ::_exit(std::string(e.what()).find(std::strerror(EFBIG)) != std::string::npos ? 0 : 11);
    }
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "10: the write succeeded, 11: the message lacks \"" << std::strerror(EFBIG) << "\"";
  EXPECT_EQ(slurp(d / "out.bin"), "original\n");
  EXPECT_TRUE(temps_in(d).empty());
}

TEST(AtomicWrite, DiskFullOnASmallTmpfs) {
  const auto d = fresh_dir("full");
  const auto mnt = d / "mnt";
  fs::create_directories(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=1m") != 0)
    GTEST_SKIP() << "cannot mount a 1 MB tmpfs at " << mnt << " (" << std::strerror(errno)
                 << "); the disk-full case needs CAP_SYS_ADMIN (AtomicWrite.FileSizeLimit... covers the same path with EFBIG)";
  io::write_file_atomic(mnt / "out.bin", "original\n");
  const std::string err = [&] {
    try { io::write_file_atomic(mnt / "out.bin", std::string(4 << 20, 'x')); } catch (const Error& e) { return std::string(e.what()); }
    return std::string("no error");
  }();
  EXPECT_NE(err.find(std::strerror(ENOSPC)), std::string::npos) << err;
  EXPECT_NE(err.find("out.bin"), std::string::npos) << err;
  EXPECT_EQ(slurp(mnt / "out.bin"), "original\n");
  EXPECT_TRUE(temps_in(mnt).empty());
  ::umount(mnt.c_str());
}

TEST(AtomicWrite, OsErrorsNameTheReason) {
  const auto d = fresh_dir("oserr");
  io::write_file_atomic(d / "file", "x");
  try {
    io::write_file_atomic(d / "file" / "below.txt", "y");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(std::strerror(ENOTDIR)), std::string::npos) << e.what();
  }
  EXPECT_THROW(io::write_file_atomic(d, "y"), Error);  // a directory is never replaced
}

TEST(AtomicWrite, OutputEqualToAnInputIsRefusedThroughLinks) {
  const auto d = fresh_dir("same");
  io::write_file_atomic(d / "in.bdf", "x");
  io::write_file_atomic(d / "other.bdf", "y");
  fs::create_symlink(d / "in.bdf", d / "sym.bdf");
  fs::create_hard_link(d / "in.bdf", d / "hard.bdf");
  const std::vector<fs::path> in{d / "in.bdf"};
  EXPECT_THROW(io::refuse_overwriting_input(d / "in.bdf", in), Error);
  EXPECT_THROW(io::refuse_overwriting_input(d / "sym.bdf", in), Error);
  EXPECT_THROW(io::refuse_overwriting_input(d / "hard.bdf", in), Error);
  EXPECT_THROW(io::refuse_overwriting_input(d / "." / "in.bdf", in), Error);
  EXPECT_NO_THROW(io::refuse_overwriting_input(d / "other.bdf", in));
  EXPECT_NO_THROW(io::refuse_overwriting_input(d / "new.bdf", in));
}

TEST(AtomicWrite, ReplacingKeepsThePermissionBits) {
  const auto d = fresh_dir("mode");
  io::write_file_atomic(d / "f.txt", "a");
  fs::permissions(d / "f.txt", fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  io::write_file_atomic(d / "f.txt", "b");
  EXPECT_EQ(fs::status(d / "f.txt").permissions() & fs::perms::all, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
}
