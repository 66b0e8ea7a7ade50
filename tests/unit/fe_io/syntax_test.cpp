// Card syntax variants of each deck format, built in memory, checked against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "tessera/fe/topology/topology.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "test_paths.hpp"

using namespace tessera;

namespace {
fe::FeModel nastran(const std::string& text) { return io::parse_fe_model(text, io::FeFormat::nastran, "t.bdf"); }
glm::dvec3 pos(const fe::FeModel& m, std::int64_t id) { return m.node_position(m.find_node(id)); }
}  // namespace

TEST(NastranSyntax, SmallLargeFreeFieldsAndShorthandExponents) {
  const auto m = nastran(
      "BEGIN BULK\n"
      "GRID    1               1.5-3   -2.+4   7.\n"              // small field, shorthand exponents
      "GRID*                  2                             1.0             2.0\n"
      "*                    3.0\n"                                // large field + continuation
      "GRID,3,,1.D1,+2.5E+1,-.5\n"                                // free field, D exponent
      "GRID    4               0.      0.      1.      \n"
      "CQUAD4  10      7       1       2       3       4\n"
      "CTRIA3,11,7,1,2,3\n"
      "PSHELL  7       1       .25\n"
      "ENDDATA\n");
  ASSERT_EQ(m.node_count(), 4u);
  EXPECT_DOUBLE_EQ(pos(m, 1).x, 1.5e-3);
  EXPECT_DOUBLE_EQ(pos(m, 1).y, -2e4);
  EXPECT_DOUBLE_EQ(pos(m, 1).z, 7.0);
  EXPECT_EQ(pos(m, 2), glm::dvec3(1, 2, 3));
  EXPECT_EQ(pos(m, 3), glm::dvec3(10, 25, -0.5));
  ASSERT_EQ(m.shell_count(), 2u);
  EXPECT_EQ(m.shell_corner_count(0), 4);
  EXPECT_EQ(m.shell_corner_count(1), 3);
  EXPECT_EQ(m.shell_corners(1)[3], -1);
  ASSERT_EQ(m.part_count(), 1u);
  EXPECT_EQ(m.part(0).id, 7);
  EXPECT_DOUBLE_EQ(m.part(0).thickness, 0.25);
  EXPECT_EQ(m.max_element_id(), 11);
}

TEST(NastranSyntax, ContinuationsBlankPidAndMidsideNodes) {
  std::string grids;
  for (int i = 1; i <= 8; ++i) grids += "GRID    " + std::to_string(i) + std::string(8 - std::to_string(i).size(), ' ') + "        " + std::to_string(i) + ".      0.      0.\n";
  const auto m = nastran(grids +
                         "CQUAD8  20              1       2       3       4       5       6       +C1\n"
                         "$ a comment inside a card\n"
                         "+C1     7       8\n"
                         "CTRIA6  21      3       1       2       3       4       5       6\n");
  ASSERT_EQ(m.shell_count(), 2u);
  EXPECT_EQ(m.part(m.shell_part(0)).id, 20);  // blank PID defaults to EID
  EXPECT_EQ(m.shell_midside(0), (std::array<std::int32_t, 4>{4, 5, 6, 7}));
  EXPECT_EQ(m.shell_midside(1), (std::array<std::int32_t, 4>{3, 4, 5, -1}));
  EXPECT_EQ(m.shell_type(0), "CQUAD8");
  EXPECT_TRUE(io::format_fe_model(m, io::FeFormat::nastran) == m.source()->text);
}

TEST(NastranSyntax, ChainedAndGridDefinedCoordinateSystems) {
  // CORD2R 1: origin (10,0,0), rotated 90 deg about z. CORD2R 2 defined in 1: origin at (0,5,0)_1.
  // CORD1R 3 from grids 100,101,102 (global). CORD2C 4 in 2; CORD2S 5 global.
  const auto m = nastran(
      "CORD2R  1               10.     0.      0.      10.     0.      1.\n"
      "        10.     1.      0.\n"
      "CORD2R  2       1       0.      5.      0.      0.      5.      1.\n"
      "        1.      5.      0.\n"
      "CORD2C  4       2       0.      0.      0.      0.      0.      1.\n"
      "        1.      0.      0.\n"
      "CORD1R  3       100     101     102\n"
      "CORD2S  5               0.      0.      0.      0.      0.      1.\n"
      "        1.      0.      0.\n"
      "GRID    100             0.      0.      0.\n"
      "GRID    101             0.      0.      1.\n"
      "GRID    102             0.      1.      0.\n"
      "GRID    1       2       1.      0.      0.\n"
      "GRID    2       4       2.      90.     3.\n"
      "GRID    3       3       1.      2.      3.\n"
      "GRID    4       5       2.      90.     90.\n");
  // Node 1: (1,0,0) in 2 = (1,5,0) in 1 -> rotate: x_1 = y_global... axes of 1: x=(0,1,0), z=(0,0,1), y=(-1,0,0).
  // p_global = (10,0,0) + 1*(0,1,0) + 5*(-1,0,0) = (5,1,0).
  EXPECT_NEAR(glm::length(pos(m, 1) - glm::dvec3(5, 1, 0)), 0, 1e-12);
  // Node 2: cylindrical r=2, theta=90 in 4 (== system 2 axes) -> (0,2,3) in 2 -> (0,7,3) in 1 -> (3,0,3).
  EXPECT_NEAR(glm::length(pos(m, 2) - glm::dvec3(3, 0, 3)), 0, 1e-12);
  // Node 3: CORD1R from grids: origin 100, z toward 101, x-z plane through 102: x=(0,1,0), y=(-1,0,0).
  EXPECT_NEAR(glm::length(pos(m, 3) - glm::dvec3(-2, 1, 3)), 0, 1e-12);
  // Node 4: spherical r=2, theta=90 (from z), phi=90 -> (0,2,0).
  EXPECT_NEAR(glm::length(pos(m, 4) - glm::dvec3(0, 2, 0)), 0, 1e-12);
  // Writing a moved local node converts back to its CP system.
  fe::FeModel e = m;
  const std::int32_t n = e.find_node(2);
  const glm::dvec3 target(3, 0, 4);
  const std::int32_t idx[] = {n};
  const glm::dvec3 p[] = {target};
  e.apply_node_moves(idx, p);
  const auto back = nastran(io::format_fe_model(e, io::FeFormat::nastran));
  EXPECT_EQ(back.node_cp(back.find_node(2)), 4);
  EXPECT_NEAR(glm::length(pos(back, 2) - target), 0, 1e-9);
}

TEST(NastranSyntax, IncludeIsInlined) {
  const auto dir = test::out_dir("fe_io_include");
  io::write_file_atomic(dir / "nodes.bdf", "GRID    1               0.      0.      0.\nGRID    2               1.      0.      0.\n");
  io::write_file_atomic(dir / "main.bdf", "BEGIN BULK\nINCLUDE 'nodes.bdf'\nGRID    3               0.      1.      0.\nCTRIA3  1       1       1       2       3\nENDDATA\n");
  const auto m = io::read_fe_model(dir / "main.bdf");
  EXPECT_EQ(m.node_count(), 3u);
  EXPECT_EQ(m.shell_count(), 1u);
  io::write_file_atomic(dir / "loop.bdf", "INCLUDE 'loop.bdf'\n");
  EXPECT_THROW(io::read_fe_model(dir / "loop.bdf"), ParseError);
}

TEST(LsDynaSyntax, FixedLongCommaAndI10Layouts) {
  const std::string deck =
      "*KEYWORD\n"
      "*PART\n"
      "door inner\n"
      "         5         1         1\n"
      "*NODE\n"
      "       1             0.0             0.0             0.0       0       0\n"
      "       2             1.0             0.0             0.0\n"
      "*NODE %\n"
      "         3             1.0             1.0             0.0\n"
      "*NODE +\n"
      "                   4                 0.0                 1.0                 0.0\n"
      "*NODE\n"
      "5,2.0,0.5,1.5e-1\n"
      "*ELEMENT_SHELL\n"
      "      10       5       1       2       3       4\n"
      "      11       5       2       5       3       3\n"
      "*ELEMENT_SHELL_THICKNESS\n"
      "12,6,1,2,5,5\n"
      "0.1,0.1,0.1,0.1\n"
      "*END\n";
  const auto m = io::parse_fe_model(deck, io::FeFormat::lsdyna, "t.k");
  ASSERT_EQ(m.node_count(), 5u);
  EXPECT_EQ(pos(m, 3), glm::dvec3(1, 1, 0));
  EXPECT_EQ(pos(m, 4), glm::dvec3(0, 1, 0));
  EXPECT_EQ(pos(m, 5), glm::dvec3(2, 0.5, 0.15));
  ASSERT_EQ(m.shell_count(), 3u);
  EXPECT_EQ(m.shell_corner_count(0), 4);
  EXPECT_EQ(m.shell_corner_count(1), 3);  // n3 == n4
  EXPECT_EQ(m.shell_corner_count(2), 3);
  EXPECT_EQ(m.part_count(), 2u);
  EXPECT_EQ(m.part(m.find_part(5)).name, "door inner");
  EXPECT_TRUE(io::format_fe_model(m, io::FeFormat::lsdyna) == deck);
  // Moving node 3 rewrites only its I10 line, in I10 layout.
  fe::FeModel e = m;
  const std::int32_t idx[] = {e.find_node(3)};
  const glm::dvec3 p[] = {{1.25, 1, 0}};
  e.apply_node_moves(idx, p);
  const std::string out = io::format_fe_model(e, io::FeFormat::lsdyna);
  EXPECT_NE(out.find("\n         3 1.250000000e+00"), std::string::npos) << out;
  EXPECT_EQ(pos(io::parse_fe_model(out, io::FeFormat::lsdyna, "t.k"), 3), glm::dvec3(1.25, 1, 0));
}

TEST(AbaqusSyntax, ElementsElsetsPartsAndSections) {
  const std::string deck =
      "*HEADING\nplate\n"
      "*PART, NAME=P1\n"
      "*NODE\n1, 0., 0., 0.\n2, 1., 0., 0.\n3, 1., 1., 0.\n4, 0., 1., 0.\n5, 2., 0., 0.\n"
      "*ELEMENT, TYPE=S4R, ELSET=SKIN\n1, 1, 2, 3, 4\n"
      "*ELEMENT, TYPE=S3, ELSET=TAB\n2, 2, 5,\n 3\n"
      "*ELEMENT, TYPE=C3D8, ELSET=SOLID\n9, 1, 2, 3, 4, 1, 2, 3, 4\n"
      "*ELSET, ELSET=ALLSHELLS, GENERATE\n1, 2, 1\n"
      "*NSET, NSET=EDGE\n1, 2\n"
      "*SHELL SECTION, ELSET=SKIN, MATERIAL=STEEL\n0.8\n"
      "*END PART\n";
  const auto m = io::parse_fe_model(deck, io::FeFormat::abaqus, "t.inp");
  ASSERT_EQ(m.shell_count(), 2u);
  EXPECT_EQ(m.shell_corner_count(1), 3);
  ASSERT_EQ(m.part_count(), 2u);
  EXPECT_EQ(m.part(0).name, "SKIN");
  EXPECT_DOUBLE_EQ(m.part(0).thickness, 0.8);
  EXPECT_EQ(m.max_element_id(), 9);
  ASSERT_EQ(m.entity_sets().size(), 2u);
  EXPECT_EQ(m.entity_sets()[0].shells.size(), 2u);
  EXPECT_EQ(m.entity_sets()[1].nodes.size(), 2u);
  EXPECT_TRUE(io::format_fe_model(m, io::FeFormat::abaqus) == deck);
}

TEST(Topology, TJointIsNotBoundaryAndPinchCountsOnce) {
  // Two quads in a plane + one quad standing on their shared edge: a T-joint.
  const auto m = nastran(
      "GRID    1               0.      0.      0.\nGRID    2               1.      0.      0.\n"
      "GRID    3               1.      1.      0.\nGRID    4               0.      1.      0.\n"
      "GRID    5               2.      0.      0.\nGRID    6               2.      1.      0.\n"
      "GRID    7               1.      0.      1.\nGRID    8               1.      1.      1.\n"
      "CQUAD4  1       1       1       2       3       4\nCQUAD4  2       1       2       5       6       3\n"
      "CQUAD4  3       2       2       3       8       7\nCQUAD4  4       2       2       3       8       7\n");
  const auto t = fe::analyze_topology(m);
  EXPECT_EQ(t.nonmanifold_edge_count, 1);   // edge 2-3 used by 4 shells
  EXPECT_EQ(t.duplicate_shell_count, 1);    // shells 3 and 4
  EXPECT_EQ(t.component_count, 1);
  EXPECT_EQ(t.boundary_edge_count, 6 + 0);  // outer rim of the flat pair; the fin's edges are shared by the duplicates
  EXPECT_EQ(t.boundary_loop_count, 1);
  // Without the later of the two duplicates.
  EXPECT_EQ(fe::without_duplicate_shells(m), (std::vector<std::int32_t>{0, 1, 2}));
  const std::vector<std::int32_t> reversed{3, 1, 2};
  EXPECT_EQ(fe::without_duplicate_shells(m, reversed), (std::vector<std::int32_t>{3, 1})) << "the first given stays";
}
