// The pathlines layer's re-clustering (docs/pathlines.md "In the workbench"): a clustering
// parameter moved in the panel runs cluster_pathlines on the paths held and rebuilds the batches,
// on the UI thread, so it must stay interactive. TEM-1 in water (200 frames), spheres around
// Ser70 OG: r = 8 Å (the oracle's 147 paths) and r = 14.5 Å (1,071 paths; the argument is r in tenths of Å); the
// extraction runs once outside the timing. Counters: paths, vertices, clusters, edges.
//   ninja -C build bench_mol_pathlines_layer && ./build/bench/bench_mol_pathlines_layer
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "tessera/app/layers/pathlines_layer.hpp"
#include "tessera/app/layers/registry.hpp"
#include "tessera/app/molecule_document.hpp"
#include "tessera/app/workbench.hpp"

using namespace tessera;
using namespace tessera::app;

namespace {

std::string data(const char* rel) { return std::string(TESSERA_SHARED_DATA_DIR) + "/" + rel; }

struct Scene {
  Workbench wb;
  PathlinesLayer* layer = nullptr;
};

// One scene per radius (tenths of Å), extracted once.
Scene& scene(int radius) {
  static std::map<int, std::unique_ptr<Scene>> scenes;
  auto& s = scenes[radius];
  if (s) return *s;
  s = std::make_unique<Scene>();
  auto& d = dynamic_cast<MoleculeDocument&>(s->wb.open(data("mol/traj/tem1/tem1_water_40ps.gro")));
  d.attach_trajectory(data("mol/traj/tem1/tem1_water_40ps.xtc"));
  s->layer = &dynamic_cast<PathlinesLayer&>(d.layers().add(make_molecule_layer("pathlines", d)));
  char roi[96];
  std::snprintf(roi, sizeof roi, "sphere 61.06 61.14 32.25 %.1f", radius / 10.0);
  s->layer->set_roi(roi);
  s->layer->representation().mode = PathlineMode::clustered;
  s->layer->extract_now();
  return *s;
}

void counters(benchmark::State& state, PathlinesLayer& l) {
  std::size_t vertices = 0;
  for (const auto* p : l.paths()) vertices += p->positions.size();
  state.counters["paths"] = double(l.paths().size());
  state.counters["vertices"] = double(vertices);
  state.counters["clusters"] = double(l.stats().slow_clusters + l.stats().helper_clusters);
  state.counters["edges"] = double(l.stats().edges);
}

// A slider step: the clustering alone (what the panel shows as "re-clustered in").
void BM_Recluster(benchmark::State& state) {
  PathlinesLayer& l = *scene(int(state.range(0))).layer;
  int i = 0;
  for (auto _ : state) {
    l.cluster_params().slow_speed = (++i & 1) ? 1.3 : 1.2;  // the default and a step above it
    benchmark::DoNotOptimize(l.require_clusters().edges.size());
  }
  counters(state, l);
}

// The same step as the user sees it: clustering plus the tubes and spheres of every edge, cluster
// and thin path.
void BM_ReclusterAndBuild(benchmark::State& state) {
  PathlinesLayer& l = *scene(int(state.range(0))).layer;
  int i = 0;
  for (auto _ : state) {
    l.cluster_params().slow_speed = (++i & 1) ? 1.3 : 1.2;  // the default and a step above it
    l.touch();
    benchmark::DoNotOptimize(l.batches().spheres.size());
  }
  counters(state, l);
}

}  // namespace

BENCHMARK(BM_Recluster)->Arg(80)->Arg(145)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReclusterAndBuild)->Arg(80)->Arg(145)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
