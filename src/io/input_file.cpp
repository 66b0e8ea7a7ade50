#include "tessera/io/input_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <new>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "tessera/core/status.hpp"

namespace tessera::io {

namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& why) {
  throw Error(StatusCode::io_error, path.string() + ": " + why);
}

std::string bytes_text(std::uint64_t n) {
  char b[64];
  if (n >= (std::uint64_t(1) << 30)) std::snprintf(b, sizeof b, "%llu bytes (%.1f GiB)", (unsigned long long)n, double(n) / double(1 << 30));
  else if (n >= (std::uint64_t(1) << 20)) std::snprintf(b, sizeof b, "%llu bytes (%.1f MiB)", (unsigned long long)n, double(n) / double(1 << 20));
  else std::snprintf(b, sizeof b, "%llu bytes", (unsigned long long)n);
  return b;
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
  if (size > max_bytes) fail(path, "file of " + bytes_text(size) + " is over the limit of " + bytes_text(max_bytes));
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) fail(path, std::string("cannot open: ") + std::strerror(errno));
  std::string text(size, '\0');
  const std::size_t got = size ? std::fread(text.data(), 1, size, f) : 0;
  const bool err = std::ferror(f);
  const int e = errno;
  std::fclose(f);
  if (err) fail(path, std::string("read error: ") + std::strerror(e));
  text.resize(got);  // the file shrank while read: what was there
  return text;
}

TextShape text_shape(std::string_view text) {
  TextShape s;
  s.bytes = text.size();
  std::uint64_t line_start = 0;
  int line = 1;
  const char* p = text.data();
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;) {
    const void* nl = std::memchr(p + i, '\n', n - i);
    const std::size_t e = nl ? std::size_t(static_cast<const char*>(nl) - p) : n;
    std::uint64_t len = e - line_start;
    if (len > 0 && p[e - 1] == '\r') --len;
    if (len > s.longest_line) { s.longest_line = len; s.longest_line_at = line_start; s.longest_line_number = line; }
    if (!nl) break;
    ++s.lf_count;
    ++line;
    i = e + 1;
    line_start = i;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(p[i]);
    if (c >= 0x20 && c != 0x7f) continue;
    if (c == '\r') ++s.cr_count;
    else if (c == 0) { ++s.nul_count; ++s.binary_count; }
    else if (c != '\n' && c != '\t' && c != '\f') ++s.binary_count;
  }
  return s;
}

std::string describe_text_shape(const TextShape& s) {
  if (s.bytes == 0) return "the file is empty";
  if (s.nul_count == s.bytes) return "the file holds only NUL bytes";
  if (s.lf_count == 0 && s.cr_count > 1) return "the file uses CR-only line endings (classic Mac OS); convert them to LF";
  if (s.binary_count * 20 > s.bytes) return "the file is binary data, not text";
  return "";
}

void check_line_length(std::string_view text, const std::string& name, std::size_t limit) {
  if (text.size() <= limit) return;
  // memchr only (the common case: a big deck with short lines); the full shape when it fails.
  bool too_long = false;
  for (std::size_t i = 0; i < text.size() && !too_long;) {
    const void* nl = std::memchr(text.data() + i, '\n', text.size() - i);
    const std::size_t e = nl ? std::size_t(static_cast<const char*>(nl) - text.data()) : text.size();
    too_long = e - i > limit + 1;
    i = e + 1;
  }
  if (!too_long) return;
  const TextShape s = text_shape(text);
  if (s.longest_line <= limit) return;
  std::string why = "line of " + bytes_text(s.longest_line) + " is over the limit of " + bytes_text(limit);
  if (s.lf_count == 0 && s.cr_count > 1) why += " (the file uses CR-only line endings; convert them to LF)";
  else if (s.binary_count * 20 > s.bytes) why += " (the file is binary data, not text)";
  throw ParseError(SourceLocation{name, s.longest_line_number, 1}, why);
}

void check_json_depth(std::string_view text, const std::string& name, std::size_t limit) {
  std::size_t depth = 0;
  int line = 1, col = 1;
  bool in_string = false, escape = false;
  for (std::size_t i = 0; i < text.size(); ++i, ++col) {
    const char c = text[i];
    if (c == '\n') { ++line; col = 0; continue; }
    if (in_string) {
      if (escape) escape = false;
      else if (c == '\\') escape = true;
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    else if (c == '[' || c == '{') {
      if (++depth > limit)
        throw ParseError(SourceLocation{name, line, col}, "JSON nested deeper than " + std::to_string(limit) + " levels");
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

std::string user_message(const std::exception& e, std::string_view subject) {
  const std::string who = subject.empty() ? std::string("tessera") : std::string(subject);
  if (dynamic_cast<const Error*>(&e)) return e.what();
  if (dynamic_cast<const std::bad_alloc*>(&e))
    return who + ": out of memory (a size or count in the input is larger than this machine can hold)";
  if (dynamic_cast<const std::length_error*>(&e)) return who + ": a size or count in the input is too large to hold";
  if (dynamic_cast<const std::out_of_range*>(&e)) return who + ": an index or value in the input is out of range";
  if (const auto* j = dynamic_cast<const nlohmann::json::exception*>(&e)) {
    std::string m = j->what();
    if (auto p = m.find("] "); m.starts_with("[json.exception") && p != std::string::npos) m = m.substr(p + 2);
    return who + ": " + m;
  }
  return who + ": internal error (" + shorten_for_message(e.what(), 120) + ")";
}

std::string user_message(std::exception_ptr e, std::string_view subject) {
  try {
    if (e) std::rethrow_exception(e);
  } catch (const std::exception& x) {
    return user_message(x, subject);
  } catch (...) {
  }
  return (subject.empty() ? std::string("tessera") : std::string(subject)) + ": internal error (unknown exception)";
}

}  // namespace tessera::io
