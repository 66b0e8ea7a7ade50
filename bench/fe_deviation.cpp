// Deviation map throughput (docs/performance.md, "FE deviation map"): a generated smooth surface,
// z = 0.05 L sin(2 pi x / L) cos(2 pi y / L) over an L x L square (L = 1000), as the reference of
// 316 x 316 quads (99,856 elements) and the current mesh of 316 x 316 nodes (99,856 nodes) on a
// grid shifted by half a cell and lifted by up to 0.5% of L, so no node coincides with a vertex.
//  - Map_100k: the per-node map against a prepared reference (DeviationSolver, as the layer keeps
//    it while the mesh is edited): nodes only, one direction.
//  - OneCall_100k: fe::deviation() from scratch: both BVH builds, nodes, both directions.
//  - OneCallSampled_100k: the same with the default element sampling (k = 2: 4 points per triangle).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "tessera/fe/deviation/deviation.hpp"

using namespace tessera;

namespace {

constexpr double L = 1000;

fe::FeModel wavy(int n, double shift, double lift) {
  fe::FeModel m;
  m.push_part({.id = 1});
  const double w = 2 * std::numbers::pi / L;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = L * (i + shift) / (n + 1), y = L * (j + shift) / (n + 1);
      const double z = 0.05 * L * std::sin(w * x) * std::cos(w * y) + lift * std::sin(7 * w * x) * std::sin(5 * w * y);
      m.push_node(j * (n + 1) + i + 1, {x, y, z});
    }
  auto at = [&](int i, int j) { return std::int32_t(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) m.push_shell(j * n + i + 1, 0, {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)}, "CQUAD4");
  m.finish_read(nullptr);
  return m;
}

const fe::FeModel& reference() {
  static const fe::FeModel m = wavy(316, 0.0, 0.0);  // 317^2 nodes, 316^2 = 99,856 quads
  return m;
}
const fe::FeModel& current() {
  static const fe::FeModel m = wavy(315, 0.5, 0.005 * L);  // 316^2 = 99,856 nodes
  return m;
}

void report(benchmark::State& state, const fe::DeviationResult& r) {
  if (!r.status.ok()) state.SkipWithError(r.status.message.c_str());
  state.counters["max_node_distance"] = r.max;
  state.counters["hausdorff"] = r.hausdorff;
  state.counters["nodes"] = double(current().node_count());
  state.counters["ref_elements"] = double(reference().shell_count());
}

void Map_100k(benchmark::State& state) {
  const fe::DeviationSolver solver(fe::shell_surface(reference()));
  const fe::TriangleSurface cur = fe::shell_surface(current());
  fe::DeviationParams p;
  p.sample_elements = false;
  p.backward = false;
  fe::DeviationResult r;
  for (auto _ : state) benchmark::DoNotOptimize(r = solver.measure(cur, p));
  report(state, r);
}

void one_call(benchmark::State& state, bool sampled) {
  fe::DeviationParams p;
  p.sample_elements = sampled;
  fe::DeviationResult r;
  for (auto _ : state) benchmark::DoNotOptimize(r = fe::deviation(current(), reference(), p));
  report(state, r);
}
void OneCall_100k(benchmark::State& state) { one_call(state, false); }
void OneCallSampled_100k(benchmark::State& state) { one_call(state, true); }

}  // namespace

BENCHMARK(Map_100k)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5);
BENCHMARK(OneCall_100k)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(3);
BENCHMARK(OneCallSampled_100k)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(3);

BENCHMARK_MAIN();
