// Relaxation of the real decks (../shared/data/fe): quality per criterion never worse and better
// where the deck has failures, free nodes on the original surface, feature and boundary nodes on
// their lines, corners and unselected nodes exactly fixed. The checks are brute force over the
// original mesh, independent of SurfaceConstraint.
#include <gtest/gtest.h>

#include <cmath>

#include "relax_support.hpp"
#include "tessera/fe/quality/quality.hpp"
#include "tessera/fe/relax/relax.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::fe;

namespace {

const char* kDecks[] = {"pynastran__W1000BOstat.dat", "pynastran__ISat_Dploy_Sm.dat", "pynastran__wingbox_stitched_together-000.bdf",
                        "pydyna__beer_can_mesh.k", "pynastran__a101x.dat"};

FeModel read_deck(const char* name) { return io::read_fe_file(test::shared_data(std::string("fe/") + name)).model; }

std::vector<std::int32_t> all_shells(const FeModel& m) {
  std::vector<std::int32_t> s(m.shell_count());
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = std::int32_t(i);
  return s;
}

// Lines each node lies on, for the brute-force line check.
std::vector<std::vector<std::int32_t>> lines_of_nodes(const FeModel& m, const FeatureResult& f) {
  std::vector<std::vector<std::int32_t>> out(m.node_count());
  for (std::size_t l = 0; l < f.feature_lines.size(); ++l)
    for (std::int32_t v : f.feature_lines[l])
      if (out[v].empty() || out[v].back() != std::int32_t(l)) out[v].push_back(std::int32_t(l));
  return out;
}

void expect_nodes_kept_in_place(const FeModel& m, const FeatureResult& f, const RelaxResult& r) {
  const double size = 2 * m.bounds().radius();
  const auto lines = lines_of_nodes(m, f);
  const auto shells = all_shells(m);
  std::size_t free_checked = 0;
  for (std::size_t k = 0; k < r.nodes.size(); ++k) {
    const std::int32_t v = r.nodes[k];
    const glm::dvec3 p = r.positions[k];
    ASSERT_TRUE(std::isfinite(p.x + p.y + p.z));
    switch (f.node_roles[v]) {
      case NodeRole::corner:
      case NodeRole::unused: ADD_FAILURE() << "corner node " << m.node_id(v) << " moved"; break;
      case NodeRole::feature:
      case NodeRole::boundary: {
        ASSERT_EQ(lines[v].size(), 1u) << m.node_id(v);
        const double d = test::polyline_distance(p, f.feature_lines[lines[v][0]], m.node_positions());
        EXPECT_LE(d, 1e-6 * size) << "node " << m.node_id(v);
        break;
      }
      case NodeRole::free:
        if (k % 7 == 0 && free_checked < 400) {  // a sample: the brute force is O(shells) per node
          ++free_checked;
          EXPECT_LE(test::surface_distance(p, m, shells), 0.01 * r.mean_edge_length) << "node " << m.node_id(v);
        }
        break;
    }
  }
}

}  // namespace

class RelaxDeck : public ::testing::TestWithParam<const char*> {};

TEST_P(RelaxDeck, QualityNeverWorseAndNodesKeepTheirPlace) {
  const FeModel m = read_deck(GetParam());
  const FeatureResult f = detect_features(m);
  ASSERT_TRUE(f.status.ok());
  const RelaxResult r = relax(m, f);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_GT(r.nodes_moved_count, 0);
  // Failing counts recomputed from the applied model, not taken from the result.
  FeModel out = m;
  out.apply_node_moves(r.nodes, r.positions);
  const QualityResult before = compute_quality(m), after = compute_quality(out);
  int failing_before = 0, failing_after = 0;
  for (Metric metric : all_metrics) {
    EXPECT_LE(after.hard_failing_counts[int(metric)], before.hard_failing_counts[int(metric)]) << metric_name(metric);
    EXPECT_EQ(r.quality_after.criteria[int(metric)].hard_failing_count, after.hard_failing_counts[int(metric)]);
    EXPECT_EQ(r.quality_before.criteria[int(metric)].hard_failing_count, before.hard_failing_counts[int(metric)]);
    failing_before += before.hard_failing_counts[int(metric)];
    failing_after += after.hard_failing_counts[int(metric)];
  }
  if (failing_before > 0) {
    EXPECT_LT(failing_after, failing_before);
  }
  expect_nodes_kept_in_place(m, f, r);
  // Corners: exactly where they were (they are not in the moved list, checked above, and the
  // applied model agrees).
  for (std::int32_t c : f.corner_nodes) EXPECT_EQ(out.node_position(std::size_t(c)), m.node_position(std::size_t(c)));
}

INSTANTIATE_TEST_SUITE_P(Decks, RelaxDeck, ::testing::ValuesIn(kDecks), [](const auto& info) { return test::deck_test_name(info.param); });

TEST(RelaxDeckPart, OnlyThePartsNodesMove) {
  const FeModel m = read_deck("pynastran__W1000BOstat.dat");
  // The part with the most shells.
  std::int32_t best = 0;
  for (std::size_t p = 0; p < m.part_count(); ++p)
    if (m.part_shells(std::int32_t(p)).size() > m.part_shells(best).size()) best = std::int32_t(p);
  const auto shells = m.part_shells(best);
  std::vector<std::uint8_t> in_part(m.node_count(), 0);
  for (std::int32_t s : shells)
    for (int k = 0; k < m.shell_corner_count(std::size_t(s)); ++k) in_part[m.shell_corners(std::size_t(s))[k]] = 1;
  RelaxParams p;
  p.only_shells = shells;
  FeatureParams fp;
  fp.only_shells = shells;
  const FeatureResult f = detect_features(m, fp);
  const RelaxResult r = relax(m, f, p);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_GT(r.nodes_moved_count, 10);
  for (std::int32_t v : r.nodes) EXPECT_TRUE(in_part[v]) << m.node_id(v);
  expect_nodes_kept_in_place(m, f, r);
}

TEST(RelaxDeckBadInput, CoincidentUnmergedNodesStayAndNothingIsNaN) {
  const FeModel m = read_deck("pynastran__ISat_Dploy_Sm.dat");  // 400 coincident unmerged nodes
  const RelaxResult r = relax(m);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_GE(r.input.coincident_node_count, 400);
  EXPECT_FALSE(r.input.warnings.empty());
  std::vector<std::uint8_t> moved(m.node_count(), 0);
  for (std::int32_t v : r.nodes) moved[v] = 1;
  // No node at the position of another (to 1e-9 of the model size) may move: brute force per moved node.
  const double tol = 1e-9 * 2 * m.bounds().radius();
  int pairs = 0;
  for (std::size_t v = 0; v < m.node_count(); ++v)
    for (std::size_t w = v + 1; w < m.node_count(); ++w)
      if (glm::length(m.node_position(v) - m.node_position(w)) <= tol) {
        ++pairs;
        EXPECT_FALSE(moved[v] || moved[w]) << m.node_id(v);
      }
  EXPECT_GE(pairs, 400);
}
