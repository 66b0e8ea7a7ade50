// Damaged structures and selections as users meet them (docs/reliability.md): non-finite
// coordinates, header counts larger than the file, FIFOs, C-style operators, keywords inside value
// lists, columns in characters, huge tokens.
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include "file_text.hpp"

#include "tessera/core/status.hpp"
#include "tessera/io/mol/structure.hpp"
#include "tessera/mol/selection/selection.hpp"
#include "test_paths.hpp"

using namespace tessera;

namespace {

using tessera::test::slurp;

std::filesystem::path write_file(const std::string& name, const std::string& bytes) {
  auto p = test::case_dir("mol_struct_hardening") / name;
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(bytes.data(), std::streamsize(bytes.size()));
  return p;
}

// Replaces `len` characters at column `col` (1-based) of the `nth` line (1-based) starting with
// `prefix` (col 0: the third number of the line, for whitespace-separated formats); returns that
// line's number.
int edit_line(std::string& text, const std::string& prefix, int nth, std::size_t col, std::size_t len,
              const std::string& with) {
  std::size_t start = 0;
  int line = 0, seen = 0;
  while (start < text.size()) {
    ++line;
    std::size_t end = text.find('\n', start);
    if (text.compare(start, prefix.size(), prefix) == 0 && ++seen == nth) {
      if (col == 0) {  // z of a PQR line: the token before the last two
        std::size_t z_end = text.rfind(' ', text.rfind(' ', end - 1) - 1);
        while (text[z_end - 1] == ' ') --z_end;
        std::size_t z_start = text.rfind(' ', z_end - 1) + 1;
        text.replace(z_start, z_end - z_start, with);
        return line;
      }
      text.replace(start + col - 1, len, with);
      return line;
    }
    start = end + 1;
  }
  return 0;
}

struct Case {
  const char* name;
  const char* source;
  const char* prefix;
  std::size_t col, len;
  const char* value;
};

// A copy of c.source with c.value written over the 10th `prefix` line at c.col; line 0 when there
// is no such line.
struct Damaged {
  std::filesystem::path path;
  int line = 0;
  std::size_t intact_atom_count = 0;
};

Damaged damage(const Case& c) {
  std::string text = slurp(test::shared_data(c.source));
  Damaged d;
  d.intact_atom_count = io::read_structure(test::shared_data(c.source), {false, false}).atom_count();
  d.line = edit_line(text, c.prefix, 10, c.col, c.len, c.value);
  d.path = write_file(c.name, text);
  return d;
}

// One coordinate of the 10th atom made "nan" (or a number too large for a float) in each format.
TEST(StructureHardening, NonFiniteCoordinateIsAnErrorNamingTheAtomAndLine_OrDroppedAndCounted) {
  for (const Case c : {Case{"nan.pdb", "mol/pdb/1crn.pdb", "ATOM", 31, 8, "     nan"},
                       Case{"inf.pdb", "mol/pdb/1crn.pdb", "ATOM", 39, 8, "    -inf"},
                       Case{"nan.cif", "mol/pdb/1CRN.cif", "ATOM", 36, 6, "nan   "},
                       Case{"big.pqr", "mol/traj/adk_oplsaa.pqr", "ATOM", 0, 0, "1e300"},
                       Case{"nan.gro", "mol/traj/md.gro", "  3", 21, 8, "     nan"}}) {
    SCOPED_TRACE(c.name);
    const Damaged d = damage(c);
    ASSERT_GT(d.line, 0);
    const auto& p = d.path;
    const int line = d.line;
    try {
      io::read_structure(p, {false, false});
      FAIL() << "a non-finite coordinate must not be read";
    } catch (const ParseError& e) {
      EXPECT_EQ(e.where().line, line) << e.what();
      EXPECT_NE(std::string(e.what()).find(std::string(c.name) + ":" + std::to_string(line)), std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("atom"), std::string::npos) << e.what();
    }
    io::StructureReadParams drop{false, false, true};
    const auto r = io::read_structure_checked(p, drop);
    EXPECT_EQ(r.dropped_nonfinite_count, 1u);
    EXPECT_EQ(r.molecule.atom_count(), d.intact_atom_count - 1);
    EXPECT_NE(r.first_dropped.find(std::to_string(line)), std::string::npos) << r.first_dropped;
    for (const auto& x : r.molecule.positions) EXPECT_TRUE(std::isfinite(x.x + x.y + x.z));
  }
}

// B-factors and occupancies colour and weight atoms; a NaN in one would poison every range.
TEST(StructureHardening, NonFiniteBFactorOrOccupancyIsAnErrorAtItsColumn_OrTheAtomIsDropped) {
  for (const Case c : {Case{"nan_b.pdb", "mol/pdb/1crn.pdb", "ATOM", 61, 6, "   nan"},
                       Case{"inf_occ.pdb", "mol/pdb/1crn.pdb", "ATOM", 55, 6, "   inf"}}) {
    SCOPED_TRACE(c.name);
    const Damaged d = damage(c);
    ASSERT_GT(d.line, 0);
    const auto& p = d.path;
    const int line = d.line;
    try {
      io::read_structure(p, {false, false});
      FAIL() << "a non-finite B-factor or occupancy must not be read";
    } catch (const ParseError& e) {
      EXPECT_EQ(e.where().line, line) << e.what();
      EXPECT_EQ(e.where().column, int(c.col)) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.col == 61 ? "B-factor" : "occupancy"), std::string::npos) << e.what();
    }
    const auto r = io::read_structure_checked(p, io::StructureReadParams{false, false, true});
    EXPECT_EQ(r.dropped_nonfinite_count, 1u);
    EXPECT_EQ(r.molecule.atom_count(), d.intact_atom_count - 1);
    for (std::size_t i = 0; i < r.molecule.atom_count(); ++i)
      EXPECT_TRUE(std::isfinite(r.molecule.b_factor[i] + r.molecule.occupancy[i]));
  }
}

TEST(StructureHardening, HeaderCountsBeyondTheFileAreLocatedErrorsNotAllocations) {
  // The count sizes no buffer beyond what the bytes after it can hold; the reader then fails
  // where the records run out, at that line (was std::bad_alloc for the PSF).
  struct Bad { const char* name; std::string text; int line; const char* what; };
  for (const Bad& b : {Bad{"natom.psf", "PSF\n\n2147483647 !NATOM\n 1 A 1 ALA N NH1 -0.3 14.0 0\n", 5, "expected 2147483647 atoms"},
                       Bad{"nbond.psf",
                           "PSF\n\n       2 !NATOM\n 1 A 1 ALA N NH1 -0.3 14.0 0\n 2 A 1 ALA CA C 0.1 12.0 0\n\n"
                           " 2000000000 !NBOND\n1 2\n",
                           8, "expected 2000000000 bonds"},
                       Bad{"count.gro", "title\n99999999\n    1SOL     OW    1   1.000   2.000   3.000\n", 4,
                           "expected 99999999 atom lines"}}) {
    SCOPED_TRACE(b.name);
    const auto fmt = io::structure_format_from_path(b.name);
    try {
      io::read_structure_text(b.text, fmt, b.name);
      FAIL() << "a count the file cannot hold must be refused";
    } catch (const ParseError& e) {
      EXPECT_EQ(e.where().line, b.line) << e.what();
      EXPECT_NE(std::string(e.what()).find(b.what), std::string::npos) << e.what();
    }
  }
  // A bond to an atom that does not exist names its line.
  try {
    io::read_structure_text("PSF\n\n 2 !NATOM\n 1 A 1 ALA N NH1 -0.3 14.0 0\n 2 A 1 ALA CA C 0.1 12.0 0\n\n 1 !NBOND\n 1 7\n",
                            io::StructureFormat::psf, "ref.psf");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.where().line, 8) << e.what();
  }
}

TEST(StructureHardening, FifoAndDirectoryAreRefusedBeforeOpening) {
  const auto dir = test::case_dir("mol_struct_hardening");
  const auto fifo = dir / "pipe.pdb";
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const auto& [p, word] : {std::pair{fifo, "FIFO"}, std::pair{dir, "directory"}}) {
    const auto target = p == dir ? dir / "folder.pdb" : p;
    if (p == dir) std::filesystem::create_directories(target);
    try {
      io::read_structure(target);
      FAIL() << target;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  }
}

TEST(StructureHardening, LongBadFieldIsShortenedInTheMessage) {
  const std::string huge(1 << 20, 'x');
  try {
    io::read_structure_text("ATOM 1 N MET 1 1.0 2.0 " + huge + " -0.3 1.5\n", io::StructureFormat::pqr, "a.pqr");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_LT(std::string(e.what()).size(), 300u) << std::string(e.what()).substr(0, 300);
  }
}

// --- selections ---------------------------------------------------------------------------------

const mol::Molecule& crambin() {
  static const mol::Molecule m = io::read_structure(test::shared_data("mol/pdb/1crn.pdb"), {false, false});
  return m;
}
std::size_t count(const std::string& s) { return mol::Selection(s).evaluate(crambin()).size(); }

std::pair<int, std::string> parse_error(const std::string& s) {
  try {
    mol::Selection sel(s);
  } catch (const ParseError& e) {
    return {e.where().column, e.what()};
  }
  return {-1, ""};
}

TEST(SelectionHardening, CStyleOperatorsReadAsAndOrNot) {
  const auto& m = crambin();
  std::size_t ca5 = 0, not_bb = 0, ca_or_cb = 0;  // counted here from the atom table
  for (std::size_t i = 0; i < m.atom_count(); ++i) {
    ca5 += m.name[i] == "CA" && m.resid(i) == 5;
    ca_or_cb += m.name[i] == "CA" || m.name[i] == "CB";
    not_bb += !(m.name[i] == "N" || m.name[i] == "CA" || m.name[i] == "C" || m.name[i] == "O");
  }
  ASSERT_EQ(ca5, 1u);
  EXPECT_EQ(count("name CA && resid 5"), ca5);  // was 46: "&&", "resid" and "5" taken as names
  EXPECT_EQ(count("name CA and resid 5"), ca5);
  EXPECT_EQ(count("name CA||name CB"), ca_or_cb);
  EXPECT_EQ(count("!backbone"), not_bb);
  EXPECT_EQ(count("! backbone && !(name CB)"), count("not backbone and not name CB"));
  EXPECT_EQ(count("resid != 5"), m.atom_count() - count("resid 5"));  // "!=" is still a comparison
  EXPECT_EQ(parse_error("name CA & resid 5").first, 9);
}

TEST(SelectionHardening, KeywordInsideAValueListIsAnErrorAtItsColumn) {
  auto [col, msg] = parse_error("name CA resid 5");
  EXPECT_EQ(col, 9) << msg;
  EXPECT_NE(msg.find("resid"), std::string::npos);
  EXPECT_EQ(parse_error("resid 5 6 name CA").first, 11);
  EXPECT_EQ(count("name CA 'resid'"), 46u);  // quoted, a keyword is a value
}

TEST(SelectionHardening, ColumnsCountCharactersAndPointAtTheBadToken) {
  EXPECT_EQ(parse_error("resname ÅÅÅ and foo").first, 17);  // 3 two-byte letters: byte 20, character 17
  EXPECT_EQ(parse_error("within -5 of protein").first, 8);
  EXPECT_EQ(parse_error("within nan of protein").first, 8);
  EXPECT_EQ(parse_error("name ÅÅ and (resid 5").first, 21);  // end of selection, in characters
}

TEST(SelectionHardening, HugeTokenIsShortenedInTheMessage) {
  const std::string huge(1 << 20, 'q');
  auto [col, msg] = parse_error("protein and " + huge);
  EXPECT_EQ(col, 13);
  EXPECT_LT(msg.size(), 300u);
  EXPECT_NE(msg.find("1048576 bytes"), std::string::npos) << msg;
}

}  // namespace

#include "run_command.hpp"

namespace {

// Under an address-space limit where the process starts but 1AON does not fit, the error names the
// file, never std::bad_alloc. The window of such limits depends on the machine's libraries, so the
// test looks for it and skips when no limit falls inside.
TEST(StructureHardening, OutOfMemoryNamesTheInputNotTheLibraryException) {
  int in_window = 0;
  for (int mb = 220; mb <= 320; mb += 10) {
    auto r = test::run_command("ulimit -v " + std::to_string(mb * 1000) + "; " + test::tessera_cmd() + " mol info '" +
                               test::shared_data("mol/pdb/1aon.pdb.gz").string() + "'");
    EXPECT_EQ(r.err.find("bad_alloc"), std::string::npos) << mb << " MB: " << r.err;
    if (r.err.find("not enough memory") != std::string::npos) {  // in the CLI guard or in gemmi
      ++in_window;
      EXPECT_NE(r.err.find("1aon.pdb.gz"), std::string::npos) << r.err;
      EXPECT_EQ(r.rc, 1);
    }
  }
  if (in_window == 0) GTEST_SKIP() << "no address-space limit between 220 and 320 MB both starts tessera and starves it";
}

}  // namespace
