// PDB and mmCIF through gemmi. gemmi ignores CONECT, so those records are scanned here.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <new>
#include <stdexcept>
#include <cstdlib>
#include <map>
#include <tuple>
#include <unordered_map>
#include <string>

#include <gemmi/cif.hpp>
#include <gemmi/mmcif.hpp>
#include <gemmi/pdb.hpp>

#include "structure_parsers.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/input_file.hpp"
#include "tessera/mol/structure/molecule_builder.hpp"

namespace tessera::io::detail {
namespace {

// gemmi reports "Problem in line N: ..." (PDB) or "file:N:..." (CIF); recover N for ParseError.
[[noreturn]] void rethrow_gemmi(const std::exception& e, const std::string& name) {
  if (dynamic_cast<const std::bad_alloc*>(&e) || dynamic_cast<const std::length_error*>(&e))
    throw ParseError(SourceLocation{name, 0, 0}, "not enough memory to read it (or a record announces more data than the file holds)");
  if (dynamic_cast<const std::out_of_range*>(&e))  // a container index inside gemmi: no text of ours
    throw ParseError(SourceLocation{name, 0, 0}, "a record refers to data the file does not hold");
  std::string msg = shorten_for_message(e.what(), 200);
  int line = 0;
  auto pos = msg.find("line ");
  if (pos != std::string::npos) line = std::atoi(msg.c_str() + pos + 5);
  else if ((pos = msg.find(name + ":")) == 0) line = std::atoi(msg.c_str() + name.size() + 1);
  throw ParseError(SourceLocation{name, line, 0}, msg);
}

// Calls f(line, line_no) for every line of `text` (numbered from 1; a '\r' before the '\n' stays
// in the line, where the column checks below have always seen it) until f returns false.
template <class F>
void for_each_line(std::string_view text, F&& f) {
  std::size_t start = 0;
  int line_no = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    if (!f(text.substr(start, end - start), ++line_no)) return;
    start = end + 1;
  }
}

int read_int_field(std::string_view line, std::size_t col, std::size_t width, bool& ok) {
  ok = false;
  if (line.size() <= col) return 0;
  std::string_view f = line.substr(col, width);
  while (!f.empty() && f.front() == ' ') f.remove_prefix(1);
  while (!f.empty() && (f.back() == ' ' || f.back() == '\r' || f.back() == '\n')) f.remove_suffix(1);
  int v = 0;
  if (f.empty()) return 0;
  auto r = std::from_chars(f.data(), f.data() + f.size(), v);
  ok = r.ec == std::errc() && r.ptr == f.data() + f.size();
  return v;
}

// CONECT serial pairs, mapped through the serial -> index table of the first model.
void read_conect(std::string_view text, const std::string& name, mol::Molecule& mol) {
  std::unordered_map<int, std::uint32_t> index_of;
  index_of.reserve(mol.atom_count());
  for (std::uint32_t i = 0; i < mol.atom_count(); ++i) index_of.emplace(mol.serial[i], i);
  for_each_line(text, [&](std::string_view line, int line_no) {
    if (line.size() < 11 || line.substr(0, 6) != "CONECT") return true;
    bool ok = false;
    const int from = read_int_field(line, 6, 5, ok);
    if (!ok) throw ParseError(SourceLocation{name, line_no, 7}, "CONECT: expected an atom serial number in columns 7-11");
    auto a = index_of.find(from);
    for (std::size_t col = 11; col + 1 < line.size() && col < 31; col += 5) {
      const int to = read_int_field(line, col, 5, ok);
      if (!ok) continue;  // blank field
      auto b = index_of.find(to);
      if (a == index_of.end() || b == index_of.end() || a->second == b->second) continue;  // other model / altloc
      mol.bonds.push_back({std::min(a->second, b->second), std::max(a->second, b->second)});
    }
    return true;
  });
  // CONECT lists each bond from both ends.
  auto& b = mol.bonds;
  std::sort(b.begin(), b.end(), [](const mol::Bond& x, const mol::Bond& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  b.erase(std::unique(b.begin(), b.end(), [](const mol::Bond& x, const mol::Bond& y) { return x.a == y.a && x.b == y.b; }), b.end());
}

// Line (and column of the coordinates) of the ATOM/HETATM record with this serial, for errors
// about an atom that gemmi has already parsed; {0, 0} when it cannot be found.
std::pair<int, int> atom_line(std::string_view text, int serial, bool cif) {
  const std::string want = std::to_string(serial);
  std::pair<int, int> found{0, 0};
  for_each_line(text, [&](std::string_view line, int line_no) {
    if (line.rfind("ATOM", 0) != 0 && line.rfind("HETATM", 0) != 0) return true;
    if (!cif) {
      bool ok = false;
      if (read_int_field(line, 6, 5, ok) == serial && ok) found = {line_no, 31};
      return found.first == 0;
    }
    std::size_t a = line.find_first_of(" \t");
    if (a == std::string_view::npos) return true;
    a = line.find_first_not_of(" \t", a);
    if (a == std::string_view::npos) return true;
    std::size_t b = line.find_first_of(" \t", a);
    if (line.substr(a, b == std::string_view::npos ? std::string_view::npos : b - a) == want) found = {line_no, 1};
    return found.first == 0;
  });
  return found;
}

mol::Molecule convert(const gemmi::Structure& st, const std::string& name, const std::vector<int>& file_serials,
                      std::string_view text, bool cif, NonfiniteAtoms& nonfinite) {
  mol::Molecule out;
  if (st.models.empty()) throw ParseError(SourceLocation{name, 0, 0}, "no ATOM/HETATM records found");
  const gemmi::Model& model = st.models.front();
  std::size_t total = 0;
  for (const auto& ch : model.chains)
    for (const auto& r : ch.residues) total += r.atoms.size();
  if (total == 0) throw ParseError(SourceLocation{name, 0, 0}, "no ATOM/HETATM records found");
  std::vector<mol::AtomRecord> recs;
  recs.reserve(total);
  for (const auto& ch : model.chains) {
    for (const auto& r : ch.residues) {
      char first_alt = '\0';
      for (const auto& a : r.atoms) {
        if (a.altloc != '\0') {
          if (first_alt == '\0') first_alt = a.altloc;
          if (a.altloc != first_alt) continue;  // first alternate location only
        }
        mol::AtomRecord rec;
        rec.position = glm::vec3(float(a.pos.x), float(a.pos.y), float(a.pos.z));
        if (!std::isfinite(rec.position.x) || !std::isfinite(rec.position.y) || !std::isfinite(rec.position.z)) {
          const auto [line, column] = atom_line(text, a.serial, cif);
          if (!nonfinite.keep(rec.position, SourceLocation{name, line, column},
                              "atom " + std::to_string(a.serial) + " " + shorten_for_message(a.name) + " " +
                                  shorten_for_message(r.name) + " " + shorten_for_message(ch.name) + " " +
                                  std::to_string(r.seqid.num.has_value() ? int(r.seqid.num) : 0)))
            continue;
        }
        rec.name = a.name;
        rec.resname = r.name;
        rec.chain = ch.name;
        rec.segid = r.segment;
        rec.resid = r.seqid.num.has_value() ? int(r.seqid.num) : 0;
        rec.insertion_code = r.seqid.icode == '\0' ? ' ' : r.seqid.icode;
        rec.serial = a.serial;
        rec.element = a.element.atomic_number();
        rec.b_factor = a.b_iso;
        rec.occupancy = a.occ;
        if (!std::isfinite(rec.b_factor) || !std::isfinite(rec.occupancy)) {
          // They colour and weight atoms: a NaN would poison every range it enters.
          auto [line, column] = atom_line(text, a.serial, cif);
          const bool occ = !std::isfinite(rec.occupancy);
          if (!cif && line > 0) column = occ ? 55 : 61;
          const std::string atom = "atom " + std::to_string(a.serial) + " " + shorten_for_message(a.name);
          if (!nonfinite.keep_value(occ ? rec.occupancy : rec.b_factor, occ ? "occupancy" : "B-factor",
                                    SourceLocation{name, line, column}, atom))
            continue;
        }
        rec.charge = float(a.charge);
        rec.hetatm = r.het_flag == 'H';
        recs.push_back(std::move(rec));
      }
    }
  }
  // gemmi gathers atoms of a residue id that reappears later in the same chain (MD files whose
  // resids wrap) into the first residue; put them back in file order, by serial.
  if (!file_serials.empty()) {
    std::unordered_map<int, std::size_t> line_of;
    line_of.reserve(file_serials.size());
    bool unique = true;
    for (std::size_t k = 0; k < file_serials.size() && unique; ++k) unique = line_of.emplace(file_serials[k], k).second;
    bool known = unique;
    for (std::size_t i = 0; i < recs.size() && known; ++i) known = line_of.count(recs[i].serial) > 0;
    if (known)
      std::stable_sort(recs.begin(), recs.end(), [&](const mol::AtomRecord& x, const mol::AtomRecord& y) {
        return line_of[x.serial] < line_of[y.serial];
      });
  }
  if (recs.empty()) throw ParseError(SourceLocation{name, 0, 0}, "every atom has a non-finite coordinate");
  mol::MoleculeBuilder b;
  b.reserve(recs.size());
  for (const auto& r : recs) b.add_atom(r);
  out = b.finish();
  // Residue lookup for HELIX/SHEET ranges: (chain, seq num, icode) -> first residue with that id.
  std::map<std::tuple<std::string, int, char>, std::uint32_t> res_index;
  for (std::uint32_t i = 0; i < out.residues.size(); ++i) {
    const auto& r = out.residues[i];
    res_index.emplace(std::make_tuple(out.chains[r.chain].name, r.resid, r.insertion_code), i);
  }
  out.title = st.name;
  out.model_count = int(st.models.size());
  if (st.cell.is_crystal()) {
    out.has_cell = true;
    out.cell_lengths = glm::vec3(float(st.cell.a), float(st.cell.b), float(st.cell.c));
    out.cell_angles_deg = glm::vec3(float(st.cell.alpha), float(st.cell.beta), float(st.cell.gamma));
  }
  // Secondary structure records.
  auto lookup = [&](const gemmi::AtomAddress& a, std::uint32_t& idx) {
    if (!a.res_id.seqid.num.has_value()) return false;
    char ic = a.res_id.seqid.icode == '\0' ? ' ' : a.res_id.seqid.icode;
    auto it = res_index.find({a.chain_name, int(a.res_id.seqid.num), ic});
    if (it == res_index.end()) return false;
    idx = it->second;
    return true;
  };
  auto mark = [&](const gemmi::AtomAddress& s, const gemmi::AtomAddress& e, mol::SecondaryStructure ss) {
    std::uint32_t i0, i1;
    if (!lookup(s, i0) || !lookup(e, i1) || i1 < i0) return;
    if (out.residues[i0].chain != out.residues[i1].chain) return;
    for (std::uint32_t i = i0; i <= i1; ++i) out.residues[i].ss = ss;
  };
  for (const auto& h : st.helices) mark(h.start, h.end, mol::SecondaryStructure::helix);
  for (const auto& sh : st.sheets)
    for (const auto& s : sh.strands) mark(s.start, s.end, mol::SecondaryStructure::strand);
  if (!st.helices.empty() || !st.sheets.empty()) out.ss_source = mol::SecondarySource::file;
  return out;
}

}  // namespace

mol::Molecule parse_pdb(std::string_view text, const std::string& name, NonfiniteAtoms& nonfinite) {
  gemmi::Structure st;
  try {
    st = gemmi::read_pdb_from_memory(text.data(), text.size(), name);
  } catch (const std::exception& e) {
    rethrow_gemmi(e, name);
  }
  // Serials of the first model in file order (empty when one is unreadable, e.g. hybrid-36).
  std::vector<int> serials;
  {
    bool ok = true;
    for_each_line(text, [&](std::string_view line, int) {
      if (line.rfind("ENDMDL", 0) == 0 || (line.rfind("END", 0) == 0 && line.size() <= 6 && !serials.empty())) return false;
      if (line.rfind("ATOM  ", 0) == 0 || line.rfind("HETATM", 0) == 0) serials.push_back(read_int_field(line, 6, 5, ok));
      return ok;
    });
    if (!ok) serials.clear();
  }
  mol::Molecule m = convert(st, name, serials, text, false, nonfinite);
  read_conect(text, name, m);
  return m;
}

mol::Molecule parse_mmcif(std::string_view text, const std::string& name, NonfiniteAtoms& nonfinite) {
  gemmi::Structure st;
  try {
    gemmi::cif::Document doc = gemmi::cif::read_memory(text.data(), text.size(), name.c_str());
    if (doc.blocks.empty()) throw ParseError(SourceLocation{name, 1, 1}, "no data block (\"data_...\"), expected an mmCIF file");
    st = gemmi::make_structure(doc);
  } catch (const ParseError&) {
    throw;
  } catch (const std::exception& e) {
    rethrow_gemmi(e, name);
  }
  return convert(st, name, {}, text, true, nonfinite);
}

}  // namespace tessera::io::detail
