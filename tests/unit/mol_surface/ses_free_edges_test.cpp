// Free edges (the probe rolls all the way round two atoms) belong to the surface of their atoms:
// on three collinear atoms the two free tori share the middle atom, and the SES is one surface
// whose area and volume are those of the two pairs less the middle sphere counted twice. Counted
// as separate components, the middle atom's convex patch was measured twice.
#include <gtest/gtest.h>

#include <cmath>

#include "rs_oracle.hpp"
#include "tessera/mol/surface/ses.hpp"

using namespace tessera;

namespace {

mol::SesResult ses_of(const std::vector<glm::dvec4>& atoms, bool oracle) {
  const mol::ReducedSurface rs = oracle ? test::oracle_reduced_surface(atoms, 1.4) : mol::build_reduced_surface(atoms);
  EXPECT_TRUE(rs.status.ok()) << rs.status.message;
  return mol::build_ses(rs);
}

}  // namespace

TEST(SesFreeEdges, ThreeCollinearAtomsAreOneSurface) {
  const double r = 1.7, bond = 1.5;
  const std::vector<glm::dvec4> chain = {{0, 0, 0, r}, {bond, 0, 0, r}, {2 * bond, 0, 0, r}};
  const std::vector<glm::dvec4> pair = {{0, 0, 0, r}, {bond, 0, 0, r}};
  for (bool oracle : {true, false}) {
    SCOPED_TRACE(oracle ? "oracle RS" : "build_reduced_surface");
    const mol::ReducedSurface rs = oracle ? test::oracle_reduced_surface(chain, 1.4) : mol::build_reduced_surface(chain);
    ASSERT_EQ(rs.edges.size(), 2u) << "two free tori; the outer atoms' circle is covered by the middle one";
    ASSERT_EQ(rs.components.size(), 1u);
    EXPECT_EQ(rs.components[0].vertices, 3);
    const mol::SesResult three = mol::build_ses(rs), two = ses_of(pair, oracle);
    ASSERT_TRUE(three.status.ok()) << three.status.message;
    EXPECT_EQ(three.convex.size(), 3u);
    EXPECT_NEAR(three.area, 2 * two.area - 4 * M_PI * r * r, 1e-9 * three.area);
    EXPECT_NEAR(three.volume, 2 * two.volume - 4.0 / 3.0 * M_PI * r * r * r, 1e-9 * three.volume);
  }
}

TEST(SesFreeEdges, ASideChainTipJoinsTheSurfaceOfItsAtoms) {
  // A bent chain of four: the first three touch one probe from both sides (faces), the fourth
  // sticks out along the third's bond so the probe rolls freely round the last pair.
  const double r = 1.7;
  const std::vector<glm::dvec4> atoms = {{-1.2, 1.0, 0, r}, {0, 0, 0, r}, {1.5, 0, 0, r}, {3.0, 0, 0, r}};
  const mol::ReducedSurface oracle = test::oracle_reduced_surface(atoms, 1.4), rs = mol::build_reduced_surface(atoms);
  int free = 0;
  for (const auto& e : oracle.edges) free += e.faces[0] == mol::rs_none;
  ASSERT_GE(free, 1);
  ASSERT_GE(oracle.faces.size(), 2u);
  EXPECT_EQ(oracle.components.size(), 1u);
  EXPECT_EQ(rs.components.size(), 1u);
  EXPECT_EQ(rs.edges.size(), oracle.edges.size());
  EXPECT_NEAR(mol::build_ses(rs).area, mol::build_ses(oracle).area, 1e-9 * mol::build_ses(oracle).area);
}
