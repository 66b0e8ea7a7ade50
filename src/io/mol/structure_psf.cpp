// CHARMM/NAMD/X-PLOR PSF topology: atoms (segid, resid, resname, name, type, charge, mass) and
// bonds. No coordinates: pair it with a trajectory (DCD). Elements come from the mass, which is
// more reliable than CHARMM atom names and types.
#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include "structure_parsers.hpp"
#include "tessera/core/status.hpp"
#include "tessera/mol/structure/element.hpp"
#include "tessera/mol/structure/molecule_builder.hpp"

namespace tessera::io::detail {
namespace {

int element_from_mass(float m) {
  if (!(m > 0.5f)) return 0;
  int best = 0;
  float best_d = 0.2f;  // u; tolerates force-field rounding and united-atom hydrogens on C/N/O no
  for (int z = 1; z <= 94; ++z) {
    float d = std::fabs(mol::atomic_mass(z) - m);
    if (d < best_d) { best_d = d; best = z; }
  }
  return best;
}

// The count in a "   3341 !NATOM" header line, or -1 when the line is not that header.
long section_count(std::string_view line, std::string_view tag, const std::string& name, int L) {
  auto p = line.find(tag);
  if (p == std::string_view::npos) return -1;
  auto bang = line.find('!');
  return parse_integer(line.substr(0, bang), name, L, 1, "the section count");
}

}  // namespace

mol::Molecule parse_psf(std::string_view text, const std::string& name) {
  LineReader lines(text);
  std::string_view line;
  if (!lines.next(line) || line.rfind("PSF", 0) != 0)
    throw ParseError(SourceLocation{name, 1, 1}, "expected a PSF header line starting with \"PSF\"");
  long natom = -1;
  while (lines.next(line))
    if ((natom = section_count(line, "!NATOM", name, lines.line())) >= 0) break;
  if (natom < 0) throw ParseError(SourceLocation{name, lines.line(), 1}, "expected a !NATOM section, got end of file");
  mol::MoleculeBuilder b;
  // An atom line holds 8 fields: at least 16 bytes with separators and newline.
  b.reserve(reserve_bound(natom, 16, text.size() - lines.offset()));
  std::vector<Token> tok;
  for (long i = 0; i < natom; ++i) {
    if (!lines.next(line))
      throw ParseError(SourceLocation{name, lines.line() + 1, 1}, "expected " + std::to_string(natom) + " atoms, file ends");
    const int L = lines.line();
    split_tokens(line, tok);
    if (tok.size() < 8)
      throw ParseError(SourceLocation{name, L, 1}, "atom line: expected id segid resid resname name type charge mass, got " +
                                                        std::to_string(tok.size()) + " fields");
    mol::AtomRecord a;
    a.serial = int(parse_integer(tok[0].text, name, L, tok[0].column, "atom id"));
    a.segid = std::string(tok[1].text);
    std::string_view rid = tok[2].text;
    if (!rid.empty() && std::isalpha(static_cast<unsigned char>(rid.back()))) { a.insertion_code = rid.back(); rid.remove_suffix(1); }
    a.resid = int(parse_integer(rid, name, L, tok[2].column, "residue number"));
    a.resname = std::string(tok[3].text);
    a.name = std::string(tok[4].text);
    a.charge = float(parse_real(tok[6].text, name, L, tok[6].column, "charge"));
    a.mass = float(parse_real(tok[7].text, name, L, tok[7].column, "mass"));
    if (!std::isfinite(a.charge) || !std::isfinite(a.mass))
      throw ParseError(SourceLocation{name, L, tok[std::isfinite(a.charge) ? 7 : 6].column},
                       "charge and mass must be finite numbers");
    int z = element_from_mass(a.mass);
    a.element = z > 0 ? z : -1;
    b.add_atom(a);
  }
  mol::Molecule m = b.finish();
  m.has_coordinates = false;
  m.has_file_charges = true;
  // Bonds: "   3365 !NBOND: bonds" then 4 pairs per line (1-based atom ids in file order).
  long nbond = -1;
  while (lines.next(line)) {
    if (line.find('!') == std::string_view::npos) continue;
    if ((nbond = section_count(line, "!NBOND", name, lines.line())) >= 0) break;
    // another section before bonds: not expected, stop
    break;
  }
  if (nbond > 0) {
    const int header_line = lines.line();
    m.bonds.reserve(reserve_bound(nbond, 4, text.size() - lines.offset()));  // "1 2 " at least
    long pending = -1;  // first atom of a pair whose second is on the next token
    while (long(m.bonds.size()) < nbond && lines.next(line)) {
      split_tokens(line, tok);
      for (const Token& t : tok) {
        if (long(m.bonds.size()) >= nbond) break;
        const long id = parse_integer(t.text, name, lines.line(), t.column, "a bonded atom id");
        if (id < 1 || id > natom)
          throw ParseError(SourceLocation{name, lines.line(), t.column},
                           "bond " + std::to_string(m.bonds.size() + 1) + ": atom id " + std::to_string(id) +
                               " is not between 1 and " + std::to_string(natom));
        if (pending < 0) { pending = id - 1; continue; }
        const long i = pending, j = id - 1;
        pending = -1;
        if (i == j)
          throw ParseError(SourceLocation{name, lines.line(), t.column},
                           "bond " + std::to_string(m.bonds.size() + 1) + " joins atom " + std::to_string(id) + " to itself");
        m.bonds.push_back({std::uint32_t(std::min(i, j)), std::uint32_t(std::max(i, j))});
      }
    }
    if (long(m.bonds.size()) < nbond)
      throw ParseError(SourceLocation{name, lines.line(), 1}, "expected " + std::to_string(nbond) + " bonds (!NBOND at line " +
                                                                  std::to_string(header_line) + "), file ends after " +
                                                                  std::to_string(m.bonds.size()));
  }
  return m;
}

}  // namespace tessera::io::detail
