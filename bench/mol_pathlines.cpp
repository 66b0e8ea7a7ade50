// Re-clustering of solvent pathlines (docs/pathlines.md "Clustering"): the layer re-runs
// cluster_pathlines on every parameter change, so smoothing + clustering of 1,000 pathlines must
// stay interactive (< 50 ms, issue [MOL-SOLVENT]). Paths are synthetic but TEM-1-like: visits of
// 5..43 frames (TEM-1, 8 Å sphere at Ser70 OG: mean 24 frames), 0.2 ps apart, water's diffusion
// (D ≈ 0.23 Å²/ps: σ = 0.3 Å per axis per frame), starting anywhere in a 16 Å box.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "tessera/mol/solvent/pathline_clusters.hpp"
#include "tessera/mol/solvent/pathline_openings.hpp"

namespace {

using namespace tessera::mol;

std::vector<std::vector<glm::vec3>> tem1_like_paths(std::size_t count, int min_len, int max_len) {
  std::mt19937 rng(1);
  std::normal_distribution<float> step(0.0f, 0.3f);
  std::uniform_real_distribution<float> start(-8.0f, 8.0f);
  std::uniform_int_distribution<int> len(min_len, max_len);
  std::vector<std::vector<glm::vec3>> paths(count);
  for (auto& p : paths) {
    p.push_back({start(rng), start(rng), start(rng)});
    for (int n = len(rng), k = 1; k < n; ++k) p.push_back(p.back() + glm::vec3(step(rng), step(rng), step(rng)));
  }
  return paths;
}

void cluster(benchmark::State& state, int min_len, int max_len) {
  const auto paths = tem1_like_paths(std::size_t(state.range(0)), min_len, max_len);
  std::vector<PathlineInput> in;
  std::size_t vertices = 0;
  for (const auto& p : paths) {
    in.push_back({.positions = p});
    vertices += p.size();
  }
  PathlineClusterResult r;
  for (auto _ : state) {
    r = cluster_pathlines(in, 0.2);  // default parameters: cos² h = 2, 2 Å/ps, separation 1 Å
    benchmark::DoNotOptimize(r.edges.data());
  }
  state.counters["vertices"] = double(vertices);
  state.counters["clusters"] = double(r.clusters.size());
  state.counters["edges"] = double(r.edges.size());
}

void BM_ClusterPathlines_Tem1Like(benchmark::State& state) { cluster(state, 5, 43); }
void BM_ClusterPathlines_WholeTrajectory(benchmark::State& state) { cluster(state, 200, 200); }

void BM_FindOpenings(benchmark::State& state) {
  const auto paths = tem1_like_paths(std::size_t(state.range(0)), 5, 43);
  std::vector<OpeningVisit> visits;
  for (const auto& p : paths) visits.push_back({.entry = glm::dvec3(p.front()), .exit = glm::dvec3(p.back()), .entered = true, .left = true});
  for (auto _ : state) benchmark::DoNotOptimize(find_openings(visits).openings.data());
}

}  // namespace

BENCHMARK(BM_ClusterPathlines_Tem1Like)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ClusterPathlines_WholeTrajectory)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FindOpenings)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
