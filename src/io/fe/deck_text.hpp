#pragma once
// Shared pieces of the deck readers: the whole text with INCLUDEs inlined, mapping a byte offset
// back to file:line:col for messages, and allocation-free number parsing with std::from_chars.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "tessera/core/status.hpp"
#include "tessera/fe/model/model_source.hpp"

namespace tessera::io::fe_detail {

/// A stretch of DeckText::text that came from one file, starting at `first_line` of it.
struct TextChunk {
  std::uint64_t begin = 0;
  std::size_t file = 0;
  int first_line = 1;
};

struct DeckText {
  std::string text;
  std::vector<std::string> files;  // display names
  std::vector<TextChunk> chunks;   // sorted by begin
  std::vector<fe::IncludeSpan> includes;
  std::string path;                // the main file
  const std::string* text_ref = nullptr;  // where `text` went when a reader moved it out
  std::size_t include_count = 0;          // INCLUDE statements expanded so far
  std::vector<std::filesystem::path> include_stack;  // files being read (cycle check)
  SourceLocation locate(std::uint64_t offset) const;
  [[noreturn]] void fail(std::uint64_t offset, const std::string& what) const { throw ParseError(locate(offset), what); }
  [[noreturn]] void fail(const char* at, const std::string& what) const {
    fail(std::uint64_t(at - (text_ref ? *text_ref : text).data()), what);
  }
};

/// How an include statement looks in a format: returns the included file name (may be relative)
/// if `line` is one, else empty. `line` has no newline.
using IncludeMatcher = std::string (*)(std::string_view line, std::string_view next_line, bool& uses_next);

/// The whole file in one read; throws Error(io_error).
std::string read_whole_file(const std::filesystem::path& path);
/// Reads `path` and splices included files in place of their include statement (depth <= 16).
DeckText load_deck_text(const std::filesystem::path& path, IncludeMatcher matcher);
/// Same for text already in memory; includes resolve relative to `name`'s folder.
DeckText make_deck_text(std::string text, const std::filesystem::path& name, IncludeMatcher matcher);
/// Hands the include spans to the source and splits verbatim records at their edges, so every
/// record lies in one file and a writer can put each file back together.
void adopt_includes(DeckText& deck, fe::DeckSource& src);

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r' || s.front() == '\n')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r' || s.back() == '\n')) s.remove_suffix(1);
  return s;
}

inline bool iequals_prefix(std::string_view s, std::string_view prefix) {
  if (s.size() < prefix.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i) {
    char c = s[i];
    if (c >= 'a' && c <= 'z') c = char(c - 32);
    if (c != prefix[i]) return false;
  }
  return true;
}

/// An integer with optional sign and surrounding blanks, in one pass (the hot path of every deck
/// reader: three to eight of these per card).
inline bool parse_int(std::string_view s, std::int64_t& out) {
  const char *p = s.data(), *e = p + s.size();
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (p < e && blank(*p)) ++p;
  while (e > p && blank(e[-1])) --e;
  bool neg = false;
  if (p < e && (*p == '+' || *p == '-')) neg = *p++ == '-';
  if (p == e || e - p > 18) {  // 19+ digits may overflow: let from_chars decide
    if (p == e) return false;
    auto [q, ec] = std::from_chars(neg ? p - 1 : p, e, out);
    return ec == std::errc() && q == e;
  }
  std::int64_t v = 0;
  for (; p < e; ++p) {
    const unsigned d = unsigned(*p) - '0';
    if (d > 9) return false;
    v = v * 10 + d;
  }
  out = neg ? -v : v;
  return true;
}

/// Reals as FE decks write them: 1.5, -2.E+4, 1.5D-3, and Nastran's shorthand 1.5-3, -2.+4, 7.+.
inline bool parse_real(std::string_view s, double& out) {
  s = trim(s);
  if (s.empty() || s.size() > 40) return false;
  char buf[48];
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (n + 2 > sizeof buf) return false;  // each char may add an 'e': stay inside buf
    char c = s[i];
    if (c == 'D' || c == 'd') c = 'e';
    if (c == 'E') c = 'e';
    if ((c == '+' || c == '-') && i > 0 && n == 0) return false;                // "++1", "+-1"
    if ((c == '+' || c == '-') && n > 0 && buf[n - 1] != 'e') buf[n++] = 'e';  // shorthand exponent
    if (c == '+' && (n == 0 || buf[n - 1] == 'e')) continue;                  // from_chars rejects '+'
    buf[n++] = c;
  }
  if (n > 0 && buf[n - 1] == 'e') return false;
  auto [p, ec] = std::from_chars(buf, buf + n, out);
  return ec == std::errc() && p == buf + n && std::isfinite(out);  // "nan"/"inf" are not FE numbers
}

}  // namespace tessera::io::fe_detail
