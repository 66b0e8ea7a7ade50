// GROMACS .gro: title, atom count, fixed-column atom lines (nm), box line. Coordinates are
// converted to Å. The coordinate field width follows the file's precision (distance between the
// decimal points), as GROMACS allows.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "structure_parsers.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/input_file.hpp"
#include "tessera/mol/structure/molecule_builder.hpp"

namespace tessera::io::detail {
namespace {

std::string trimmed(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return std::string(s);
}

}  // namespace

mol::Molecule parse_gro(std::string_view text, const std::string& name, NonfiniteAtoms& nonfinite) {
  LineReader lines(text);
  std::string_view line;
  if (!lines.next(line)) throw ParseError(SourceLocation{name, 1, 1}, "empty file, expected a title line");
  std::string title = trimmed(line);
  if (!lines.next(line)) throw ParseError(SourceLocation{name, 2, 1}, "expected the atom count, got end of file");
  const long n = parse_integer(line, name, 2, 1, "the atom count");
  if (n <= 0 || n > 100'000'000)
    throw ParseError(SourceLocation{name, 2, 1}, "atom count out of range: " + shorten_for_message(line));
  mol::MoleculeBuilder b;
  // An atom line has at least 20 + 3 * 4 columns and its newline.
  b.reserve(reserve_bound(n, 33, text.size() - std::size_t(line.data() + line.size() - text.data())));
  int width = 8;
  for (long i = 0; i < n; ++i) {
    if (!lines.next(line))
      throw ParseError(SourceLocation{name, lines.line() + 1, 1},
                       "expected " + std::to_string(n) + " atom lines, file ends after " + std::to_string(i));
    const int L = lines.line();
    if (i == 0) {
      auto p1 = line.find('.', 20);
      auto p2 = p1 == std::string_view::npos ? p1 : line.find('.', p1 + 1);
      if (p2 != std::string_view::npos && p2 - p1 >= 4 && p2 - p1 <= 20) width = int(p2 - p1);
    }
    if (line.size() < std::size_t(20 + 3 * width))
      throw ParseError(SourceLocation{name, L, int(line.size()) + 1},
                       "atom line too short: expected " + std::to_string(20 + 3 * width) + " columns, got " +
                           std::to_string(line.size()));
    mol::AtomRecord a;
    a.resid = int(parse_integer(line.substr(0, 5), name, L, 1, "residue number"));
    a.resname = trimmed(line.substr(5, 5));
    a.name = trimmed(line.substr(10, 5));
    // Atom numbers wrap at 100000; keep the running count as serial.
    a.serial = int(i + 1);
    a.position.x = float(10.0 * parse_real(line.substr(20, width), name, L, 21, "x"));
    a.position.y = float(10.0 * parse_real(line.substr(20 + width, width), name, L, 21 + width, "y"));
    a.position.z = float(10.0 * parse_real(line.substr(20 + 2 * width, width), name, L, 21 + 2 * width, "z"));
    if (!nonfinite.keep(a.position, SourceLocation{name, L, 21},
                        "atom " + std::to_string(i + 1) + " " + a.name + " " + a.resname + " " + std::to_string(a.resid)))
      continue;
    b.add_atom(a);
  }
  mol::Molecule m;
  std::vector<Token> tok;
  std::vector<double> box;
  if (lines.next(line)) {
    split_tokens(line, tok);
    for (const Token& t : tok) {
      box.push_back(parse_real(t.text, name, lines.line(), t.column, "a box vector"));
      if (!std::isfinite(box.back()) || std::fabs(box.back()) > 1e30)
        throw ParseError(SourceLocation{name, lines.line(), t.column}, "box vector is not a finite number: " +
                                                                          shorten_for_message(t.text));
      if (box.size() > 9) break;
    }
    if (box.size() != 3 && box.size() != 9)
      throw ParseError(SourceLocation{name, lines.line(), 1}, "box line: expected 3 or 9 numbers, got " + std::to_string(box.size()));
  }
  if (b.atom_count() == 0) throw ParseError(SourceLocation{name, 2, 1}, "every atom has a non-finite coordinate");
  m = b.finish();
  m.title = title;
  if (box.size() >= 3) {
    // v1 = (v1x,v1y,v1z) ... stored as v1(x) v2(y) v3(z) v1(y) v1(z) v2(x) v2(z) v3(x) v3(y), nm.
    glm::dvec3 v1(box[0], 0, 0), v2(0, box[1], 0), v3(0, 0, box[2]);
    if (box.size() == 9) { v1 = {box[0], box[3], box[4]}; v2 = {box[5], box[1], box[6]}; v3 = {box[7], box[8], box[2]}; }
    auto len = [](glm::dvec3 v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); };
    auto ang = [&](glm::dvec3 u, glm::dvec3 v) {
      double d = len(u) * len(v);
      return d > 0 ? std::acos(std::clamp((u.x * v.x + u.y * v.y + u.z * v.z) / d, -1.0, 1.0)) * 180.0 / M_PI : 90.0;
    };
    m.has_cell = len(v1) > 0 && len(v2) > 0 && len(v3) > 0;
    m.cell_lengths = glm::vec3(float(10 * len(v1)), float(10 * len(v2)), float(10 * len(v3)));
    m.cell_angles_deg = glm::vec3(float(ang(v2, v3)), float(ang(v1, v3)), float(ang(v1, v2)));
  }
  return m;
}

}  // namespace tessera::io::detail
