#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "structure_parsers.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/input_file.hpp"

namespace tessera::io::detail {

void split_tokens(std::string_view line, std::vector<Token>& out) {
  out.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i >= line.size()) break;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
    out.push_back({line.substr(i, j - i), int(i) + 1});
    i = j;
  }
}

namespace {
std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// A whole token (blanks and one leading '+' allowed) as a T, or the ParseError "expected
// <expected> for <what>".
template <class T>
T parse_number(std::string_view s, const std::string& file, int line, int column, const char* what, const char* expected) {
  std::string_view t = trim(s);
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  T v = 0;
  auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size())
    throw ParseError(SourceLocation{file, line, column},
                     std::string("expected ") + expected + " for " + what + ", got \"" + shorten_for_message(s) + "\"");
  return v;
}
}  // namespace

double parse_real(std::string_view s, const std::string& file, int line, int column, const char* what) {
  return parse_number<double>(s, file, line, column, what, "a real number");
}

long parse_integer(std::string_view s, const std::string& file, int line, int column, const char* what) {
  return parse_number<long>(s, file, line, column, what, "an integer");
}

bool NonfiniteAtoms::keep(const glm::vec3& p, const SourceLocation& where, const std::string& atom) {
  if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) return true;
  if (!drop) {
    char v[96];
    std::snprintf(v, sizeof v, "(%g, %g, %g)", double(p.x), double(p.y), double(p.z));
    throw ParseError(where, atom + ": coordinate " + v + " is not finite; --drop-nonfinite leaves such atoms out");
  }
  if (dropped_count++ == 0) first = where.str() + ": " + atom;
  return false;
}

bool NonfiniteAtoms::keep_value(float v, const char* what, const SourceLocation& where, const std::string& atom) {
  if (std::isfinite(v)) return true;
  if (!drop) throw ParseError(where, atom + ": " + what + " " + std::to_string(v) + " is not finite; --drop-nonfinite leaves such atoms out");
  if (dropped_count++ == 0) first = where.str() + ": " + atom;
  return false;
}

std::size_t reserve_bound(long count, std::size_t min_entry_bytes, std::size_t bytes_left) {
  if (count <= 0) return 0;
  return std::min<std::size_t>(std::size_t(count), bytes_left / min_entry_bytes + 1);
}

}  // namespace tessera::io::detail
