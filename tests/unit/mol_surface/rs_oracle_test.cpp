// The brute-force reduced surface of tests/support/rs_oracle.hpp is itself checked, so the RS and
// SES tests that compare against it stand on something: on crambin (1crn.xyzr, probe 1.4 Å) every
// edge has two faces, each face's three edges name it, each component is closed (even Euler characteristic; the
// outer one has five handles), and the counts are NanoShaper's (221 vertices, 671 atom pairs, 460 faces).
#include <gtest/gtest.h>

#include <set>

#include "rs_oracle.hpp"
#include "tessera/io/mol/xyzr.hpp"
#include "test_paths.hpp"

using namespace tessera;

TEST(RsOracle, CrambinIsClosedWithNanoShapersCounts) {
  const auto atoms = io::read_xyzr(test::shared_data("mol/pdb/1crn.xyzr"));
  ASSERT_EQ(atoms.size(), 327u);
  const mol::ReducedSurface rs = test::oracle_reduced_surface(atoms, 1.4);
  std::set<std::uint32_t> vertices;
  for (auto& cv : rs.component_vertices) vertices.insert(cv.begin(), cv.end());
  EXPECT_EQ(vertices.size(), 221u);
  EXPECT_EQ(rs.faces.size(), 460u);
  // NanoShaper counts a torus per atom pair; 19 pairs have two free arcs, so 690 RS-edges.
  std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (auto& e : rs.edges) pairs.insert({e.atoms[0], e.atoms[1]});
  EXPECT_EQ(pairs.size(), 671u);
  EXPECT_EQ(rs.edges.size(), 3 * rs.faces.size() / 2);
  // Eight triples are touched from both sides: NanoShaper's 16 singular concave patches.
  std::set<std::array<std::uint32_t, 3>> triples;
  int repeated = 0;
  for (auto& f : rs.faces) {
    auto a = f.atoms;
    std::sort(a.begin(), a.end());
    repeated += !triples.insert(a).second;
  }
  EXPECT_EQ(repeated, 8);
  for (std::uint32_t f = 0; f < rs.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      ASSERT_NE(rs.faces[f].edges[k], mol::rs_none) << "face " << f;
      const auto& e = rs.edges[rs.faces[f].edges[k]];
      EXPECT_TRUE(e.faces[0] == f || e.faces[1] == f);
    }
  int outer = 0;
  for (std::size_t c = 0; c < rs.components.size(); ++c) {
    const auto& comp = rs.components[c];
    if (comp.faces) { EXPECT_EQ(comp.euler() % 2, 0) << "component " << c; }
    outer += comp.outer && comp.faces;
  }
  EXPECT_GE(outer, 1);
  const auto biggest = std::max_element(rs.components.begin(), rs.components.end(),
                                        [](auto& a, auto& b) { return a.faces < b.faces; });
  // The outer surface has five handles (V 217, E 675, F 450); one cavity (V 7, E 15, F 10).
  EXPECT_TRUE(biggest->outer);
  EXPECT_EQ(biggest->euler(), -8);
  ASSERT_EQ(rs.components.size(), 2u);
  EXPECT_EQ(rs.components[0].outer + rs.components[1].outer, 1);
}

TEST(XyzrReader, BadLinesNameFileLineAndWhat) {
  EXPECT_EQ(io::read_xyzr_text("# comment\n1 2 3 1.5\n\n4 5 6 2 CA\n").size(), 2u);
  try {
    io::read_xyzr_text("1 2 3 1.5\n1 2 x 1\n", "a.xyzr");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("a.xyzr:2:5"), std::string::npos) << e.what();
  }
  EXPECT_THROW(io::read_xyzr_text("1 2 3\n"), ParseError);
  EXPECT_THROW(io::read_xyzr_text("1 2 3 -1\n"), ParseError);
  EXPECT_THROW(io::read_xyzr_text("1 nan 3 1\n"), ParseError);
}
