// Whole-volume deterministic tracking (thesis §3.7.2, docs/dti_tracking.md): 100,000 seeds on a
// synthetic 128^3 field must track in < 5 s on 2 threads (issue [DTI]). The field is quarter
// circles in an annulus (radius 16..56 voxels, 1 mm), isotropic elsewhere, so every track ends
// at the region's border (FA or turning angle) after 25..88 mm; seeds are random in the
// anisotropic quadrant.
#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <random>

#include "tessera/dti/synthetic_fields.hpp"
#include "tessera/dti/tracking.hpp"

namespace {

using namespace tessera::dti;

const TensorVolume& field() {
  static const TensorVolume f = benchmark_field_128();
  return f;
}

SeedSpec random_seeds(std::size_t count) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> radius(17.0, 55.0), angle(0.02, 1.55), z(1.0, 126.0);
  SeedSpec s;
  s.kind = SeedSpec::Kind::points;
  for (std::size_t i = 0; i < count; ++i) {
    const double r = radius(rng), a = angle(rng);
    s.points.emplace_back(63.5 + r * std::cos(a), 63.5 + r * std::sin(a), z(rng));
  }
  return s;
}

// CPU seconds of the whole process (all threads, user + system), for a figure that the
// machine's load does not inflate the way it inflates wall time.
double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

void track(benchmark::State& state, TrackingParams params) {
  const SeedSpec seeds = random_seeds(std::size_t(state.range(0)));
  params.threads = std::size_t(state.range(1));
  field();  // built before the clock starts
  TrackingResult r;
  double cpu = 0;
  for (auto _ : state) {
    const double c0 = process_cpu_seconds();
    r = track_streamlines(field(), seeds, params);
    cpu += process_cpu_seconds() - c0;
    benchmark::DoNotOptimize(r.tracks.points.data());
  }
  state.counters["cpu_all_threads_s"] = cpu / double(state.iterations());
  state.counters["us_cpu_per_seed"] = 1e6 * cpu / double(state.iterations()) / double(seeds.points.size());
  state.counters["tracks"] = double(r.tracks.track_count());
  state.counters["points"] = double(r.tracks.points.size());
  state.counters["stopped_by_fa"] = double(r.stats.stopped_by_fa);
  state.counters["seconds"] = r.seconds;
  if (!r.status.ok()) state.SkipWithError(r.status.message.c_str());
}

TrackingParams with(Integrator integrator) {
  TrackingParams p;
  p.integrator = integrator;
  return p;
}

}  // namespace

BENCHMARK_CAPTURE(track, rk4_trilinear, with(Integrator::rk4))->Args({100000, 2})->Args({100000, 1})->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(track, euler_trilinear, with(Integrator::euler))->Args({100000, 2})->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(track, rkf45_trilinear, with(Integrator::rkf45))->Args({100000, 2})->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(track, dipy_compatible, dipy_compatible_params())->Args({100000, 2})->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
