// The reduced surface (mol/surface/reduced_surface.hpp): full builds of GroEL-GroES (1AON, 58,870
// atoms; target < 0.25 s on 2 cores, half the SES's 0.5 s) and crambin, the per-frame update on
// the adk trajectory and on TEM-1's protein (target < 25 ms per frame, half the SES's 50 ms).
//   ninja -C build bench_mol_surface && ./build/bench/bench_mol_surface
#include <benchmark/benchmark.h>

#include "tessera/io/mol/structure.hpp"
#include "tessera/io/mol/xyzr.hpp"
#include "tessera/io/traj/open_trajectory.hpp"
#include "tessera/mol/surface/reduced_surface.hpp"

using namespace tessera;

namespace {
std::string data(const char* rel) { return std::string(TESSERA_SHARED_DATA_DIR) + "/" + rel; }

std::vector<glm::dvec4> spheres(const mol::Molecule& m, const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& keep) {
  std::vector<glm::dvec4> out;
  out.reserve(keep.size());
  for (auto i : keep) out.emplace_back(glm::dvec3(positions[i]), double(m.radius[i]));
  return out;
}

std::vector<std::uint32_t> all_atoms(const mol::Molecule& m) {
  std::vector<std::uint32_t> k(m.atom_count());
  for (std::uint32_t i = 0; i < k.size(); ++i) k[i] = i;
  return k;
}

const std::vector<glm::dvec4>& groel() {
  static std::vector<glm::dvec4> a = [] {
    io::StructureReadParams p;
    p.detect_bonds = false;
    p.compute_secondary = false;
    const auto m = io::read_structure(data("mol/pdb/1aon.pdb.gz"), p);
    return spheres(m, m.positions, all_atoms(m));
  }();
  return a;
}

// The frames of a trajectory as sphere lists, read once.
struct Trajectory {
  std::vector<std::vector<glm::dvec4>> frames;
};

Trajectory load(const char* topology, const char* traj, bool protein_only, std::size_t max_frames) {
  io::StructureReadParams p;
  p.detect_bonds = false;
  p.compute_secondary = false;
  const auto m = io::read_structure(data(topology), p);
  std::vector<std::uint32_t> keep;
  for (std::uint32_t i = 0; i < m.atom_count(); ++i)
    if (!protein_only || m.classification[i] == mol::AtomClass::protein) keep.push_back(i);
  auto reader = io::open_trajectory(data(traj), m.atom_count(), {.use_index_cache = false});
  Trajectory t;
  mol::Frame f;
  for (std::size_t i = 0; i < std::min(max_frames, reader->frame_count()); ++i) {
    reader->read_frame(i, f);
    t.frames.push_back(spheres(m, f.positions, keep));
  }
  return t;
}

void update_frames(benchmark::State& s, const Trajectory& t, double threshold, int threads, double rebuild_fraction = 0.3) {
  const mol::ReducedSurfaceParams params{.max_threads = threads};
  std::size_t frames = 0;
  int rebuilt = 0, moved = 0;
  for (auto _ : s) {
    s.PauseTiming();
    mol::ReducedSurface rs = mol::build_reduced_surface(t.frames[0], params);
    s.ResumeTiming();
    for (std::size_t i = 1; i < t.frames.size(); ++i) {
      auto r = mol::update_reduced_surface(rs, t.frames[i], params, {.motion_threshold = threshold, .rebuild_fraction = rebuild_fraction});
      rebuilt += r.rebuilt;
      moved += r.moved_atoms;
      ++frames;
    }
  }
  s.counters["ms_per_frame"] = benchmark::Counter(double(frames), benchmark::Counter::kIsRate | benchmark::Counter::kInvert,
                                                  benchmark::Counter::kIs1000);
  s.counters["rebuilt"] = double(rebuilt) / double(std::max<std::size_t>(1, frames));
  s.counters["moved"] = double(moved) / double(std::max<std::size_t>(1, frames));
  s.counters["atoms"] = double(t.frames[0].size());
}
}  // namespace

static void BM_Rs1aon(benchmark::State& s) {
  const auto& a = groel();
  std::size_t faces = 0;
  for (auto _ : s) faces = mol::build_reduced_surface(a, {.max_threads = int(s.range(0))}).faces.size();
  s.counters["faces"] = double(faces);
}
BENCHMARK(BM_Rs1aon)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

static void BM_Rs1aonNoCavities(benchmark::State& s) {
  const auto& a = groel();
  for (auto _ : s) benchmark::DoNotOptimize(mol::build_reduced_surface(a, {.cavities = false, .max_threads = 2}).faces.size());
}
BENCHMARK(BM_Rs1aonNoCavities)->Unit(benchmark::kMillisecond);

static void BM_Rs1crn(benchmark::State& s) {
  const auto a = io::read_xyzr(data("mol/pdb/1crn.xyzr"));
  for (auto _ : s) benchmark::DoNotOptimize(mol::build_reduced_surface(a, {.max_threads = int(s.range(0))}).faces.size());
}
BENCHMARK(BM_Rs1crn)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

static void BM_RsUpdateAdk(benchmark::State& s) {
  static const Trajectory t = load("mol/traj/adk.psf", "mol/traj/adk_dims.dcd", false, 98);
  update_frames(s, t, s.range(0) / 100.0, 2);
}
// Threshold 0 (exact: every atom moves, so each frame is a rebuild) and 0.5 Å.
BENCHMARK(BM_RsUpdateAdk)->Arg(0)->Arg(50)->Unit(benchmark::kMillisecond);

// The piecewise path forced (rebuild_fraction 1): at 0.5 Å about half of adk's atoms move per
// frame (the DIMS frames are far apart), past the default 0.3, so the update above rebuilds.
static void BM_RsUpdatePiecewiseAdk(benchmark::State& s) {
  static const Trajectory t = load("mol/traj/adk.psf", "mol/traj/adk_dims.dcd", false, 98);
  update_frames(s, t, s.range(0) / 100.0, 2, 1.0);
}
BENCHMARK(BM_RsUpdatePiecewiseAdk)->Arg(0)->Arg(50)->Unit(benchmark::kMillisecond);

static void BM_RsUpdateTem1(benchmark::State& s) {
  static const Trajectory t = load("mol/traj/tem1/tem1_water.pqr", "mol/traj/tem1/tem1_water_40ps.xtc", true, 40);
  update_frames(s, t, s.range(0) / 100.0, 2);
}
BENCHMARK(BM_RsUpdateTem1)->Arg(0)->Arg(50)->Unit(benchmark::kMillisecond);

static void BM_RsUpdatePiecewiseTem1(benchmark::State& s) {
  static const Trajectory t = load("mol/traj/tem1/tem1_water.pqr", "mol/traj/tem1/tem1_water_40ps.xtc", true, 40);
  update_frames(s, t, s.range(0) / 100.0, 2, 1.0);
}
BENCHMARK(BM_RsUpdatePiecewiseTem1)->Arg(50)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
