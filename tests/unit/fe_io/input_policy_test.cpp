// The input policy on FE decks, meshes and sessions (docs/reliability.md): only regular files, counts
// checked before allocation, bounded INCLUDE expansion and JSON nesting, "no FE data found",
// duplicate ids naming both places, non-finite coordinates naming the node, located warnings.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <new>
#include <stdexcept>

#include "tessera/io/atomic_file.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "tessera/io/input_file.hpp"
#include "tessera/io/session_file.hpp"
#include "test_paths.hpp"

using namespace tessera;
namespace fs = std::filesystem;

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}
std::string parse_error(const std::string& text, io::FeFormat f, const char* name, io::FeReadParams p = {}) {
  return error_of([&] { io::parse_fe_text(text, f, name, p); });
}
fs::path dir(const std::string& sub) {
  auto d = test::out_dir("fe_io_policy") / sub;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
const std::string kGrids = "GRID    1               0.      0.      0.\nGRID    2               1.      0.      0.\nGRID    3               1.      1.      0.\n";

}  // namespace

TEST(InputPolicy, FifoDirectoryAndDeviceAreRefusedWithoutBlocking) {
  const auto d = dir("special");
  ASSERT_EQ(::mkfifo((d / "pipe.bdf").c_str(), 0600), 0);
  fs::create_directories(d / "folder.bdf");
  fs::create_symlink("/dev/zero", d / "zero.json");
  fs::create_symlink("/dev/zero", d / "zero.off");
  EXPECT_NE(error_of([&] { io::read_fe_model(d / "pipe.bdf"); }).find("is a FIFO"), std::string::npos);
  EXPECT_NE(error_of([&] { io::read_fe_model(d / "folder.bdf"); }).find("is a directory"), std::string::npos);
  EXPECT_NE(error_of([&] { io::read_fe_model(d / "zero.off"); }).find("is a device"), std::string::npos);
  EXPECT_NE(error_of([&] { io::read_session_file(d / "zero.json"); }).find("is a device"), std::string::npos);
  fs::create_symlink(d / "pipe.bdf", d / "link.dat");  // no extension: the content sniffer must not open it either
  EXPECT_NE(error_of([&] { io::read_fe_model(d / "link.dat"); }).find("is a FIFO"), std::string::npos);
}

TEST(InputPolicy, NoFeDataFoundIsAnError) {
  EXPECT_EQ(parse_error("", io::FeFormat::nastran, "e.bdf"), "e.bdf: no FE data found (the file is empty)");
  EXPECT_EQ(parse_error(std::string(4096, '\0'), io::FeFormat::nastran, "z.bdf"), "z.bdf: no FE data found (the file holds only NUL bytes)");
  std::string cr = kGrids;
  for (char& c : cr) if (c == '\n') c = '\r';
  EXPECT_EQ(parse_error(cr, io::FeFormat::nastran, "cr.bdf"),
            "cr.bdf: no FE data found (the file uses CR-only line endings (classic Mac OS); convert them to LF)");
  std::string rnd(5000, '\0');
  std::uint32_t x = 12345;
  for (char& c : rnd) { x = x * 1664525u + 1013904223u; c = char(x >> 24); }
  EXPECT_EQ(parse_error(rnd, io::FeFormat::nastran, "r.bdf"), "r.bdf: no FE data found (the file is binary data, not text)");
  EXPECT_NE(parse_error("$ only a comment\nMAT1    1       2.1E5\n", io::FeFormat::nastran, "m.bdf").find("no FE data found"), std::string::npos);
  EXPECT_NE(parse_error("*KEYWORD\n*END\n", io::FeFormat::lsdyna, "m.k").find("no FE data found"), std::string::npos);
  EXPECT_NE(parse_error("OFF\n0 0 0\n", io::FeFormat::off, "m.off").find("no FE data found"), std::string::npos);
}

TEST(InputPolicy, DuplicateIdsNameBothPlaces) {
  EXPECT_EQ(parse_error(kGrids + "CTRIA3  7       1       1       2       3\nCTRIA3  7       1       1       3       2\n", io::FeFormat::nastran, "d.bdf"),
            "d.bdf:5:1: CTRIA3 7: duplicate element id, first defined at d.bdf:4:1 (--renumber-duplicates gives it a new id)");
  EXPECT_EQ(parse_error(kGrids + "CTRIA3  7       1       1       2       3\nCBAR    7       1       1       2\n", io::FeFormat::nastran, "d.bdf"),
            "d.bdf:5:1: CBAR 7: duplicate element id, first defined at d.bdf:4:1 (--renumber-duplicates gives it a new id)");
  EXPECT_EQ(parse_error("*NODE\n1,0,0,0\n2,1,0,0\n3,1,1,0\n*ELEMENT_SHELL\n5,1,1,2,3,3\n5,1,3,2,1,1\n", io::FeFormat::lsdyna, "m.k"),
            "m.k:7:1: *ELEMENT_SHELL 5: duplicate element id, first defined at m.k:6:1 (--renumber-duplicates gives it a new id)");
  EXPECT_EQ(parse_error("*NODE\n1,0,0,0\n2,1,0,0\n1,1,1,0\n", io::FeFormat::abaqus, "a.inp"),
            "a.inp:4:1: *NODE 1: duplicate node number, first defined at a.inp:2:1 (--renumber-duplicates gives it a new id)");
}

TEST(InputPolicy, RenumberDuplicatesGivesFreshIdsAndSaysSo) {
  const std::string deck = kGrids + "GRID    2               5.      5.      5.\nCTRIA3  7       1       1       2       3\nCTRIA3  7       1       1       3       2\n";
  const auto r = io::parse_fe_text(deck, io::FeFormat::nastran, "d.bdf", {.renumber_duplicates = true});
  ASSERT_EQ(r.model.node_count(), 4u);
  ASSERT_EQ(r.model.shell_count(), 2u);
  EXPECT_EQ(r.model.node_id(3), 4);   // max id 3 + 1
  EXPECT_EQ(r.model.shell_id(1), 8);  // max element id 7 + 1
  EXPECT_EQ(r.model.shell_corners(0)[1], 1) << "elements keep using the first definition";
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("1 node(s) with a repeated id renumbered, 1 shell(s) with a repeated id renumbered"), std::string::npos);
  // Written and read again: the ids are unique now.
  EXPECT_NO_THROW(io::parse_fe_model(io::format_fe_model(r.model, io::FeFormat::nastran), io::FeFormat::nastran, "again.bdf"));
}

TEST(InputPolicy, NonFiniteCoordinatesNameTheNodeOrAreDropped) {
  const std::string deck = kGrids + "GRID,4,,nan,0.,0.\nCTRIA3  7       1       1       2       3\nCTRIA3  8       1       1       2       4\n";
  EXPECT_EQ(parse_error(deck, io::FeFormat::nastran, "n.bdf"),
            "n.bdf:4:9: GRID 4: X1 is not a finite number, got \"nan\" (--drop-nonfinite drops such nodes)");
  EXPECT_NE(parse_error("*NODE\n1,0,0,0\n2,1e999,0,0\n", io::FeFormat::abaqus, "a.inp").find("*NODE 2: X is not a finite number"), std::string::npos);
  EXPECT_NE(parse_error("*NODE\n1,0,0,inf\n", io::FeFormat::lsdyna, "m.k").find("*NODE 1: Z is not a finite number"), std::string::npos);
  EXPECT_EQ(parse_error("OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", io::FeFormat::off, "m.off"),
            "m.off:4:3: vertex 2: y is not a finite number, got \"nan\" (--drop-nonfinite drops such vertices)");
  const auto r = io::parse_fe_text(deck, io::FeFormat::nastran, "n.bdf", {.drop_nonfinite = true});
  EXPECT_EQ(r.model.node_count(), 3u);
  EXPECT_EQ(r.model.shell_count(), 1u);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("1 node(s) with non-finite coordinates dropped, 1 shell(s) using them dropped"), std::string::npos);
}

TEST(InputPolicy, DeckCutBeforeEnddataWarnsNamingTheLastCard) {
  const std::string deck = "SOL 101\nCEND\nBEGIN BULK\n" + kGrids + "CTRIA3  7       1       1       2       3\n";
  auto r = io::parse_fe_text(deck, io::FeFormat::nastran, "cut.bdf");
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0], "cut.bdf:7:1: no ENDDATA after the last card, CTRIA3 7 (the deck may be cut short)");
  EXPECT_TRUE(io::parse_fe_text(deck + "ENDDATA\n", io::FeFormat::nastran, "ok.bdf").warnings.empty());
  EXPECT_TRUE(io::parse_fe_text(kGrids, io::FeFormat::nastran, "bulk_only.bdf").warnings.empty()) << "an include file has no ENDDATA";
  r = io::parse_fe_text("*KEYWORD\n*NODE\n1,0,0,0\n", io::FeFormat::lsdyna, "cut.k");
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0], "cut.k:2:1: no *END after the last keyword, *NODE (the deck may be cut short)");
}

TEST(InputPolicy, OffCountsAreCheckedAgainstTheFile) {
  EXPECT_EQ(parse_error("OFF\n100000 100000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", io::FeFormat::off, "b.off"),
            "b.off:2:1: header says 100000 vertices and 100000 faces, which need at least 1400000 bytes; the rest of the file has 26");
  EXPECT_EQ(parse_error("OFF\n-1 1 0\n", io::FeFormat::off, "n.off"), "n.off:2:1: expected a vertex count between 0 and 2147483647, got \"-1\"");
  EXPECT_NE(parse_error("OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 2 1\n", io::FeFormat::off, "w.off").find("vertex 4: expected 3 numbers, got 4"), std::string::npos);
  EXPECT_NE(parse_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 2 1\n", io::FeFormat::off, "x.off").find("more data after the 1 faces"), std::string::npos);
  EXPECT_NE(parse_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", io::FeFormat::off, "i.off").find("i.off:6:7: face 1: expected a vertex index between 0 and 2"), std::string::npos);
}

TEST(InputPolicy, CrOnlyAndCrlfMeshesReadLikeLf) {
  const std::string lf = "OFF\n# c\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n";
  for (const char* end : {"\r", "\r\n"}) {
    std::string t;
    for (char c : lf) t += c == '\n' ? std::string(end) : std::string(1, c);
    const auto m = io::parse_fe_model(t, io::FeFormat::off, "m.off");
    EXPECT_EQ(m.node_count(), 4u);
    EXPECT_EQ(m.shell_count(), 2u);
  }
}

TEST(InputPolicy, ObjPlyStlCheckTheirCounts) {
  EXPECT_NE(parse_error("v 0 0 0\nv 1 0 0\nf 1 2 3\n", io::FeFormat::obj, "m.obj").find("m.obj:3:7: face: vertex 3 is not defined (the file has 2 vertices)"), std::string::npos);
  EXPECT_NE(parse_error("v 0 0 0\nf 1 2 -5\n", io::FeFormat::obj, "m.obj").find("goes before the first vertex"), std::string::npos);
  EXPECT_NE(parse_error("ply\nformat ascii 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n",
                        io::FeFormat::ply, "m.ply").find("header announces elements that need at least"), std::string::npos);
  EXPECT_NE(parse_error("ply\nformat binary_little_endian 1.0\nelement vertex -1\nend_header\n", io::FeFormat::ply, "m.ply").find("expected a count between 0"), std::string::npos);
  std::string stl(84, '\0');
  stl[80] = char(0xff); stl[81] = char(0xff); stl[82] = char(0xff); stl[83] = char(0x7f);
  EXPECT_EQ(parse_error(stl, io::FeFormat::stl, "m.stl"), "m.stl: byte 80: binary STL header says 2147483647 triangles, which need 107374182434 bytes; the file has 84");
  EXPECT_NE(parse_error("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n", io::FeFormat::stl, "a.stl").find("a.stl:6:1: expected \"vertex\", the file ends"), std::string::npos);
}

TEST(InputPolicy, IncludeExpansionIsBounded) {
  // Eight files, each including the next ten times: 10^7 expansions if nothing stopped it.
  const auto d = dir("fanout");
  for (int i = 0; i < 8; ++i) {
    std::string t;
    if (i < 7) for (int k = 0; k < 10; ++k) t += "INCLUDE 'f" + std::to_string(i + 1) + ".bdf'\n";
    else t = "GRID    1               0.      0.      0.\n";
    io::write_file_atomic(d / ("f" + std::to_string(i) + ".bdf"), t);
  }
  io::write_file_atomic(d / "main.bdf", "BEGIN BULK\nINCLUDE 'f0.bdf'\nENDDATA\n");
  EXPECT_NE(error_of([&] { io::read_fe_model(d / "main.bdf"); }).find("more than 10000 INCLUDE statements expanded"), std::string::npos);
  io::write_file_atomic(d / "a.bdf", "INCLUDE 'b.bdf'\n");
  io::write_file_atomic(d / "b.bdf", "GRID    1               0.      0.      0.\nINCLUDE 'a.bdf'\n");
  EXPECT_EQ(error_of([&] { io::read_fe_model(d / "a.bdf"); }), "b.bdf:2:1: INCLUDE cycle: \"a.bdf\" is already being read");
  ASSERT_EQ(::mkfifo((d / "p.bdf").c_str(), 0600), 0);
  io::write_file_atomic(d / "c.bdf", "GRID    1               0.      0.      0.\nINCLUDE 'p.bdf'\n");
  EXPECT_NE(error_of([&] { io::read_fe_model(d / "c.bdf"); }).find("c.bdf:2:1: included file " + (d / "p.bdf").string() + ": is a FIFO"), std::string::npos);
}

TEST(InputPolicy, LongLinesAndEchoesAreBounded) {
  const std::string big(io::max_line_bytes + 10, '1');
  EXPECT_NE(parse_error(kGrids + "GRID,4,," + big + "\n", io::FeFormat::nastran, "l.bdf").find("l.bdf:4:1: line of"), std::string::npos);
  const std::string e = parse_error(kGrids + "GRID,4,," + std::string(5000, 'x') + ",0.,0.\n", io::FeFormat::nastran, "e.bdf");
  EXPECT_LT(e.size(), 200u) << e;
  EXPECT_NE(e.find("... (5000 bytes)"), std::string::npos) << e;
}

TEST(InputPolicy, SessionNestingSizeAndValuesAreChecked) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_EQ(error_of([&] { io::parse_session_text(deep, "deep.json"); }), "deep.json:1:257: JSON nested deeper than 256 levels");
  auto session = [](const std::string& extra) { return R"({"format": "tessera-session", "version": 1)" + extra + "}"; };
  EXPECT_EQ(error_of([&] { io::parse_session_text(session(R"(, "viewport": {"width": 2147483647, "height": 10})"), "s.json"); }),
            "s.json: viewport.width: expected an integer in [1, 16384], got 2147483647");
  EXPECT_EQ(error_of([&] { io::parse_session_text(session(R"(, "camera": {"fov_y_deg": 0})"), "s.json"); }),
            "s.json: camera.fov_y_deg: expected a number in [1, 179], got 0");
  EXPECT_EQ(error_of([&] { io::parse_session_text(session(R"(, "camera": {"distance": 1e308})"), "s.json"); }),
            "s.json: camera.distance: expected a number in (0, 1e+12], got 1e+308");
  EXPECT_EQ(error_of([&] { io::parse_session_text(session(R"(, "mol": {"documents": [{"path": "a.pdb", "representations": [{"radius_scale": 1e308}]}]})"), "s.json"); }),
            "s.json: mol.documents[0].representations[0].radius_scale: expected a number in (0, 100], got 1e+308");
  EXPECT_EQ(error_of([&] { io::parse_session_text(session(R"(, "viewport": {"width": "wide"})"), "s.json"); }),
            "s.json: viewport.width: expected an integer in [1, 16384], got \"wide\"");
  EXPECT_NE(error_of([&] { io::parse_session_text(session(R"(, "mol": {"documents": [{"path": "a.pdb", "representations": [{"selection": "resid 5 and ("}]}]})"), "s.json"); })
                .find("s.json: mol.documents[0].representations[0].selection: bad selection"),
            std::string::npos);
  EXPECT_NO_THROW(io::parse_session_text(session(R"(, "viewport": {"width": 640, "height": 480}, "camera": {"fov_y_deg": 30, "distance": 12})"), "s.json"));
}

TEST(InputPolicy, LibraryExceptionsBecomeSentences) {
  EXPECT_EQ(io::user_message(std::bad_alloc(), "d.bdf"), "d.bdf: out of memory (a size or count in the input is larger than this machine can hold)");
  EXPECT_EQ(io::user_message(std::length_error("cannot create std::vector larger than max_size()"), "d.bdf"), "d.bdf: a size or count in the input is too large to hold");
  EXPECT_EQ(io::user_message(std::out_of_range("vector::_M_range_check: __n"), "d.bdf"), "d.bdf: an index or value in the input is out of range");
  EXPECT_EQ(io::user_message(Error(StatusCode::io_error, "x: no such file"), "d.bdf"), "x: no such file");
}
