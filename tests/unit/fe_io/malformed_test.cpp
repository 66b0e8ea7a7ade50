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

TEST(Malformed, FuzzCorpusReplays) {
  // Each kept fuzz input must parse or fail with a tessera::Error, never crash or hang.
  const auto dir = test::source_dir("tests/fuzz/corpus");
  int files = 0;
  for (const auto& sub : std::filesystem::directory_iterator(dir)) {
    if (!sub.is_directory()) continue;
    const std::string fmt = sub.path().filename().string();
    const io::FeFormat f = fmt == "nastran" ? io::FeFormat::nastran : fmt == "lsdyna" ? io::FeFormat::lsdyna : io::FeFormat::abaqus;
    for (const auto& e : std::filesystem::directory_iterator(sub.path())) {
      ++files;
      try {
        const auto m = io::parse_fe_model(io::read_file(e.path()), f, e.path().filename());
        (void)io::format_fe_model(m, f);
      } catch (const Error&) {
      }
    }
  }
  EXPECT_GE(files, 6);
}
