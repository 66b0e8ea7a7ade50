#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include <glm/glm.hpp>

#include "tessera/core/status.hpp"
#include "tessera/io/mol/structure.hpp"
#include "tessera/mol/selection/selection.hpp"
#include "test_paths.hpp"

using namespace tessera;
using mol::Selection;

namespace {
const mol::Molecule& selection_crambin() {
  static mol::Molecule m = io::read_structure(test::shared_data("mol/pdb/1crn.pdb"));
  return m;
}
std::size_t selected(const std::string& s) { return Selection(s).evaluate(selection_crambin()).size(); }
int error_column(const std::string& s) {
  try {
    Selection sel(s);
  } catch (const ParseError& e) {
    return e.where().column;
  }
  return -1;
}
}  // namespace

TEST(Selection, KeywordsFieldsAndBooleans) {
  EXPECT_EQ(selected("all"), 327u);
  EXPECT_EQ(selected("none"), 0u);
  EXPECT_EQ(selected("protein"), 327u);
  EXPECT_EQ(selected("name CA"), 46u);
  EXPECT_EQ(selected("backbone"), 4u * 46u);
  EXPECT_EQ(selected("not backbone"), 327u - 184u);
  EXPECT_EQ(selected("resname CYS and name SG"), 6u);
  EXPECT_EQ(selected("resid 1 to 4 and name CA"), 4u);
  EXPECT_EQ(selected("resid 1 3 5 and name CA"), 3u);
  EXPECT_EQ(selected("name C*"), selected("element C"));
  EXPECT_EQ(selected("name CA or name CB"), selected("name CA CB"));
  EXPECT_EQ(selected("not (name CA or name CB)"), 327u - selected("name CA CB"));
  EXPECT_EQ(selected("index 0 to 9"), 10u);
  EXPECT_EQ(selected("serial 1 to 10"), 10u);
  EXPECT_EQ(selected("chain A"), 327u);
  EXPECT_EQ(selected("chain B"), 0u);
  EXPECT_EQ(selected("water or ion"), 0u);
  EXPECT_EQ(selected("hydrogen"), 0u);
  EXPECT_EQ(selected("same residue as name SG"), selected("resname CYS"));
  EXPECT_EQ(selected("sidechain and resname GLY"), 0u);
}

TEST(Selection, ComparisonsAndWithinFollowPositions) {
  const auto& m = selection_crambin();
  std::size_t below = 0, hot = 0;
  for (std::size_t i = 0; i < m.atom_count(); ++i) {
    below += m.positions[i].x < 10.0f;
    hot += m.b_factor[i] > 10.0f;
  }
  EXPECT_EQ(selected("x < 10"), below);
  EXPECT_EQ(selected("beta > 10"), hot);
  EXPECT_EQ(selected("x >= 10") + selected("x < 10"), 327u);

  Selection near("within 3 of index 0");
  EXPECT_TRUE(near.depends_on_positions());
  EXPECT_FALSE(Selection("name CA").depends_on_positions());
  auto base = near.evaluate(m);
  std::size_t want = 0;
  for (std::size_t i = 0; i < m.atom_count(); ++i) want += glm::distance(m.positions[i], m.positions[0]) <= 3.0f;
  EXPECT_EQ(base.size(), want);
  // Re-evaluate for moved positions without recompiling: pull atom 100 onto atom 0.
  std::vector<glm::vec3> moved = m.positions;
  moved[100] = m.positions[0] + glm::vec3(0.5f, 0, 0);
  auto after = near.evaluate(m, moved);
  EXPECT_EQ(after.size(), base.size() + (glm::distance(m.positions[100], m.positions[0]) <= 3.0f ? 0 : 1));
  EXPECT_TRUE(std::binary_search(after.begin(), after.end(), 100u));
  EXPECT_THROW(near.evaluate(m, std::span<const glm::vec3>(moved.data(), 5)), Error);
  // Periodic: in a 30 A cube, crambin's atom 0 and a copy of it shifted by 29 A along x are
  // 1 A apart through the face; without the cell they are 29 A apart.
  mol::Box cube;
  cube.present = true;
  cube.lengths = {30.0f, 30.0f, 30.0f};
  std::vector<glm::vec3> far = m.positions;
  far[200] = m.positions[0] + glm::vec3(29.0f, 0, 0);
  const bool was_near = glm::distance(m.positions[200], m.positions[0]) <= 3.0f;
  EXPECT_EQ(std::binary_search(base.begin(), base.end(), 200u), was_near);
  auto plain = near.evaluate(m, far);
  auto periodic = near.evaluate(m, far, &cube);
  EXPECT_FALSE(std::binary_search(plain.begin(), plain.end(), 200u));
  EXPECT_TRUE(std::binary_search(periodic.begin(), periodic.end(), 200u));
  mol::Box absent;  // a frame without a cell: plain distances
  EXPECT_EQ(near.evaluate(m, far, &absent), plain);
}

TEST(Selection, SyntaxErrorsReportTheColumn) {
  EXPECT_EQ(error_column("name CA and"), 12);
  EXPECT_EQ(error_column("resid 1 to"), 11);
  EXPECT_EQ(error_column("name CA or (resid 5"), 20);
  EXPECT_EQ(error_column("foo 3"), 1);
  EXPECT_EQ(error_column("within x of protein"), 8);
  EXPECT_EQ(error_column("resid abc"), 7);
  EXPECT_EQ(error_column("protein )"), 9);
  EXPECT_EQ(error_column("x < "), 5);
  EXPECT_EQ(error_column(""), 1);
  EXPECT_EQ(error_column("same residue name CA"), 14);
  EXPECT_EQ(error_column("name 'CA"), 6);
  EXPECT_EQ(error_column("protein and not"), 16);
}

TEST(Selection, HostileInput_ThrowsParseErrorNeverCrashes) {
  EXPECT_EQ(error_column(std::string(100000, '(') + "all"), 257);
  EXPECT_GT(error_column(std::string(100000, 'n') ), 0);
  std::string nots;
  for (int i = 0; i < 50000; ++i) nots += "not ";
  EXPECT_GT(error_column(nots + "all"), 0);
  // Long but shallow expressions are fine (and/or chains are loops, not recursion).
  std::string chain = "index 0";
  for (int i = 1; i < 50000; ++i) chain += " or index " + std::to_string(i % 327);
  EXPECT_EQ(Selection(chain).evaluate(selection_crambin()).size(), 327u);
  std::mt19937 rng(3);
  const char alphabet[] = "abcdehinorstwxyz0123456789 ()<>=!.*?\"'-";
  for (int t = 0; t < 2000; ++t) {
    std::string s;
    for (int k = std::uniform_int_distribution<int>(0, 30)(rng); k > 0; --k) s += alphabet[rng() % (sizeof alphabet - 1)];
    try {
      Selection(s).evaluate(selection_crambin());
    } catch (const ParseError& e) {
      EXPECT_GE(e.where().column, 1) << s;
      EXPECT_LE(e.where().column, int(s.size()) + 1) << s;
    }
  }
}
