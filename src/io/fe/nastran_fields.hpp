#pragma once
// Splits Nastran bulk data into cards: small field (8 columns), large field (NAME*, 16 columns,
// '*' continuation), free field (commas) and their continuation lines ('+', '*', ',' or a blank
// field 1). Logical fields are numbered as in the QRG: 1 = first data field, 8 per logical line.
#include <array>
#include <cstring>
#include <string_view>
#include <vector>

#include "deck_text.hpp"

namespace tessera::io::fe_detail {

enum class CardKind { card, comment, other };  // other: blank, case control, after ENDDATA

struct Card {
  CardKind kind = CardKind::other;
  std::uint64_t begin = 0, end = 0;  // byte range incl. continuation lines and final newline
  std::string_view raw;              // the first line (no newline)
  std::string_view name;             // upper case, without '*'
  bool large = false;
  std::vector<std::string_view> fields;  // [0] unused; may be shorter than asked for

  std::string_view field(std::size_t i) const { return i < fields.size() ? fields[i] : std::string_view(); }
  /// Where to point a message about field i (the field, or the card start when it is absent).
  std::string_view field_at(std::size_t i) const {
    return i < fields.size() && fields[i].data() ? fields[i] : raw;
  }
  std::array<char, 16> name_buf{};
};

class CardScanner {
 public:
  explicit CardScanner(std::string_view text) : t_(text) {
    has_begin_bulk_ = find_begin_bulk();
    bulk_ = !has_begin_bulk_;
  }
  bool next(Card& c);
  bool has_begin_bulk() const { return has_begin_bulk_; }
  bool ended() const { return ended_; }

 private:
  bool find_begin_bulk();
  std::string_view line_at(std::size_t pos, std::size_t& next) const {
    const void* nl = pos < t_.size() ? std::memchr(t_.data() + pos, '\n', t_.size() - pos) : nullptr;
    std::size_t e = nl ? std::size_t(static_cast<const char*>(nl) - t_.data()) : t_.size();
    next = nl ? e + 1 : e;
    std::string_view l = t_.substr(pos, e - pos);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    return l;
  }
  static bool blank(std::string_view l) {
    for (char ch : l) if (ch != ' ' && ch != '\t') return false;
    return true;
  }
  static bool is_comment(std::string_view l) {
    for (char ch : l) { if (ch == '$') return true; if (ch != ' ') return false; }
    return false;
  }
  static bool is_continuation(std::string_view l) {
    if (l.empty()) return false;
    const char ch = l.front();
    return ch == '+' || ch == '*' || ch == ',' || ((ch == ' ' || ch == '\t') && !blank(l) && !is_comment(l));
  }
  void add_line(Card& c, std::string_view line, bool first);

  std::string_view t_;
  std::size_t pos_ = 0, bulk_start_ = 0;
  bool bulk_ = false, ended_ = false, half_open_ = false, has_begin_bulk_ = false;
};

inline bool CardScanner::find_begin_bulk() {
  for (const char* pat : {"BEGIN", "begin", "Begin"}) {
    for (std::size_t i = t_.find(pat); i != std::string_view::npos; i = t_.find(pat, i + 1)) {
      if (i != 0 && t_[i - 1] != '\n') continue;
      std::size_t nx;
      std::string_view l = line_at(i, nx);
      std::string_view rest = trim(l.substr(5));
      if (iequals_prefix(rest, "BULK")) { bulk_start_ = nx; return true; }
    }
  }
  return false;
}

inline void CardScanner::add_line(Card& c, std::string_view line, bool first) {
  if (auto d = line.find('$'); d != std::string_view::npos) line = line.substr(0, d);
  const bool free = line.find(',') != std::string_view::npos || line.find('\t') != std::string_view::npos;
  auto pad_to_line = [&] { while ((c.fields.size() - 1) % 8 != 0) c.fields.emplace_back(); };
  if (free) {
    const char sep = line.find(',') != std::string_view::npos ? ',' : '\t';
    std::size_t start = 0, idx = 0;
    const bool large = first ? c.large : (!line.empty() && line.front() == '*');
    const std::size_t per = large ? 4 : 8;
    if (!large || !half_open_) pad_to_line();
    std::size_t taken = 0;
    while (start <= line.size()) {
      std::size_t e = line.find(sep, start);
      if (e == std::string_view::npos) e = line.size();
      if (idx > 0 && taken < per) { c.fields.push_back(line.substr(start, e - start)); ++taken; }
      ++idx;
      start = e + 1;
    }
    if (large) half_open_ = !half_open_;
    return;
  }
  const bool large = first ? c.large : line.front() == '*';
  if (large) {
    if (!half_open_) pad_to_line();
    for (std::size_t k = 0; k < 4; ++k) {
      const std::size_t b = 8 + 16 * k;
      c.fields.push_back(b < line.size() ? line.substr(b, std::min<std::size_t>(16, line.size() - b)) : std::string_view(line.data(), 0));
    }
    half_open_ = !half_open_;
  } else {
    pad_to_line();
    half_open_ = false;
    for (std::size_t k = 0; k < 8; ++k) {
      const std::size_t b = 8 + 8 * k;
      c.fields.push_back(b < line.size() ? line.substr(b, std::min<std::size_t>(8, line.size() - b)) : std::string_view(line.data(), 0));
    }
  }
}

inline bool CardScanner::next(Card& c) {
  if (pos_ >= t_.size()) return false;
  std::size_t nx;
  std::string_view l = line_at(pos_, nx);
  c.begin = pos_;
  c.raw = l;
  c.fields.clear();
  if (!bulk_) {
    c.kind = CardKind::other;
    c.end = pos_ = std::max(nx, bulk_start_) ;
    if (pos_ >= bulk_start_) bulk_ = true;
    c.end = pos_;
    return true;
  }
  if (ended_ || blank(l) || is_continuation(l)) {  // orphan continuations are kept, not parsed
    c.kind = CardKind::other;
    c.end = pos_ = nx;
    return true;
  }
  if (is_comment(l)) {
    c.kind = CardKind::comment;
    c.end = pos_ = nx;
    return true;
  }
  c.kind = CardKind::card;
  // Name: up to the first comma/tab/space or column 8.
  std::size_t ne = 0;
  while (ne < l.size() && ne < 8 && l[ne] != ',' && l[ne] != ' ' && l[ne] != '\t' && l[ne] != '$') ++ne;
  if (ne == 8 && l.size() > 8 && l[8] != ' ' && l[8] != ',' && l.find(',') != std::string_view::npos) {
    while (ne < l.size() && l[ne] != ',') ++ne;  // long free-field names
  }
  std::size_t n = 0;
  c.large = false;
  for (std::size_t i = 0; i < ne && n < c.name_buf.size(); ++i) {
    char ch = l[i];
    if (ch == '*') { c.large = true; continue; }
    if (ch >= 'a' && ch <= 'z') ch = char(ch - 32);
    c.name_buf[n++] = ch;
  }
  c.name = std::string_view(c.name_buf.data(), n);
  if (c.name == "ENDDATA") {
    ended_ = true;
    c.kind = CardKind::other;
    c.end = pos_ = nx;
    return true;
  }
  c.fields.emplace_back();
  half_open_ = false;
  add_line(c, l, true);
  c.end = nx;
  // Continuations, possibly after comment lines.
  std::size_t p = nx;
  while (p < t_.size()) {
    std::size_t nx2;
    std::string_view l2 = line_at(p, nx2);
    if (is_comment(l2)) { p = nx2; continue; }
    if (!is_continuation(l2)) break;
    add_line(c, l2, false);
    c.end = p = nx2;
  }
  pos_ = c.end;
  return true;
}

}  // namespace tessera::io::fe_detail
