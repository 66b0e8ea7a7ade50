// Decks split over INCLUDEd files are written back as the same files: statements stay where they
// stood, edits land in the file that held the card, untouched files are not rewritten, and
// absolute includes are never overwritten by a save to another place.
#include <gtest/gtest.h>

#include <algorithm>

#include "tessera/io/atomic_file.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "test_paths.hpp"

using namespace tessera;
namespace fs = std::filesystem;

namespace {

fs::path include_dir(const std::string& name) {
  const auto d = test::out_dir("fe_include") / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::int32_t node_of(const fe::FeModel& m, std::int64_t id) {
  for (std::size_t n = 0; n < m.node_count(); ++n)
    if (m.node_id(n) == id) return std::int32_t(n);
  return -1;
}

bool contains(const std::vector<fs::path>& v, const fs::path& p) {
  return std::find_if(v.begin(), v.end(), [&](const fs::path& q) { return fs::weakly_canonical(q) == fs::weakly_canonical(p); }) != v.end();
}

// Main deck with a nested include in a subfolder; the innermost file has no final newline.
const char* kMain =
    "SOL 101\nCEND\nBEGIN BULK\n$ nodes live elsewhere\nINCLUDE 'grids.bdf'\n"
    "CQUAD4  1       1       1       2       3       4\nPSHELL  1       1       .5\nENDDATA\n";
const char* kIncludedGrids =
    "GRID    1               0.      0.      0.\nGRID    2               1.      0.      0.\n"
    "INCLUDE 'sub/more.bdf'\n";
const char* kMore = "GRID    3               1.      1.      0.\nGRID    4               0.      1.      0.";

void write_nastran_set(const fs::path& d) {
  io::write_file_atomic(d / "main.bdf", kMain);
  io::write_file_atomic(d / "grids.bdf", kIncludedGrids);
  fs::create_directories(d / "sub");
  io::write_file_atomic(d / "sub" / "more.bdf", kMore);
}

}  // namespace

TEST(DeckIncludes, UnchangedDeckIsWrittenBackAsTheSameFiles) {
  const auto src = include_dir("same_src"), dst = include_dir("same_dst");
  write_nastran_set(src);
  const auto m = io::read_fe_model(src / "main.bdf");
  ASSERT_EQ(m.node_count(), 4u);
  const auto r = io::write_fe_model(m, dst / "main.bdf");
  EXPECT_EQ(io::read_file(dst / "main.bdf"), kMain);
  EXPECT_EQ(io::read_file(dst / "grids.bdf"), kIncludedGrids);
  EXPECT_EQ(io::read_file(dst / "sub" / "more.bdf"), kMore);
  EXPECT_EQ(r.written.size(), 3u);
  EXPECT_TRUE(r.inlined.empty());
  // The string form is still one flat deck without the statements.
  const std::string flat = io::format_fe_model(m, io::FeFormat::nastran);
  EXPECT_EQ(flat.find("INCLUDE"), std::string::npos);
  EXPECT_NE(flat.find("GRID    4"), std::string::npos);
}

TEST(DeckIncludes, AnEditLandsInTheFileThatHeldTheCard) {
  const auto d = include_dir("edit");
  write_nastran_set(d);
  fe::FeModel m = io::read_fe_model(d / "main.bdf");
  const std::int32_t n2 = node_of(m, 2);
  const std::vector<std::int32_t> idx{n2};
  const std::vector<glm::dvec3> pos{{1.0, 0.0, 0.25}};
  m.apply_node_moves(idx, pos);
  m.add_node({2.0, 0.0, 0.0});
  const auto r = io::write_fe_model(m, d / "main.bdf");  // in place
  // The new node goes into the main file (included files are often shared between decks).
  const std::string main = io::read_file(d / "main.bdf");
  const std::string head(kMain, std::string_view(kMain).find("PSHELL"));
  EXPECT_TRUE(main.starts_with(head)) << main;
  EXPECT_NE(main.find("GRID*"), std::string::npos) << main;
  EXPECT_EQ(io::read_file(d / "sub" / "more.bdf"), kMore);
  EXPECT_TRUE(contains(r.unchanged, d / "sub" / "more.bdf"));
  EXPECT_TRUE(contains(r.written, d / "grids.bdf"));
  const std::string grids = io::read_file(d / "grids.bdf");
  EXPECT_EQ(grids.find("GRID    2               1.      0.      0."), std::string::npos);
  EXPECT_EQ(grids.rfind("INCLUDE 'sub/more.bdf'\n"), grids.size() - 23) << grids;  // statement kept where it stood
  EXPECT_TRUE(grids.starts_with("GRID    1               0.      0.      0.\n"));
  EXPECT_EQ(grids.find("GRID*"), grids.rfind("GRID*")) << grids;  // only the moved node regenerated
  const auto back = io::read_fe_model(d / "main.bdf");
  ASSERT_EQ(back.node_count(), 5u);
  EXPECT_EQ(back.node_position(std::size_t(node_of(back, 2))), glm::dvec3(1.0, 0.0, 0.25));
  EXPECT_EQ(back.node_position(std::size_t(node_of(back, 5))), glm::dvec3(2.0, 0.0, 0.0));
  EXPECT_EQ(back.shell_count(), 1u);
}

TEST(DeckIncludes, AbsoluteIncludeIsInlinedRatherThanOverwrittenOnSaveAs) {
  const auto lib = include_dir("abs_lib"), src = include_dir("abs_src"), dst = include_dir("abs_dst");
  const std::string grids = "GRID    1               0.      0.      0.\nGRID    2               1.      0.      0.\nGRID    3               1.      1.      0.\n";
  io::write_file_atomic(lib / "grids.bdf", grids);
  const std::string main = "BEGIN BULK\nINCLUDE '" + fs::absolute(lib / "grids.bdf").string() + "'\nCTRIA3  1       1       1       2       3\nENDDATA\n";
  io::write_file_atomic(src / "main.bdf", main);
  fe::FeModel m = io::read_fe_model(src / "main.bdf");
  // Unchanged: the statement stays and the shared file is left alone.
  auto r = io::write_fe_model(m, dst / "main.bdf");
  EXPECT_EQ(io::read_file(dst / "main.bdf"), main);
  EXPECT_TRUE(r.inlined.empty());
  // Changed: the original library file must survive a save elsewhere.
  const std::vector<std::int32_t> idx{node_of(m, 3)};
  const std::vector<glm::dvec3> pos{{1.0, 1.0, 0.5}};
  m.apply_node_moves(idx, pos);
  r = io::write_fe_model(m, dst / "main.bdf");
  EXPECT_EQ(io::read_file(lib / "grids.bdf"), grids);
  EXPECT_EQ(r.inlined.size(), 1u);
  const std::string written = io::read_file(dst / "main.bdf");
  EXPECT_EQ(written.find("INCLUDE"), std::string::npos);
  const auto back = io::read_fe_model(dst / "main.bdf");
  EXPECT_EQ(back.node_position(std::size_t(node_of(back, 3))), glm::dvec3(1.0, 1.0, 0.5));
}

TEST(DeckIncludes, LsDynaAndAbaqusIncludesRoundTrip) {
  {
    const auto src = include_dir("k_src"), dst = include_dir("k_dst");
    const std::string main = "*KEYWORD\n*INCLUDE\nnodes.k\n*PART\nskin\n         1         1         1\n*ELEMENT_SHELL\n"
                             "       1       1       1       2       3       3\n*END\n";
    const std::string nodes = "*NODE\n       1             0.0             0.0             0.0\n       2             1.0             0.0             0.0\n"
                              "       3             1.0             1.0             0.0\n";
    io::write_file_atomic(src / "main.k", main);
    io::write_file_atomic(src / "nodes.k", nodes);
    fe::FeModel m = io::read_fe_model(src / "main.k");
    ASSERT_EQ(m.node_count(), 3u);
    io::write_fe_model(m, dst / "main.k");
    EXPECT_EQ(io::read_file(dst / "main.k"), main);
    EXPECT_EQ(io::read_file(dst / "nodes.k"), nodes);
    const std::vector<std::int32_t> idx{node_of(m, 1)};
    const std::vector<glm::dvec3> pos{{0.0, 0.0, -0.5}};
    m.apply_node_moves(idx, pos);
    io::write_fe_model(m, dst / "main.k");
    EXPECT_EQ(io::read_file(dst / "main.k"), main);
    EXPECT_NE(io::read_file(dst / "nodes.k"), nodes);
    EXPECT_EQ(io::read_fe_model(dst / "main.k").node_position(0), glm::dvec3(0.0, 0.0, -0.5));
  }
  {
    // Abaqus puts data lines of the parent's *NODE block in the included file.
    const auto src = include_dir("inp_src"), dst = include_dir("inp_dst");
    const std::string main = "*HEADING\nplate\n*NODE\n*INCLUDE, INPUT=nodes.inp\n*ELEMENT, TYPE=S4R, ELSET=PLATE\n1, 1, 2, 3, 4\n";
    const std::string nodes = "1, 0., 0., 0.\n2, 1., 0., 0.\n3, 1., 1., 0.\n4, 0., 1., 0.\n";
    io::write_file_atomic(src / "plate.inp", main);
    io::write_file_atomic(src / "nodes.inp", nodes);
    const auto m = io::read_fe_model(src / "plate.inp");
    ASSERT_EQ(m.node_count(), 4u);
    ASSERT_EQ(m.shell_count(), 1u);
    io::write_fe_model(m, dst / "plate.inp");
    EXPECT_EQ(io::read_file(dst / "plate.inp"), main);
    EXPECT_EQ(io::read_file(dst / "nodes.inp"), nodes);
  }
}
