#pragma once
// Deterministic damage to real files, as a user meets it (truncation, flipped bytes, NUL bytes,
// duplicated and deleted lines, huge and non-finite numbers, long lines, CR-only and CRLF line
// ends, empty files). Shared by the library campaign (mutation_test.cpp) and the CLI one.
#include <cstdint>
#include <string>
#include <vector>

namespace tessera::test {

struct Mutation {
  std::string kind;  // "truncate", "flip", "nul", "dup_line", "del_line", "huge", "nonfinite", "long_line", "cr_only", "crlf", "empty"
  std::string text;
  std::string label;  // kind and where, for messages
};

class Lcg {  // the same sequence on every platform, unlike std:: distributions
 public:
  explicit Lcg(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next() { s_ = s_ * 6364136223846793005ull + 1442695040888963407ull; return s_ >> 33; }
  std::size_t below(std::size_t n) { return n ? std::size_t(next() % n) : 0; }

 private:
  std::uint64_t s_;
};

inline std::vector<std::size_t> line_starts(const std::string& t) {
  std::vector<std::size_t> s{0};
  for (std::size_t i = 0; i + 1 < t.size(); ++i)
    if (t[i] == '\n') s.push_back(i + 1);
  return s;
}

/// Numeric tokens (digits with optional sign, point, exponent) as [begin, end) byte ranges.
inline std::vector<std::pair<std::size_t, std::size_t>> number_tokens(const std::string& t) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  auto numch = [](char c) { return (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E'; };
  for (std::size_t i = 0; i < t.size();) {
    if (numch(t[i]) && (i == 0 || t[i - 1] == ' ' || t[i - 1] == ',' || t[i - 1] == '\n')) {
      std::size_t e = i;
      bool digit = false;
      while (e < t.size() && numch(t[e])) digit |= t[e] >= '0' && t[e] <= '9', ++e;
      if (digit && e - i >= 5 && (e == t.size() || t[e] == ' ' || t[e] == ',' || t[e] == '\n' || t[e] == '\r')) out.push_back({i, e});
      i = e;
    } else {
      ++i;
    }
  }
  return out;
}

/// About `per_kind` cases of each kind (one for the whole-file kinds), the same for the same input.
inline std::vector<Mutation> mutations(const std::string& t, int per_kind, std::uint64_t seed, bool binary = false) {
  std::vector<Mutation> out;
  Lcg r(seed);
  const auto lines = line_starts(t);
  auto add = [&](const std::string& kind, std::string text, const std::string& where) { out.push_back({kind, std::move(text), kind + " " + where}); };
  for (int k = 1; k <= per_kind; ++k) {
    const std::size_t cut = t.size() * std::size_t(k) / std::size_t(per_kind + 1);
    add("truncate", t.substr(0, cut), "at byte " + std::to_string(cut));
  }
  for (int k = 0; k < per_kind; ++k) {
    const std::size_t at = r.below(t.size());
    std::string m = t;
    m[at] = char(m[at] ^ 0x80);
    add("flip", m, "byte " + std::to_string(at));
  }
  for (int k = 0; k < per_kind; ++k) {
    const std::size_t at = r.below(t.size());
    std::string m = t;
    m.insert(m.begin() + std::ptrdiff_t(at), '\0');
    add("nul", m, "at byte " + std::to_string(at));
  }
  if (!binary) {
    for (int k = 0; k < per_kind; ++k) {
      const std::size_t l = r.below(lines.size());
      const std::size_t b = lines[l], e = l + 1 < lines.size() ? lines[l + 1] : t.size();
      std::string line = t.substr(b, e - b);
      if (line.empty() || line.back() != '\n') line += '\n';
      add("dup_line", t.substr(0, e) + (e == t.size() && t.back() != '\n' ? "\n" : "") + line + t.substr(e), "line " + std::to_string(l + 1));
      const std::size_t d = r.below(lines.size());
      const std::size_t db = lines[d], de = d + 1 < lines.size() ? lines[d + 1] : t.size();
      add("del_line", t.substr(0, db) + t.substr(de), "line " + std::to_string(d + 1));
    }
    const auto nums = number_tokens(t);
    for (int k = 0; k < per_kind && !nums.empty(); ++k) {
      for (const char* v : {"1e999", "nan", "-inf"}) {
        const auto [b, e] = nums[r.below(nums.size())];
        std::string m = t;
        std::string val(v);
        m.replace(b, e - b, std::string(e - b - val.size(), ' ') + val);  // same width: fixed-field decks keep their columns
        add(std::string(v) == "1e999" ? "huge" : "nonfinite", m, std::string(v) + " at byte " + std::to_string(b));
      }
    }
    const std::size_t l = lines[r.below(lines.size())];
    add("long_line", t.substr(0, l) + std::string((std::size_t(1) << 20) + 100, '7') + "\n" + t.substr(l), "before byte " + std::to_string(l));
    add("long_line", t.substr(0, l) + std::string(5000, 'x') + "\n" + t.substr(l), "(5000 bytes) before byte " + std::to_string(l));
    std::string cr = t, crlf;
    for (char& c : cr) if (c == '\n') c = '\r';
    for (char c : t) { if (c == '\n') crlf += '\r'; crlf += c; }
    add("cr_only", cr, "");
    add("crlf", crlf, "");
  }
  add("empty", "", "");
  return out;
}

}  // namespace tessera::test
