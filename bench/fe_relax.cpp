// Relaxation speed (docs/performance.md, "FE relaxation"), on real parts of about 1,000 shells:
//  - ODE relaxation (fe::relax, thesis §2.3.2) of the part to convergence or max_time, the whole
//    call: feature detection on the part, set-up, RKF4(5) with projection, quality guard and the
//    before/after quality report; and the same with the feature lines computed beforehand.
//  - hierarchical relaxation (fe::relax_local) of the same part from its most central node.
// Counters: shells, movable nodes, accepted/rejected steps, nodes moved.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>

#include "tessera/fe/relax/relax.hpp"
#include "tessera/fe/relax/relax_local.hpp"
#include "tessera/io/fe/fe_io.hpp"

using namespace tessera;

namespace {

struct PartCase {
  fe::FeModel model;
  std::vector<std::int32_t> shells;
  std::int32_t centre = -1;
};

// The part of `deck` whose shell count is closest to 1,000.
const PartCase& part_case(const std::string& deck) {
  static std::map<std::string, PartCase> cache;
  auto it = cache.find(deck);
  if (it != cache.end()) return it->second;
  PartCase c;
  c.model = io::read_fe_file(std::filesystem::path(TESSERA_SHARED_DATA_DIR) / "fe" / deck).model;
  std::size_t best = 0;
  long best_off = 1L << 40;
  for (std::size_t p = 0; p < c.model.part_count(); ++p) {
    const long off = std::labs(long(c.model.part_shells(std::int32_t(p)).size()) - 1000);
    if (off < best_off) best_off = off, best = p;
  }
  c.shells = c.model.part_shells(std::int32_t(best));
  glm::dvec3 mid(0);
  int n = 0;
  for (std::int32_t s : c.shells)
    for (int k = 0; k < c.model.shell_corner_count(std::size_t(s)); ++k) mid += c.model.node_position(std::size_t(c.model.shell_corners(std::size_t(s))[k])), ++n;
  mid /= double(n);
  double bd = 1e300;
  for (std::int32_t s : c.shells)
    for (int k = 0; k < c.model.shell_corner_count(std::size_t(s)); ++k) {
      const std::int32_t v = c.model.shell_corners(std::size_t(s))[k];
      const double d = glm::length(c.model.node_position(std::size_t(v)) - mid);
      if (d < bd) bd = d, c.centre = v;
    }
  return cache.emplace(deck, std::move(c)).first->second;
}

void BM_RelaxOde(benchmark::State& state, const char* deck, bool precomputed_features) {
  const PartCase& c = part_case(deck);
  fe::RelaxParams p;
  p.only_shells = c.shells;
  fe::FeatureParams fp;
  fp.only_shells = c.shells;
  const fe::FeatureResult features = fe::detect_features(c.model, fp);
  fe::RelaxResult r;
  for (auto _ : state) {
    r = precomputed_features ? fe::relax(c.model, features, p) : fe::relax(c.model, p);
    benchmark::DoNotOptimize(r.positions.data());
  }
  if (!r.status.ok()) state.SkipWithError(r.status.message.c_str());
  state.counters["shells"] = double(c.shells.size());
  state.counters["movable"] = r.input.movable_node_count;
  state.counters["steps"] = r.steps_accepted_count;
  state.counters["rejected"] = r.steps_rejected_count;
  state.counters["moved"] = r.nodes_moved_count;
  state.counters["converged"] = r.converged;
  state.counters["fail_before"] = r.quality_before.hard_failing_element_count;
  state.counters["fail_after"] = r.quality_after.hard_failing_element_count;
}

void BM_RelaxLocal(benchmark::State& state, const char* deck) {
  const PartCase& c = part_case(deck);
  fe::RelaxLocalParams p;
  p.only_shells = c.shells;
  p.start_node = c.centre;
  fe::RelaxLocalResult r;
  for (auto _ : state) {
    r = fe::relax_local(c.model, p);
    benchmark::DoNotOptimize(r.positions.data());
  }
  if (!r.status.ok()) state.SkipWithError(r.status.message.c_str());
  state.counters["shells"] = double(c.shells.size());
  state.counters["rings"] = r.ring_count;
  state.counters["sweeps"] = r.iteration_count;
  state.counters["placements"] = r.node_update_count;
  state.counters["moved"] = r.nodes_moved_count;
}

}  // namespace

BENCHMARK_CAPTURE(BM_RelaxOde, W1000BOstat, "pynastran__W1000BOstat.dat", false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RelaxOde, W1000BOstat_features_given, "pynastran__W1000BOstat.dat", true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RelaxOde, ISat_Dploy_Sm, "pynastran__ISat_Dploy_Sm.dat", false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RelaxOde, wingbox, "pynastran__wingbox_stitched_together-000.bdf", false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RelaxLocal, W1000BOstat, "pynastran__W1000BOstat.dat")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RelaxLocal, ISat_Dploy_Sm, "pynastran__ISat_Dploy_Sm.dat")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RelaxLocal, wingbox, "pynastran__wingbox_stitched_together-000.bdf")->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
