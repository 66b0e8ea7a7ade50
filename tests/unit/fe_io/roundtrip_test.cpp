// Read -> write -> read gives the same model; untouched cards come back byte for byte; edits
// touch only their own cards; new entities get ids above the maximum; cross-format conversion.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "tessera/fe/topology/topology.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "test_paths.hpp"

using namespace tessera;

namespace {
const char* kDecks[] = {"pynastran__wingbox_stitched_together-000.bdf", "pynastran__ISat_Dploy_Sm.dat",
                        "pynastran__W1000BOstat.dat", "pynastran__a101x.dat", "pydyna__beer_can_mesh.k"};

void expect_same_model(const fe::FeModel& a, const fe::FeModel& b, double tol) {
  ASSERT_EQ(a.node_count(), b.node_count());
  ASSERT_EQ(a.shell_count(), b.shell_count());
  ASSERT_EQ(a.part_count(), b.part_count());
  for (std::size_t n = 0; n < a.node_count(); ++n) {
    ASSERT_EQ(a.node_id(n), b.node_id(n));
    const double scale = std::max(1.0, glm::length(a.node_position(n)));
    ASSERT_LE(glm::length(a.node_position(n) - b.node_position(n)), tol * scale) << "node " << a.node_id(n);
  }
  for (std::size_t s = 0; s < a.shell_count(); ++s) {  // by id: writers may group shells by part
    const auto t = b.find_shell(a.shell_id(s));
    ASSERT_GE(t, 0) << "shell " << a.shell_id(s);
    ASSERT_EQ(a.part(a.shell_part(s)).id, b.part(b.shell_part(t)).id);
    ASSERT_EQ(a.part(a.shell_part(s)).name, b.part(b.shell_part(t)).name);
    ASSERT_EQ(a.shell_corner_count(s), b.shell_corner_count(t));
    for (int k = 0; k < a.shell_corner_count(s); ++k)
      ASSERT_EQ(a.node_id(a.shell_corners(s)[k]), b.node_id(b.shell_corners(t)[k]));
  }
}

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}
}  // namespace

class DeckRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(DeckRoundTrip, UnchangedModelIsWrittenByteForByte) {
  const auto path = test::shared_data(std::string("fe/") + GetParam());
  const fe::FeModel m = io::read_fe_model(path);
  const auto out = test::out_dir("fe_io") / (std::string("same_") + GetParam());
  io::write_fe_model(m, out);
  EXPECT_TRUE(io::read_file(out) == io::read_file(path));
  expect_same_model(m, io::read_fe_model(out), 0.0);
}

TEST_P(DeckRoundTrip, MovedNodesRewriteOnlyTheirCards) {
  const auto path = test::shared_data(std::string("fe/") + GetParam());
  fe::FeModel m = io::read_fe_model(path);
  std::vector<std::int32_t> idx;
  std::vector<glm::dvec3> pos;
  for (std::size_t n = 0; n < m.node_count(); n += 97) {
    idx.push_back(std::int32_t(n));
    pos.push_back(m.node_position(n) + glm::dvec3(0.125, -0.25, 1.0 / 3.0));
  }
  const fe::FeModel::NodeState before = m.node_state(idx);  // what the app's undo entry keeps
  const auto old = m.apply_node_moves(idx, pos);
  ASSERT_EQ(old, before.positions);
  const std::string original = io::read_file(path);
  const auto out = test::out_dir("fe_io") / (std::string("moved_") + GetParam());
  io::write_fe_model(m, out);
  const fe::FeModel back = io::read_fe_model(out);
  expect_same_model(m, back, 1e-9);
  // Only lines of moved nodes differ.
  const auto a = lines(original), b = lines(io::read_file(out));
  std::size_t differing = 0;
  if (a.size() == b.size())
    for (std::size_t i = 0; i < a.size(); ++i) differing += a[i] != b[i];
  const bool nastran = std::string(GetParam()).find("pynastran") == 0;
  if (!nastran) {  // LS-DYNA: one line per node
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(differing, idx.size());
  } else {
    // Nastran: each moved GRID becomes a two-line large-field card; every other line is unchanged.
    std::size_t common = 0;
    std::multiset<std::string> bs(b.begin(), b.end());
    for (const auto& l : a) if (auto it = bs.find(l); it != bs.end()) { ++common; bs.erase(it); }
    EXPECT_GE(common + idx.size() * 2 + 2, a.size());
  }
  // Undo restores the original bytes: the moved cards are written as they were read.
  m.restore_node_state(before);
  const std::string undone = io::format_fe_model(m, nastran ? io::FeFormat::nastran : io::FeFormat::lsdyna);
  EXPECT_EQ(undone.size(), original.size());
  EXPECT_TRUE(undone == original) << "first difference at byte "
                                  << std::mismatch(undone.begin(), undone.end(), original.begin(), original.end()).first - undone.begin();
}

TEST_P(DeckRoundTrip, NewEntitiesGetFreshIdsAndSurvive) {
  const auto path = test::shared_data(std::string("fe/") + GetParam());
  fe::FeModel m = io::read_fe_model(path);
  const auto max_node = m.max_node_id(), max_elem = m.max_element_id();
  const auto s0 = m.shell_corners(0);
  const glm::dvec3 c = (m.node_position(s0[0]) + m.node_position(s0[1]) + m.node_position(s0[2])) / 3.0;
  const auto n = m.add_node(c + glm::dvec3(0, 0, 0.5));
  EXPECT_EQ(m.node_id(n), max_node + 1);
  fe::Part part;
  part.name = "patch";
  part.thickness = 1.5;
  const auto p = m.add_part(part);
  const auto s = m.add_shell({{s0[0], s0[1], n, -1}, p});
  EXPECT_EQ(m.shell_id(s), max_elem + 1);
  const auto out = test::out_dir("fe_io") / (std::string("added_") + GetParam());
  io::write_fe_model(m, out);
  const fe::FeModel back = io::read_fe_model(out);
  expect_same_model(m, back, 1e-9);
  EXPECT_EQ(back.part(back.shell_part(back.find_shell(max_elem + 1))).id, m.part(p).id);
  // The original text is still all there, in order, as a subsequence of whole lines.
  const auto a = lines(io::read_file(path)), b = lines(io::read_file(out));
  std::size_t j = 0;
  for (const auto& l : b) if (j < a.size() && l == a[j]) ++j;
  EXPECT_EQ(j, a.size());
}

TEST_P(DeckRoundTrip, ReplacePartAndRemoveShells) {
  fe::FeModel m = io::read_fe_model(test::shared_data(std::string("fe/") + GetParam()));
  const auto before = m.shell_count();
  const auto shells = m.part_shells(0);
  std::vector<fe::NewShell> repl;
  for (std::size_t i = 0; i + 1 < shells.size(); i += 2) {  // keep half of the part
    auto c = m.shell_corners(shells[i]);
    repl.push_back({c, 0});
  }
  m.replace_part_shells(0, repl);
  EXPECT_EQ(m.shell_count(), before - shells.size() + repl.size());
  const auto out = test::out_dir("fe_io") / (std::string("replaced_") + GetParam());
  io::write_fe_model(m, out);
  expect_same_model(m, io::read_fe_model(out), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(SharedData, DeckRoundTrip, ::testing::ValuesIn(kDecks), [](const auto& info) {
  std::string n;
  for (char c : std::string(info.param).substr(0, std::string(info.param).find('.'))) n.push_back(std::isalnum(static_cast<unsigned char>(c)) ? c : '_');
  return n;
});

TEST(CrossFormat, EveryWriterReadsBack) {
  const fe::FeModel m = io::read_fe_model(test::shared_data("fe/pynastran__W1000BOstat.dat"));
  const auto topo = fe::analyze_topology(m);
  for (const char* ext : {".bdf", ".k", ".inp"}) {
    const auto out = test::out_dir("fe_io") / (std::string("w1000") + ext);
    io::write_fe_model(m, out);
    const fe::FeModel b = io::read_fe_model(out);
    SCOPED_TRACE(ext);
    if (std::string(ext) == ".bdf") {
      expect_same_model(m, b, 0.0);
    } else {
      expect_same_model(m, b, 1e-8);
      const auto t = fe::analyze_topology(b);
      EXPECT_EQ(t.components, topo.components);
      EXPECT_EQ(t.nonmanifold_edges, topo.nonmanifold_edges);
    }
    // And back to Nastran again.
    const auto again = test::out_dir("fe_io") / (std::string("w1000_again") + ext + ".bdf");
    io::write_fe_model(b, again);
    expect_same_model(m, io::read_fe_model(again), 1e-8);
  }
}

TEST(CrossFormat, MeshFormatsKeepGeometry) {
  const fe::FeModel m = io::read_fe_model(test::shared_data("fe/cgal__mech-holes-shark.off"));
  for (const char* ext : {".obj", ".off", ".ply", ".stl", ".bdf", ".k", ".inp"}) {
    SCOPED_TRACE(ext);
    const auto out = test::out_dir("fe_io") / (std::string("shark") + ext);
    io::write_fe_model(m, out);
    const fe::FeModel b = io::read_fe_model(out);
    EXPECT_EQ(b.shell_count(), m.shell_count());
    const auto t = fe::analyze_topology(b);
    EXPECT_EQ(t.boundary_loops, 4);
    EXPECT_EQ(t.components, 1);
    const double tol = std::string(ext) == ".stl" ? 1e-5 : 1e-8;  // STL stores floats
    EXPECT_NEAR(b.bounds().lo.x, m.bounds().lo.x, tol * std::max(1.0, std::abs(m.bounds().lo.x)));
    EXPECT_NEAR(b.bounds().hi.z, m.bounds().hi.z, tol * std::max(1.0, std::abs(m.bounds().hi.z)));
  }
}

TEST(CrossFormat, CliConvert) {
  const auto out = test::out_dir("fe_io") / "beer.inp";
  std::filesystem::remove(out);
  const std::string cmd = test::exe().string() + " fe convert " + test::shared_data("fe/pydyna__beer_can_mesh.k").string() + " " + out.string() + " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const auto b = io::read_fe_model(out);
  EXPECT_EQ(b.shell_count(), 3320u);
  EXPECT_EQ(fe::analyze_topology(b).boundary_loops, 3);
  const std::string bad = test::exe().string() + " fe convert " + test::shared_data("fe/pydyna__beer_can_mesh.k").string() + " out.unknownext 2> /dev/null";
  EXPECT_NE(std::system(bad.c_str()), 0);
}
