#include "deck_text.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#ifdef __linux__
#include <sys/mman.h>
#endif

#include "tessera/io/atomic_file.hpp"
#include "tessera/io/input_file.hpp"

namespace tessera::io::fe_detail {

SourceLocation DeckText::locate(std::uint64_t offset) const {
  SourceLocation loc;
  if (chunks.empty()) return loc;
  auto it = std::upper_bound(chunks.begin(), chunks.end(), offset, [](std::uint64_t o, const TextChunk& c) { return o < c.begin; });
  if (it != chunks.begin()) --it;
  loc.file = files[it->file];
  const std::string& t = text_ref ? *text_ref : text;
  offset = std::min<std::uint64_t>(offset, t.size());
  int line = it->first_line;
  std::uint64_t line_start = it->begin;
  for (std::uint64_t i = it->begin; i < offset; ++i)
    if (t[i] == '\n') { ++line; line_start = i + 1; }
  loc.line = line;
  loc.column = int(offset - line_start) + 1;
  return loc;
}

std::string read_whole_file(const std::filesystem::path& path);

namespace {

void splice(DeckText& out, const std::string& content, const std::filesystem::path& name, IncludeMatcher matcher, int depth,
            std::int32_t span) {
  const std::size_t file = out.files.size();
  out.files.push_back(name.filename().string());
  out.chunks.push_back({out.text.size(), file, 1});
  std::size_t pos = 0, line_no = 1;
  while (pos < content.size()) {
    std::size_t eol = content.find('\n', pos);
    std::size_t end = eol == std::string::npos ? content.size() : eol + 1;
    std::string_view line(content.data() + pos, (eol == std::string::npos ? content.size() : eol) - pos);
    std::string_view next;
    if (end < content.size()) {
      std::size_t e2 = content.find('\n', end);
      next = std::string_view(content.data() + end, (e2 == std::string::npos ? content.size() : e2) - end);
    }
    bool uses_next = false;
    std::string inc = matcher ? matcher(line, next, uses_next) : std::string();
    if (!inc.empty()) {
      const SourceLocation here{out.files[file], int(line_no), 1};
      if (depth >= 16) throw ParseError(here, "INCLUDE nested deeper than 16 levels");
      if (++out.include_count > max_include_count)
        throw ParseError(here, "more than " + std::to_string(max_include_count) +
                                   " INCLUDE statements expanded (files including each other many times?)");
      std::filesystem::path p(inc);
      if (p.is_relative()) p = name.parent_path() / p;
      std::error_code ec;
      const auto canon = std::filesystem::weakly_canonical(p, ec);
      for (const auto& open : out.include_stack)
        if (!ec && open == canon) throw ParseError(here, "INCLUDE cycle: \"" + shorten_for_message(inc, 200) + "\" is already being read");
      std::uint64_t size = 0;
      try {
        size = check_input_file(p);  // regular files only: never blocks on a FIFO or device
      } catch (const Error& e) {
        throw ParseError(here, "included file " + std::string(e.what()));
      }
      if (out.text.size() + size > max_include_bytes)
        throw ParseError(here, "INCLUDE expansion exceeds " + std::to_string(max_include_bytes) + " bytes");
      std::string sub;
      try {
        sub = read_input_file(p);
      } catch (const Error& e) {
        throw ParseError(here, "cannot read included file: " + std::string(e.what()));
      }
      check_line_length(sub, p.filename().string());
      fe::IncludeSpan inc_span;
      inc_span.parent = span;
      inc_span.name = inc;
      inc_span.source = p.string();
      inc_span.original_size = sub.size();
      inc_span.added_newline = !sub.empty() && sub.back() != '\n';
      if (inc_span.added_newline) sub.push_back('\n');
      const std::size_t statement_begin = pos;
      if (uses_next && end < content.size()) {
        std::size_t e2 = content.find('\n', end);
        end = e2 == std::string::npos ? content.size() : e2 + 1;
        ++line_no;
      }
      inc_span.statement = content.substr(statement_begin, end - statement_begin);
      if (inc_span.statement.empty() || inc_span.statement.back() != '\n') inc_span.statement.push_back('\n');
      inc_span.begin = out.text.size();
      const auto k = std::int32_t(out.includes.size());
      out.includes.push_back(std::move(inc_span));
      out.include_stack.push_back(ec ? p : canon);
      splice(out, sub, p, matcher, depth + 1, k);
      out.include_stack.pop_back();
      out.includes[std::size_t(k)].end = out.text.size();
      out.chunks.push_back({out.text.size(), file, int(line_no) + 1});
    } else {
      out.text.append(content, pos, end - pos);
    }
    pos = end;
    ++line_no;
  }
}

}  // namespace

DeckText make_deck_text(std::string text, const std::filesystem::path& name, IncludeMatcher matcher) {
  check_line_length(text, name.filename().string());
  DeckText out;
  // Fast path: no include statement anywhere (the common, big case) -> no copy.
  bool maybe_include = false;
  for (const char* pat : {"NCLUDE", "nclude", "Nclude"}) {
    for (std::size_t i = text.find(pat); i != std::string::npos && !maybe_include; i = text.find(pat, i + 1))
      if (i >= 1 && (text[i - 1] == 'I' || text[i - 1] == 'i')) maybe_include = true;
  }
  if (!maybe_include || !matcher) {
    out.files.push_back(name.filename().string());
    out.chunks.push_back({0, 0, 1});
    out.text = std::move(text);
  } else {
    std::error_code ec;
    const auto canon = std::filesystem::weakly_canonical(name, ec);
    if (!ec) out.include_stack.push_back(canon);
    splice(out, text, name, matcher, 0, -1);
  }
  out.path = name.string();
  return out;
}

void adopt_includes(DeckText& deck, fe::DeckSource& src) {
  src.path = deck.path;
  src.includes = std::move(deck.includes);
  if (src.includes.empty()) return;
  std::vector<std::uint64_t> cuts;
  for (const auto& s : src.includes) { cuts.push_back(s.begin); cuts.push_back(s.end); }
  std::sort(cuts.begin(), cuts.end());
  std::vector<fe::SourceRecord> out;
  out.reserve(src.records.size() + cuts.size());
  for (const auto& r : src.records) {
    fe::SourceRecord rest = r;
    if (r.kind == fe::RecordKind::verbatim) {
      // Cuts strictly inside this record split it; a card that continues across a file edge
      // (not verbatim) stays whole and is written back where it began.
      auto it = std::upper_bound(cuts.begin(), cuts.end(), r.begin);
      for (; it != cuts.end() && *it < r.begin + r.length; ++it) {
        fe::SourceRecord head = rest;
        head.length = std::uint32_t(*it - rest.begin);
        out.push_back(head);
        rest.length -= head.length;
        rest.begin = *it;
      }
    }
    out.push_back(rest);
  }
  src.records = std::move(out);
}

std::string read_whole_file(const std::filesystem::path& path) {
  // One read into a buffer of the file's size (no stream buffering, no regrowth copies), after the
  // input policy said it is a regular file of a size we accept.
  const std::uint64_t size = check_input_file(path);
  if (size > max_text_input_bytes) return read_input_file(path);  // throws the size message
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw Error(StatusCode::io_error, path.string() + ": cannot open: " + std::strerror(errno));
  std::string s;
  if (size > 0) {
    s.reserve(std::size_t(size));
#ifdef __linux__
    const std::uintptr_t a = reinterpret_cast<std::uintptr_t>(s.data()), huge = 2u << 20;
    const std::uintptr_t b = (a + huge - 1) & ~(huge - 1), e = (a + std::size_t(size)) & ~(huge - 1);
    if (e > b) madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);
#endif
    s.resize(std::size_t(size));
    s.resize(std::fread(s.data(), 1, s.size(), f));
  }
  const bool bad = std::ferror(f) != 0;
  std::fclose(f);
  if (bad) throw Error(StatusCode::io_error, path.string() + ": read error");
  return s;
}

DeckText load_deck_text(const std::filesystem::path& path, IncludeMatcher matcher) {
  return make_deck_text(read_whole_file(path), path, matcher);
}

}  // namespace tessera::io::fe_detail
