#pragma once
// Per-format parsers behind tessera::io::read_structure; each takes the whole (decompressed) text.
#include <string>
#include <string_view>

#include "tessera/mol/structure/molecule.hpp"

namespace tessera::io::detail {

mol::Molecule parse_pdb(std::string_view text, const std::string& name);    // structure_gemmi.cpp
mol::Molecule parse_mmcif(std::string_view text, const std::string& name);  // structure_gemmi.cpp
mol::Molecule parse_pqr(std::string_view text, const std::string& name);    // structure_pqr.cpp
mol::Molecule parse_gro(std::string_view text, const std::string& name);    // structure_gro.cpp
mol::Molecule parse_psf(std::string_view text, const std::string& name);    // structure_psf.cpp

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
