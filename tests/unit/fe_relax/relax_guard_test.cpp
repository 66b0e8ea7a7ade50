// What the end of a relaxation guarantees on the real decks (../shared/data/fe), measured with
// code other than the guard's: element interiors stay within max_deviation of the original
// surface (fe::deviation, its own BVH, both directions), the worst element in shape gets no
// worse, nodes never travel far, line nodes never reach or pass their neighbours on the line,
// and the integration converges with the default parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "relax_support.hpp"
#include "tessera/fe/deviation/deviation.hpp"
#include "tessera/fe/quality/quality_report.hpp"
#include "tessera/fe/relax/relax.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::fe;

namespace {

const char* kGuardDecks[] = {"pynastran__W1000BOstat.dat", "pynastran__ISat_Dploy_Sm.dat", "pynastran__wingbox_stitched_together-000.bdf",
                        "pydyna__beer_can_mesh.k", "pynastran__a101x.dat"};

struct Relaxed {
  FeModel before, after;
  FeatureResult features;
  RelaxResult result;
};

const Relaxed& relaxed(const char* deck) {
  static std::map<std::string, Relaxed> cache;
  auto it = cache.find(deck);
  if (it != cache.end()) return it->second;
  Relaxed r;
  r.before = io::read_fe_file(test::shared_data(std::string("fe/") + deck)).model;
  r.features = detect_features(r.before);
  r.result = relax(r.before, r.features);
  r.after = r.before;
  r.after.apply_node_moves(r.result.nodes, r.result.positions);
  return cache.emplace(deck, std::move(r)).first->second;
}

}  // namespace

class RelaxGuard : public ::testing::TestWithParam<const char*> {};

TEST_P(RelaxGuard, ConvergesWithTheDefaults) {
  const Relaxed& r = relaxed(GetParam());
  ASSERT_TRUE(r.result.status.ok()) << r.result.status.message;
  EXPECT_TRUE(r.result.converged) << "stopped at " << r.result.simulated_time << " s after " << r.result.steps_accepted_count << " steps";
  EXPECT_LT(r.result.simulated_time, RelaxParams{}.max_time);
}

TEST_P(RelaxGuard, ElementInteriorsStayOnTheOriginalSurface) {
  const Relaxed& r = relaxed(GetParam());
  ASSERT_TRUE(r.result.status.ok());
  const double bound = *RelaxParams{}.max_deviation * r.result.mean_edge_length;
  DeviationParams dp;
  dp.samples = 2;  // the points the guard bounds
  const DeviationResult d = deviation(r.after, r.before, dp);
  ASSERT_TRUE(d.status.ok()) << d.status.message;
  // Forward (relaxed -> original) is what the guard bounds; backward (original -> relaxed) is
  // not bounded point by point, but the line guard keeps bends from being cut (before it this
  // was 28 bounds on W1000, the flange edges).
  EXPECT_LE(d.hausdorff_forward, bound * (1 + 1e-6) + 1e-12);
  EXPECT_LE(d.hausdorff_backward, 2 * bound);
  EXPECT_LE(r.result.max_element_deviation, bound * (1 + 1e-6) + 1e-12);
  EXPECT_NEAR(r.result.max_element_deviation, d.hausdorff_forward, 1e-9 * r.result.mean_edge_length + 1e-12);
}

TEST_P(RelaxGuard, TheWorstElementGetsNoWorseInShape) {
  const Relaxed& r = relaxed(GetParam());
  ASSERT_TRUE(r.result.status.ok());
  const QualityProfile profile = QualityProfile::thesis();
  for (Metric m : {Metric::min_angle, Metric::max_angle, Metric::scaled_jacobian}) {
    const double before = r.result.quality_before.criteria[int(m)].worst, after = r.result.quality_after.criteria[int(m)].worst;
    if (!std::isfinite(before) || check_limits(profile[m], after) == LimitCheck::ok) continue;  // still in the target range
    if (higher_is_worse(m)) EXPECT_LE(after, before) << metric_name(m);
    else EXPECT_GE(after, before) << metric_name(m);
  }
}

TEST_P(RelaxGuard, NodesStayNearWhereTheyWere) {
  const Relaxed& r = relaxed(GetParam());
  ASSERT_TRUE(r.result.status.ok());
  // A free node keeps to its own smooth patch and the mesh does not flow: without that, W1000's
  // nodes crossed onto a neighbouring flange and drifted 250 mm (24 mean edges).
  EXPECT_LE(r.result.max_displacement, 2 * r.result.mean_edge_length);
}

TEST_P(RelaxGuard, LineNodesKeepTheirOrderAndSpacing) {
  const Relaxed& r = relaxed(GetParam());
  ASSERT_TRUE(r.result.status.ok());
  int checked = 0;
  for (const auto& walk : r.features.feature_lines)
    for (std::size_t k = 0; k + 1 < walk.size(); ++k) {
      const auto a = std::size_t(walk[k]), b = std::size_t(walk[k + 1]);
      const double was = glm::length(r.before.node_position(a) - r.before.node_position(b));
      const double now = glm::length(r.after.node_position(a) - r.after.node_position(b));
      EXPECT_GE(now, 0.1 * was * (1 - 1e-9)) << "nodes " << r.before.node_id(a) << " and " << r.before.node_id(b);
      ++checked;
    }
  EXPECT_GT(checked, 0);
}

INSTANTIATE_TEST_SUITE_P(Decks, RelaxGuard, ::testing::ValuesIn(kGuardDecks), [](const auto& info) { return test::deck_test_name(info.param); });
