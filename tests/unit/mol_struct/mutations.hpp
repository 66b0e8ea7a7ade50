#pragma once
// Deterministic damage of real files for the mutation tests (tests/unit/mol_struct and mol_traj):
// truncations, flipped bytes, duplicated and deleted lines, huge and non-finite numbers, long
// lines, NUL bytes, CR and CRLF line ends, the empty file. Each case is named so a failure says
// which damage it was; the seed is fixed, so the campaign is the same on every run.
#include <cstddef>
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace tessera::test {

struct Mutation {
  std::string kind;   // class of damage ("truncate", "flip", ...)
  std::string bytes;  // the damaged file
};

namespace detail {

inline std::vector<std::size_t> line_starts(const std::string& s) {
  std::vector<std::size_t> at{0};
  for (std::size_t i = 0; i + 1 < s.size(); ++i)
    if (s[i] == '\n') at.push_back(i + 1);
  return at;
}

// Start and length of the numeric tokens (digits with '.', '-', 'e') of a text.
inline std::vector<std::pair<std::size_t, std::size_t>> numbers(const std::string& s) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < s.size();) {
    if ((s[i] >= '0' && s[i] <= '9') && s.find('.', i) < s.find_first_of(" \t\n", i)) {
      std::size_t j = i;
      while (j < s.size() && ((s[j] >= '0' && s[j] <= '9') || s[j] == '.')) ++j;
      out.push_back({i, j - i});
      i = j;
    } else {
      ++i;
    }
  }
  return out;
}

}  // namespace detail

/// `per_kind` cases of every random kind plus the fixed ones (empty, CR, CRLF), from `good`.
/// Binary files get the byte-level kinds; text files also the line and number kinds.
inline std::vector<Mutation> mutations(const std::string& good, bool text, int per_kind, std::uint32_t seed) {
  std::mt19937 rng(seed);
  auto pick = [&](std::size_t n) { return n ? std::size_t(rng() % n) : 0; };
  std::vector<Mutation> out;
  const auto lines = detail::line_starts(good);
  const auto nums = text ? detail::numbers(good) : std::vector<std::pair<std::size_t, std::size_t>>{};
  auto line_end = [&](std::size_t k) { return k + 1 < lines.size() ? lines[k + 1] : good.size(); };
  for (int n = 0; n < per_kind; ++n) {
    out.push_back({"truncate", good.substr(0, pick(good.size()))});
    std::string f = good;
    for (int k = 0; k < 1 + n % 3; ++k) f[pick(f.size())] ^= char(1 + rng() % 255);
    out.push_back({"flip", f});
    std::string z = good;
    z.insert(pick(z.size()), std::string(1 + n % 4, '\0'));
    out.push_back({"nul", z});
    if (text) {
      const std::size_t k = pick(lines.size());
      std::string d = good;
      d.insert(lines[k], good.substr(lines[k], line_end(k) - lines[k]));
      out.push_back({"duplicate_line", d});
      std::string e = good;
      e.erase(lines[k], line_end(k) - lines[k]);
      out.push_back({"delete_line", e});
      std::string l = good;
      l.insert(line_end(k) - (line_end(k) > lines[k] ? 1 : 0), std::string(100000, '7'));
      out.push_back({"long_line", l});
      if (!nums.empty()) {
        const auto [at, len] = nums[pick(nums.size())];
        static const char* huge[] = {"1e39", "99999999", "1e308", "-3.4e38", "2147483648"};
        static const char* nonfinite[] = {"nan", "inf", "-inf", "NaN", "infinity"};
        std::string h = good;
        h.replace(at, len, huge[n % 5]);
        out.push_back({"huge_number", h});
        std::string q = good;
        q.replace(at, len, nonfinite[n % 5]);
        out.push_back({"nonfinite", q});
      }
    } else {
      // Binary: a block of bytes doubled or removed (frames shifted, counts that no longer add up).
      const std::size_t at = pick(good.size()), len = 1 + pick(std::min<std::size_t>(4096, good.size() - at));
      std::string d = good;
      d.insert(at, good.substr(at, len));
      out.push_back({"duplicate_block", d});
      std::string e = good;
      e.erase(at, len);
      out.push_back({"delete_block", e});
    }
  }
  std::string cr = good, crlf;
  for (char& c : cr)
    if (c == '\n') c = '\r';
  crlf.reserve(good.size() + lines.size());
  for (char c : good) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  out.push_back({"cr_only", cr});
  out.push_back({"crlf", crlf});
  out.push_back({"empty", ""});
  return out;
}

/// Outcome classes of the campaign (docs/reliability.md).
enum class Outcome { located_error, file_error, unchanged, changed_valid, unlocated_error, crash };
inline const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::located_error: return "located error";
    case Outcome::file_error: return "whole-file error";
    case Outcome::unchanged: return "unchanged result";
    case Outcome::changed_valid: return "changed, valid result";
    case Outcome::unlocated_error: return "UNLOCATED error";
    case Outcome::crash: return "CRASH / foreign exception";
  }
  return "?";
}

/// Counts per (reader, outcome) and prints them as the figures docs/reliability.md quotes.
struct Tally {
  std::map<std::string, std::map<Outcome, int>> by_reader;
  void add(const std::string& reader, Outcome o) { ++by_reader[reader][o]; }
  int count(Outcome o) const {
    int n = 0;
    for (const auto& [r, m] : by_reader)
      if (auto it = m.find(o); it != m.end()) n += it->second;
    return n;
  }
  std::string table() const {
    std::string s = "| reader | cases | located error | whole-file error | unchanged | changed, valid | unlocated | crash |\n"
                    "|---|---|---|---|---|---|---|---|\n";
    for (const auto& [r, m] : by_reader) {
      int total = 0;
      for (const auto& [o, n] : m) total += n;
      auto get = [&](Outcome o) { auto it = m.find(o); return std::to_string(it == m.end() ? 0 : it->second); };
      s += "| " + r + " | " + std::to_string(total) + " | " + get(Outcome::located_error) + " | " +
           get(Outcome::file_error) + " | " +
           get(Outcome::unchanged) + " | " + get(Outcome::changed_valid) + " | " + get(Outcome::unlocated_error) +
           " | " + get(Outcome::crash) + " |\n";
    }
    return s;
  }
};

/// True when a message carries a C++ library's text (std::bad_alloc, vector::_M_range_check, ...),
/// which must never reach the user.
inline bool library_text(const std::string& m) {
  for (const char* t : {"_M_", "bad_alloc", "vector::", "basic_string", "std::", "max_size()", "out_of_range"})
    if (m.find(t) != std::string::npos) return true;
  return false;
}

/// A message is located when it names the file and a place in it: line (file:N), byte or frame.
/// A whole-file error (an empty file, no atoms at all) names the file only.
inline bool located(const std::string& message, const std::string& file) {
  if (message.find(file) == std::string::npos) return false;
  if (message.find(" byte ") != std::string::npos || message.find("frame ") != std::string::npos) return true;
  const std::size_t at = message.find(file + ":");
  return at != std::string::npos && at + file.size() + 1 < message.size() &&
         message[at + file.size() + 1] >= '0' && message[at + file.size() + 1] <= '9';
}

}  // namespace tessera::test
