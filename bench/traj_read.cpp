// Trajectory decoding throughput (frames/s, atoms/s) per format and random-access latency.
// Compare with xdrfile through MDAnalysis: tests/scripts/mol_traj_timing.py runs both side by side.
#include <benchmark/benchmark.h>

#include <random>
#include <string>

#include "tessera/io/traj/open_trajectory.hpp"
#include "tessera/mol/traj/frame_cache.hpp"

namespace {

std::string data(const char* rel) { return std::string(TESSERA_SHARED_DATA_DIR) + "/mol/" + rel; }

void read_all(benchmark::State& state, const char* rel) {
  tessera::io::TrajectoryOpenOptions o;
  o.use_index_cache = false;
  auto r = tessera::io::open_trajectory(data(rel), 0, o);
  tessera::mol::Frame f;
  std::size_t frames = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < r->frame_count(); ++i) r->read_frame(i, f);
    frames += r->frame_count();
    benchmark::DoNotOptimize(f.positions.data());
  }
  state.counters["frames/s"] = benchmark::Counter(double(frames), benchmark::Counter::kIsRate);
  state.counters["Matoms/s"] = benchmark::Counter(double(frames) * double(r->atom_count()) / 1e6, benchmark::Counter::kIsRate);
}

void random_access(benchmark::State& state, const char* rel) {
  tessera::io::TrajectoryOpenOptions o;
  o.use_index_cache = false;
  tessera::mol::FrameSource source(tessera::io::open_trajectory(data(rel), 0, o), {.cache_frames = 4, .prefetch = 0});
  std::mt19937 rng(1);
  for (auto _ : state) {
    auto f = source.request(std::uniform_int_distribution<std::size_t>(0, source.frame_count() - 1)(rng));
    benchmark::DoNotOptimize(f.get());
  }
}

void index_build(benchmark::State& state, const char* rel) {
  tessera::io::TrajectoryOpenOptions o;
  o.use_index_cache = false;
  for (auto _ : state) benchmark::DoNotOptimize(tessera::io::open_trajectory(data(rel), 0, o)->frame_count());
}

}  // namespace

BENCHMARK_CAPTURE(read_all, xtc_adk_oplsaa, "traj/adk_oplsaa.xtc")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(read_all, xtc_md, "traj/md.xtc")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(read_all, xtc_tem1, "traj/tem1/tem1_water_40ps.xtc")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(read_all, dcd_adk, "traj/adk_dims.dcd")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(read_all, dcd_withpbc, "dcd-cases/withpbc.dcd")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(read_all, pdb_water, "dcd-cases/water.pdb")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(random_access, xtc_tem1, "traj/tem1/tem1_water_40ps.xtc")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(random_access, xtc_adk_oplsaa, "traj/adk_oplsaa.xtc")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(index_build, xtc_tem1, "traj/tem1/tem1_water_40ps.xtc")->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
