#pragma once
// Per-format parsers behind tessera::io::read_structure; each takes the whole (decompressed) text.
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "tessera/core/status.hpp"
#include "tessera/mol/structure/molecule.hpp"

namespace tessera::io::detail {

/// What a reader does with an atom whose coordinate (or B-factor, occupancy) is NaN or infinite: an error naming the atom
/// and its place (the default), or, with drop, leave it out and count it.
struct NonfiniteAtoms {
  bool drop = false;
  std::size_t dropped_count = 0;
  std::string first;  // "file:line: atom ..." of the first atom left out
  /// True when the atom is kept; throws ParseError at `where` when the position is not finite and
  /// atoms are not dropped. `atom` names it ("atom 17 CA ALA 3").
  bool keep(const glm::vec3& position, const SourceLocation& where, const std::string& atom);
  /// The same for one per-atom number (B-factor, occupancy); `what` names it in the message.
  bool keep_value(float value, const char* what, const SourceLocation& where, const std::string& atom);
};

mol::Molecule parse_pdb(std::string_view text, const std::string& name, NonfiniteAtoms& nonfinite);    // structure_gemmi.cpp
mol::Molecule parse_mmcif(std::string_view text, const std::string& name, NonfiniteAtoms& nonfinite);  // structure_gemmi.cpp
mol::Molecule parse_pqr(std::string_view text, const std::string& name, NonfiniteAtoms& nonfinite);    // structure_pqr.cpp
mol::Molecule parse_gro(std::string_view text, const std::string& name, NonfiniteAtoms& nonfinite);    // structure_gro.cpp
mol::Molecule parse_psf(std::string_view text, const std::string& name);    // structure_psf.cpp (no coordinates)

/// A count from a header capped by the entries the bytes that follow can hold (each at least
/// `min_entry_bytes`): what to reserve, so a count that lies costs no memory and the reader fails
/// where the entries run out, at that line.
std::size_t reserve_bound(long count, std::size_t min_entry_bytes, std::size_t bytes_left);

/// Splits text into lines (without '\n' or '\r'), numbered from 1.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    line = text_.substr(pos_, end - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end + 1;
    ++line_;
    return true;
  }
  int line() const { return line_; }
  std::size_t offset() const { return pos_ < text_.size() ? pos_ : text_.size(); }  // start of the next line

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 0;
};

/// Whitespace-separated tokens with their 1-based start columns.
struct Token { std::string_view text; int column; };
void split_tokens(std::string_view line, std::vector<Token>& out);

/// Parse a whole token as a number or throw ParseError naming what was expected.
double parse_real(std::string_view s, const std::string& file, int line, int column, const char* what);
long parse_integer(std::string_view s, const std::string& file, int line, int column, const char* what);

}  // namespace tessera::io::detail
