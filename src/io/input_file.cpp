#include "tessera/io/input_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "tessera/core/status.hpp"

namespace tessera::io {

namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& why) {
  throw Error(StatusCode::io_error, path.string() + ": " + why);
}

}  // namespace

std::uint64_t check_input_file(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    const int e = errno;
    if (e == ENOENT || e == ENOTDIR) fail(path, "no such file");
    fail(path, std::string("cannot open: ") + std::strerror(e));
  }
  if (S_ISDIR(st.st_mode)) fail(path, "is a directory, expected a file");
  if (S_ISFIFO(st.st_mode)) fail(path, "is a FIFO (named pipe), expected a regular file");
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) fail(path, "is a device, expected a regular file");
  if (S_ISSOCK(st.st_mode)) fail(path, "is a socket, expected a regular file");
  if (!S_ISREG(st.st_mode)) fail(path, "is not a regular file");
  if (::access(path.c_str(), R_OK) != 0) fail(path, std::string("cannot open: ") + std::strerror(errno));
  return std::uint64_t(st.st_size);
}

std::string read_input_file(const std::filesystem::path& path, std::uint64_t max_bytes) {
  const std::uint64_t size = check_input_file(path);
  if (size > max_bytes)
    fail(path, "file of " + std::to_string(size) + " bytes is over the limit of " + std::to_string(max_bytes) + " bytes");
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) fail(path, std::string("cannot open: ") + std::strerror(errno));
  std::string text(size, '\0');
  const std::size_t got = size ? std::fread(text.data(), 1, size, f) : 0;
  const bool err = std::ferror(f);
  std::fclose(f);
  if (err) fail(path, "read error");
  text.resize(got);  // the file shrank while read: what was there
  return text;
}

std::string shorten_for_message(std::string_view value, std::size_t max_chars) {
  std::string out;
  std::size_t chars = 0, i = 0;
  for (; i < value.size() && chars < max_chars; ++chars) {
    const unsigned char c = static_cast<unsigned char>(value[i]);
    std::size_t len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 1;
    if (i + len > value.size()) len = 1;
    if (len == 1) out += (c < 0x20 || c == 0x7f || c >= 0x80) ? '?' : char(c);
    else out.append(value.substr(i, len));
    i += len;
  }
  if (i < value.size()) out += "... (" + std::to_string(value.size()) + " bytes)";
  return out;
}

}  // namespace tessera::io
