// Malformed decks give a ParseError naming file:line:col and what was expected; never a crash.
#include <gtest/gtest.h>

#include <filesystem>

#include "tessera/io/atomic_file.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "test_paths.hpp"

using namespace tessera;

namespace {
std::string error_of(const std::string& text, io::FeFormat f, const char* name) {
  try {
    io::parse_fe_model(text, f, name);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(Malformed, NastranMessagesAreLocated) {
  EXPECT_EQ(error_of("BEGIN BULK\nGRID    88              1.2.3   0.      0.\n", io::FeFormat::nastran, "deck.bdf"),
            "deck.bdf:2:25: GRID 88: expected a real number for X1, got \"1.2.3\"");
  EXPECT_EQ(error_of("GRID    1               0.      0.      0.\nCQUAD4  7       1       1       2       3       x\n",
                     io::FeFormat::nastran, "d.bdf"),
            "d.bdf:2:49: CQUAD4 7: expected an integer for G4, got \"x\"");
  EXPECT_EQ(error_of("GRID    1               0.      0.      0.\nCTRIA3  5       1       1       2       3\n", io::FeFormat::nastran, "d.bdf"),
            "d.bdf:2:1: CTRIA3 5: node 2 (G2) is not defined by any GRID");
  EXPECT_EQ(error_of("GRID    1       9       0.      0.      0.\n", io::FeFormat::nastran, "d.bdf"),
            "d.bdf:1:1: GRID 1: coordinate system CP 9 is not defined");
  EXPECT_EQ(error_of("GRID    1               0.      0.      0.\nGRID    1               0.      0.      0.\n", io::FeFormat::nastran, "d.bdf"),
            "d.bdf:2:1: GRID 1: duplicate node id, first defined at d.bdf:1:1 (--renumber-duplicates gives it a new id)");
  EXPECT_EQ(error_of("CORD2R  1       2       0.      0.      0.      0.      0.      1.\n+       1.      0.      0.\n"
                     "CORD2R  2       1       0.      0.      0.      0.      0.      1.\n+       1.      0.      0.\n",
                     io::FeFormat::nastran, "d.bdf").substr(0, 9),
            "d.bdf:1:1");
  EXPECT_NE(error_of("CORD2R  1               0.      0.      0.      0.      0.      0.\n", io::FeFormat::nastran, "d.bdf").find("non-collinear"),
            std::string::npos);
}

TEST(Malformed, LongShorthandExponentChainIsRejectedNotOverrun) {
  // Found by fuzz_abaqus: every sign inserts an 'e', so a 40-char field grew past the buffer.
  std::string field;
  while (field.size() < 40) field += "1-";
  EXPECT_NE(error_of("GRID,1,," + field + ",0.,0.\n", io::FeFormat::nastran, "d.bdf").find("expected a real number for X1"), std::string::npos);
  EXPECT_NE(error_of("*NODE\n1," + field + ",0,0\n", io::FeFormat::abaqus, "a.inp").find("expected a real coordinate"), std::string::npos);
}

TEST(Malformed, FuzzFindingsStayFixed) {
  // Leading double sign: the shorthand-exponent rule looked one char before the buffer.
  EXPECT_NE(error_of("GRID,1,,++1,0.,0.\n", io::FeFormat::nastran, "d.bdf").find("expected a real number for X1"), std::string::npos);
  // A *ELEMENT_SHELL_THICKNESS element cut short by a keyword is still written back exactly once.
  const std::string deck = "*NODE\n1,0,0,0\n2,1,0,0\n3,1,1,0\n*ELEMENT_SHELL_THICKNESS\n1,1,1,2,3,3\n$ c\n*END\n";
  const auto m = io::parse_fe_model(deck, io::FeFormat::lsdyna, "t.k");
  EXPECT_EQ(m.shell_count(), 1u);
  EXPECT_TRUE(io::format_fe_model(m, io::FeFormat::lsdyna) == deck);
}

TEST(Malformed, LsDynaAndAbaqusMessagesAreLocated) {
  EXPECT_EQ(error_of("*KEYWORD\n*NODE\n       1             abc             0.0             0.0\n", io::FeFormat::lsdyna, "m.k"),
            "m.k:3:9: *NODE 1: expected a real number for X, got \"abc\"");
  EXPECT_EQ(error_of("*NODE\n1,0,0,0\n*ELEMENT_SHELL\n1,1,1,2,3,3\n", io::FeFormat::lsdyna, "m.k"),
            "m.k:4:1: *ELEMENT_SHELL 1: node 2 (N2) is not defined by *NODE");
  EXPECT_EQ(error_of("*NODE\n1, 0., 0., 0.\n*ELEMENT, TYPE=S4R, ELSET=A\n1, 1, 1\n", io::FeFormat::abaqus, "a.inp"),
            "a.inp:4:1: *ELEMENT 1: expected 4 node numbers, got 2");
  EXPECT_EQ(error_of("*NODE\nfoo, 0., 0., 0.\n", io::FeFormat::abaqus, "a.inp"), "a.inp:2:1: *NODE: expected a positive node number, got \"foo\"");
}

TEST(Malformed, IncludedFileLinesAreReportedInThatFile) {
  const auto dir = test::out_dir("fe_io_malformed");
  io::write_file_atomic(dir / "part.bdf", "$ comment\nGRID    2               0.      zz      0.\n");
  io::write_file_atomic(dir / "top.bdf", "BEGIN BULK\nGRID    1               0.      0.      0.\nINCLUDE 'part.bdf'\nENDDATA\n");
  try {
    io::read_fe_model(dir / "top.bdf");
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.where().file, "part.bdf");
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.where().column, 33);
  }
  EXPECT_THROW(io::read_fe_model(dir / "missing.bdf"), Error);
  EXPECT_THROW(io::parse_fe_model("hello\n", io::FeFormat::unknown, "x.txt"), ParseError);
}

// Each kept fuzz input has a known outcome, written down from reading the file: a model with the
// node and shell counts of its cards, or an error at a given line and column saying what was
// expected. What parses is written back and parsed again with the same counts (the fuzz target's
// own check, tests/fuzz/fuzz_fe.cpp).
TEST(Malformed, FuzzCorpusReplaysToKnownOutcomes) {
  struct Expected {
    const char* file;  // tests/fuzz/corpus/<format>/<file>
    std::size_t nodes, shells;  // when it parses
    const char* error;  // else: the message from "name:" on
  };
  const Expected expected[] = {
      {"abaqus/crash_parse_real_overflow.inp", 0, 0, ":1:1: expected a keyword, got \"*HEA?ING\""},  // a damaged keyword is an error, not an unknown one
      {"abaqus/tri.inp", 3, 1, nullptr},  // 3 *NODE lines, one S3 continued over two lines
      {"lsdyna/beer_head.k", 0, 0, ":4:1: *ELEMENT_SHELL 1: node 1 (N1) is not defined by *NODE"},  // no *NODE at all
      {"lsdyna/crash_thickness_cut_by_keyword.k", 0, 0, ":18:1: expected a keyword, got \""},  // NUL bytes in a keyword: damage, not an unknown keyword
      {"lsdyna/mixed.k", 3, 1, nullptr},  // node 1 fixed-width, 2 and 3 free; one *ELEMENT_SHELL_THICKNESS
      {"nastran/a101x_part.bdf", 0, 0, ":2:1: GRID 10006: coordinate system CP 1 is not defined"},
      {"nastran/crash_parse_real_sign.bdf", 0, 0, ":14:9: CORD2R 3: expected a real number for A3"},
      {"nastran/free_large.bdf", 0, 0, ":3:9: GRID 0  1.0  2.0: expected an integer for ID"},  // GRID* fields are 16 wide
      {"nastran/isat_cord_grid.bdf", 0, 0, ":41:1: coordinate system 10: expected three non-collinear points"},  // cut inside its last CORD2R
  };
  const auto dir = test::source_dir("tests/fuzz/corpus");
  std::size_t files = 0;
  // The hand-kept deck inputs of the deck formats' folders; the "fuzz-*" files kept from fuzz runs
  // and the other readers' corpora are replayed by CorpusReplay (corpus_replay_test.cpp) and their own tests.
  for (const char* sub : {"abaqus", "lsdyna", "nastran"})
    for (const auto& e : std::filesystem::directory_iterator(dir / sub))
      if (!e.path().filename().string().starts_with("fuzz-")) ++files;
  EXPECT_EQ(files, std::size(expected)) << "a deck corpus file without an expected outcome here";
  for (const Expected& x : expected) {
    SCOPED_TRACE(x.file);
    const std::filesystem::path path = dir / x.file;
    const std::string fmt = path.parent_path().filename().string();
    const io::FeFormat f = fmt == "nastran" ? io::FeFormat::nastran : fmt == "lsdyna" ? io::FeFormat::lsdyna : io::FeFormat::abaqus;
    const std::string name = path.filename().string();
    std::string text;
    ASSERT_NO_THROW(text = io::read_file(path));
    if (x.error) {
      const std::string msg = error_of(text, f, name.c_str());
      EXPECT_EQ(msg.rfind(name + x.error, 0), 0u) << msg;
      continue;
    }
    const fe::FeModel m = io::parse_fe_model(text, f, name);
    EXPECT_EQ(m.node_count(), x.nodes);
    EXPECT_EQ(m.shell_count(), x.shells);
    const fe::FeModel again = io::parse_fe_model(io::format_fe_model(m, f), f, "again");
    EXPECT_EQ(again.node_count(), m.node_count());
    EXPECT_EQ(again.shell_count(), m.shell_count());
  }
}

TEST(Malformed, EmptyDeckAndDeckWithoutEnddata) {
  // issue 9: an empty deck (or one without any FE data) is the error "no FE data found".
  for (const char* text : {"", "\n\n", "$ only a comment\n"}) {
    const std::string msg = error_of(text, io::FeFormat::nastran, "empty.bdf");
    EXPECT_EQ(msg.rfind("empty.bdf: no FE data found (", 0), 0u) << msg;
  }
  // A deck cut before ENDDATA keeps every complete card, plus a warning naming the last card.
  const auto r = io::parse_fe_text("BEGIN BULK\nGRID    1               0.      0.      0.\nGRID    2               1.      0.      0.\n"
                                   "GRID    3               1.      1.      0.\nCTRIA3  1       1       1       2       3\n",
                                   io::FeFormat::nastran, "cut.bdf");
  EXPECT_EQ(r.model.node_count(), 3u);
  EXPECT_EQ(r.model.shell_count(), 1u);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0], "cut.bdf:5:1: no ENDDATA after the last card, CTRIA3 1 (the deck may be cut short)");
}
