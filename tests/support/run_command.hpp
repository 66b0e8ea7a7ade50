#pragma once
// Runs a shell command for end-to-end tests, capturing exit status, stdout and stderr.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "test_paths.hpp"

namespace tessera::test {

struct CommandResult {
  int rc = -1;
  std::string out, err;
};

inline CommandResult run_command(const std::string& cmd) {
  static int counter = 0;
  auto dir = out_dir("cmd");
  auto out = dir / ("out" + std::to_string(getpid()) + "_" + std::to_string(counter) + ".txt");
  auto err = dir / ("err" + std::to_string(getpid()) + "_" + std::to_string(counter++) + ".txt");
  std::string full = "( " + cmd + " ) >" + out.string() + " 2>" + err.string() + " </dev/null";
  int status = std::system(full.c_str());
  CommandResult r;
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  auto slurp = [](const std::filesystem::path& p) { std::ifstream in(p); std::stringstream ss; ss << in.rdbuf(); return ss.str(); };
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

/// `text` in single quotes for the shell. Appended, not `"'" + std::string&&`: GCC 12 at -O3 takes
/// that insert for an overlapping memcpy (a -Wrestrict false positive).
inline std::string shell_quoted(const std::string& text) {
  std::string q;
  q.reserve(text.size() + 2);
  q.append(1, '\'').append(text).append(1, '\'');
  return q;
}

/// The `tessera` binary, quoted for the shell.
inline std::string tessera_cmd() { return shell_quoted(exe().string()); }

inline int line_count(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n + (!s.empty() && s.back() != '\n');
}

}  // namespace tessera::test
