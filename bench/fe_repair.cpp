// FE repair throughput (docs/performance.md, "FE repair"): feature detection on W1000BOstat and on
// ~1,000,000 shells (W1000 repeated 175 times side by side in memory, no deck written), and warping
// removal of W1000 with the limit lowered to 10 deg (its worst quad is 38 deg); hole detection and
// classification on the same ~1,000,000 shells.
#include <benchmark/benchmark.h>

#include <cmath>

#include "tessera/fe/features/features.hpp"
#include "tessera/fe/holes/fill_holes.hpp"
#include "tessera/fe/holes/fill_minimal.hpp"
#include "tessera/fe/holes/holes.hpp"
#include "tessera/fe/unwarp/unwarp.hpp"
#include "tessera/io/fe/fe_io.hpp"

using namespace tessera;

namespace {

const fe::FeModel& w1000() {
  static const fe::FeModel m = io::read_fe_model(std::string(TESSERA_SHARED_DATA_DIR) + "/fe/pynastran__W1000BOstat.dat");
  return m;
}

/// `copies` disjoint copies of `m` on a row of squares (node and shell ids offset per copy).
const fe::FeModel& repeated(int copies) {
  static const fe::FeModel t = [&] {
    const fe::FeModel& m = w1000();
    fe::FeModel r;
    for (std::size_t p = 0; p < m.part_count(); ++p) r.push_part(m.part(p));
    const glm::dvec3 step = 1.1 * m.bounds().size();
    const int side = int(std::ceil(std::sqrt(double(copies))));
    r.reserve(m.node_count() * copies, m.shell_count() * copies);
    for (int k = 0; k < copies; ++k) {
      const auto base = std::int32_t(r.node_count());
      const glm::dvec3 shift{step.x * (k % side), step.y * (k / side), 0.0};
      for (std::size_t n = 0; n < m.node_count(); ++n) r.push_node(std::int64_t(r.node_count()) + 1, m.node_position(n) + shift);
      for (std::size_t s = 0; s < m.shell_count(); ++s) {
        auto c = m.shell_corners(s);
        for (auto& i : c) i = i < 0 ? i : i + base;
        r.push_shell(std::int64_t(r.shell_count()) + 1, m.shell_part(s), c, m.shell_type(s));
      }
    }
    r.finish_read(nullptr);
    return r;
  }();
  return t;
}

void BM_Features_W1000(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(fe::detect_features(w1000()).line_count);
}
BENCHMARK(BM_Features_W1000)->Unit(benchmark::kMillisecond);

void BM_Features_1M(benchmark::State& state) {
  const fe::FeModel& m = repeated(175);
  state.counters["shells"] = double(m.shell_count());
  for (auto _ : state) benchmark::DoNotOptimize(fe::detect_features(m).line_count);
}
BENCHMARK(BM_Features_1M)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Holes_1M(benchmark::State& state) {
  const fe::FeModel& m = repeated(175);
  state.counters["shells"] = double(m.shell_count());
  for (auto _ : state) {
    const fe::HoleResult r = fe::detect_holes(m);
    state.counters["loops"] = double(r.loops.size());
    state.counters["holes"] = r.hole_count;
  }
}
BENCHMARK(BM_Holes_1M)->Unit(benchmark::kMillisecond)->Iterations(3);

// A ring of quads around a 100-gon hole of radius 1: the minimal-surface fill of its loop.
// A ring of quads around a 100-gon hole of radius 1: the "100-edge hole".
const fe::FeModel& ring100() {
  static const fe::FeModel m = [] {
    fe::FeModel r;
    const int part = r.push_part({.id = 1, .name = "ring"});
    constexpr int n = 100;
    for (int k = 0; k < 2; ++k)
      for (int i = 0; i < n; ++i) r.push_node(k * n + i + 1, {(1.0 + k) * std::cos(2 * M_PI * i / n), (1.0 + k) * std::sin(2 * M_PI * i / n), 0.0});
    for (int i = 0; i < n; ++i) r.push_shell(i + 1, part, {i, (i + 1) % n, n + (i + 1) % n, n + i}, "CQUAD4");
    r.finish_read(nullptr);
    return r;
  }();
  return m;
}

const fe::BoundaryLoop& ring100_hole() {
  static const fe::HoleResult h = fe::detect_holes(ring100());
  for (const auto& l : h.loops)
    if (l.kind == fe::LoopClass::hole) return l;
  return h.loops.front();
}

void BM_FillMinimal_100(benchmark::State& state) {
  for (auto _ : state) {
    const fe::FillPatch f = fe::fill_minimal(ring100(), ring100_hole());
    state.counters["triangles"] = double(f.triangles.size());
    state.counters["min_angle"] = f.min_angle_deg;
  }
}
BENCHMARK(BM_FillMinimal_100)->Unit(benchmark::kMillisecond);

// The advancing front on the same hole, the model's BVH built once (as fill_holes does).
void BM_FillFront_100(benchmark::State& state) {
  static const fe::HoleSurface surface(ring100());
  for (auto _ : state) {
    const fe::FillPatch f = fe::fill_front(ring100(), ring100_hole(), {}, &surface);
    state.counters["triangles"] = double(f.triangles.size());
    state.counters["min_angle"] = f.min_angle_deg;
    state.counters["in_target"] = f.in_target_share;
  }
}
BENCHMARK(BM_FillFront_100)->Unit(benchmark::kMillisecond);

// Every hole of W1000 (fill_holes: BVH, front, minimal fallback), as `tessera fe fill` runs it.
void BM_FillHoles_W1000(benchmark::State& state) {
  const fe::HoleResult h = fe::detect_holes(w1000());
  std::vector<fe::BoundaryLoop> holes;
  for (const auto& l : h.loops)
    if (l.kind == fe::LoopClass::hole) holes.push_back(l);
  for (auto _ : state) {
    const fe::FillResult r = fe::fill_holes(w1000(), holes);
    state.counters["filled"] = r.filled;
    state.counters["triangles"] = r.triangles;
  }
}
BENCHMARK(BM_FillHoles_W1000)->Unit(benchmark::kMillisecond);


void BM_Unwarp_W1000_10deg(benchmark::State& state) {
  for (auto _ : state) {
    const auto r = fe::unwarp(w1000(), {.warping_limit = 10});
    state.counters["moved"] = r.nodes_moved_count;
    state.counters["iterations"] = r.iteration_count;
    state.counters["left"] = r.warped_after_count;
  }
}
BENCHMARK(BM_Unwarp_W1000_10deg)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
