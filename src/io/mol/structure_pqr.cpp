// PQR (PDB2PQR / APBS / MDAnalysis flavour): whitespace-separated
//   ATOM serial name resname [chain] resid x y z charge radius
#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include "structure_parsers.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/input_file.hpp"
#include "tessera/mol/structure/molecule_builder.hpp"

namespace tessera::io::detail {

mol::Molecule parse_pqr(std::string_view text, const std::string& name, NonfiniteAtoms& nonfinite) {
  mol::MoleculeBuilder b;
  LineReader lines(text);
  std::string_view line;
  std::vector<Token> tok;
  while (lines.next(line)) {
    const bool atom = line.rfind("ATOM", 0) == 0, het = line.rfind("HETATM", 0) == 0;
    if (!atom && !het) {
      if (line.rfind("END", 0) == 0 && b.atom_count() > 0) break;
      continue;
    }
    split_tokens(line, tok);
    const int n = int(tok.size());
    if (n != 10 && n != 11)
      throw ParseError(SourceLocation{name, lines.line(), 1},
                       "expected 10 or 11 fields (ATOM serial name resname [chain] resid x y z charge radius), got " +
                           std::to_string(n));
    const int o = n == 11 ? 1 : 0;  // chain column present
    const int L = lines.line();
    mol::AtomRecord a;
    a.hetatm = het;
    a.serial = int(parse_integer(tok[1].text, name, L, tok[1].column, "serial"));
    a.name = std::string(tok[2].text);
    a.resname = std::string(tok[3].text);
    if (o) a.chain = std::string(tok[4].text);
    // A resid may carry an insertion code ("52A").
    std::string_view rid = tok[4 + o].text;
    if (!rid.empty() && std::isalpha(static_cast<unsigned char>(rid.back()))) {
      a.insertion_code = rid.back();
      rid.remove_suffix(1);
    }
    a.resid = int(parse_integer(rid, name, L, tok[4 + o].column, "residue number"));
    a.position.x = float(parse_real(tok[5 + o].text, name, L, tok[5 + o].column, "x"));
    a.position.y = float(parse_real(tok[6 + o].text, name, L, tok[6 + o].column, "y"));
    a.position.z = float(parse_real(tok[7 + o].text, name, L, tok[7 + o].column, "z"));
    a.charge = float(parse_real(tok[8 + o].text, name, L, tok[8 + o].column, "charge"));
    a.radius = float(parse_real(tok[9 + o].text, name, L, tok[9 + o].column, "radius"));
    if (!(a.radius >= 0.0f) || !std::isfinite(a.radius))
      throw ParseError(SourceLocation{name, L, tok[9 + o].column},
                       "radius must be a finite number >= 0, got " + shorten_for_message(tok[9 + o].text));
    if (!std::isfinite(a.charge))
      throw ParseError(SourceLocation{name, L, tok[8 + o].column},
                       "charge must be a finite number, got " + shorten_for_message(tok[8 + o].text));
    if (!nonfinite.keep(a.position, SourceLocation{name, L, tok[5 + o].column},
                        "atom " + std::to_string(a.serial) + " " + shorten_for_message(a.name) + " " +
                            shorten_for_message(a.resname) + " " + std::to_string(a.resid)))
      continue;
    b.add_atom(a);
  }
  if (b.atom_count() == 0)
    throw ParseError(SourceLocation{name, 0, 0}, nonfinite.dropped_count ? "every atom has a non-finite coordinate"
                                                                       : "no ATOM/HETATM records found");
  mol::Molecule m = b.finish();
  m.has_file_charges = true;
  m.has_file_radii = true;
  return m;
}

}  // namespace tessera::io::detail
