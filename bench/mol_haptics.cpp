// Haptic surface contact (mol/haptics/proxy_contact.hpp): cost of one servo step of the
// god-object proxy on the vdW and SES surfaces of crambin (327 atoms) and TEM-1's protein
// (~4,000 atoms), the device stroking the surface along a great circle 0.3 Å inside the vdW
// surface, ~0.03-0.06 Å per step (30-60 mm/s at a 1 Å : 1 mm mapping), friction by element on.
// Target: well under 100 µs per step (the 1 kHz servo thread).
//   ninja -C build bench_mol_haptics && ./build/bench/bench_mol_haptics
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <vector>

#include "tessera/io/mol/structure.hpp"
#include "tessera/mol/haptics/proxy_contact.hpp"
#include "tessera/mol/haptics/ses_surface.hpp"
#include "tessera/mol/haptics/sphere_union_surface.hpp"

using namespace tessera;
using namespace tessera::mol::haptics;

namespace {
std::string data(const char* rel) { return std::string(TESSERA_SHARED_DATA_DIR) + "/" + rel; }

struct Protein {
  std::vector<glm::dvec4> atoms;
  std::vector<std::uint8_t> elements;
};

Protein load(const char* rel) {
  io::StructureReadParams p;
  p.detect_bonds = false;
  p.compute_secondary = false;
  const auto m = io::read_structure(data(rel), p);
  Protein out;
  for (std::size_t i = 0; i < m.atom_count(); ++i)
    if (m.classification[i] == mol::AtomClass::protein) {
      out.atoms.emplace_back(glm::dvec3(m.positions[i]), double(m.radius[i]));
      out.elements.push_back(m.element[i]);
    }
  return out;
}

const Protein& crambin() {
  static const Protein p = load("mol/pdb/1crn.pdb");
  return p;
}
const Protein& tem1() {
  static const Protein p = load("mol/traj/tem1/tem1_water.pqr");
  return p;
}

// The hand's path: a great circle round the centroid, 0.3 Å inside the vdW surface (so inside the
// SES too), one point per 0.002 rad (~0.03 Å at crambin's radius; TEM-1 is about twice as wide);
// found by marching in along each ray, not timed.
std::vector<glm::dvec3> great_circle(const Protein& protein, const glm::dvec3& centre) {
  const SphereUnionSurface vdw(protein.atoms);
  std::vector<glm::dvec3> path;
  for (int i = 0; i < 3142; ++i) {
    const double t = 0.002 * i;
    const glm::dvec3 u(std::cos(t), std::sin(t) * 0.8, std::sin(t) * 0.6);
    glm::dvec3 x = centre + 80.0 * u;
    SurfacePoint p;
    for (int k = 0; k < 800 && vdw.closest(x, 200.0, p) && p.distance > 1e-3; ++k) x -= std::max(p.distance, 1e-3) * u;
    path.push_back(x - 0.3 * u);
  }
  for (int i = int(path.size()) - 1; i >= 0; --i) path.push_back(path[i]);  // and back: no jump at the wrap
  return path;
}

void stroke(benchmark::State& state, const Protein& protein, bool ses, int iterations = HapticContactParams{}.iterations) {
  std::unique_ptr<ContactSurface> surface;
  if (ses) surface = std::make_unique<SesSurface>(protein.atoms, 1.4);
  else surface = std::make_unique<SphereUnionSurface>(protein.atoms);
  HapticContactParams params;
  params.iterations = iterations;
  ProxyContact contact(*surface, params);
  contact.set_atom_elements(protein.elements);
  glm::dvec3 centre(0.0);
  for (const auto& a : protein.atoms) centre += glm::dvec3(a);
  centre /= double(protein.atoms.size());
  const std::vector<glm::dvec3> path = great_circle(protein, centre);
  contact.reset(path[0] + 5.0 * glm::normalize(path[0] - centre));
  ContactSample s = contact.step(path[0]);
  std::size_t steps = 0, touching = 0, sticking = 0;
  double travelled = 0.0;
  // Per-step times for the tail (the servo's real budget is its slowest step). On a shared machine
  // the maximum is the scheduler's; p99.9 is the code's.
  std::vector<double> times, smooth;
  times.reserve(1 << 20);
  smooth.reserve(1 << 20);
  for (auto _ : state) {
    const glm::dvec3 before = s.proxy;
    const auto t0 = std::chrono::steady_clock::now();
    s = contact.step(path[steps % path.size()]);
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    if (times.size() < times.capacity()) times.push_back(us);
    // Where the radial ray crosses a crevice the path jumps several Å in one tick (a hand at
    // metres per second): those steps move the proxy far; the rest is the stroke proper.
    if (steps > 0 && smooth.size() < smooth.capacity() &&
        glm::length(path[steps % path.size()] - path[(steps - 1) % path.size()]) < 0.5)
      smooth.push_back(us);
    benchmark::DoNotOptimize(s.force);
    ++steps;
    touching += s.in_contact;
    sticking += s.sticking;
    travelled += glm::length(s.proxy - before);
  }
  state.counters["atoms"] = double(protein.atoms.size());
  std::sort(times.begin(), times.end());
  if (!times.empty()) {
    state.counters["p99_us"] = times[std::size_t(0.99 * double(times.size() - 1))];
    state.counters["p999_us"] = times[std::size_t(0.999 * double(times.size() - 1))];
    state.counters["max_us"] = times.back();
  }
  std::sort(smooth.begin(), smooth.end());
  if (!smooth.empty()) state.counters["smooth_p999_us"] = smooth[std::size_t(0.999 * double(smooth.size() - 1))];
  state.counters["in_contact"] = double(touching) / double(std::max<std::size_t>(1, steps));
  state.counters["sticking"] = double(sticking) / double(std::max<std::size_t>(1, steps));
  state.counters["A_per_step"] = travelled / double(std::max<std::size_t>(1, steps));
}
}  // namespace

static void BM_HapticVdwCrambin(benchmark::State& s) { stroke(s, crambin(), false); }
static void BM_HapticSesCrambin(benchmark::State& s) { stroke(s, crambin(), true); }
static void BM_HapticVdwTem1(benchmark::State& s) { stroke(s, tem1(), false); }
static void BM_HapticSesTem1(benchmark::State& s) { stroke(s, tem1(), true); }
BENCHMARK(BM_HapticVdwCrambin);
BENCHMARK(BM_HapticSesCrambin);
BENCHMARK(BM_HapticVdwTem1);
BENCHMARK(BM_HapticSesTem1);
// The same with fewer / more sliding iterations per step (default 6).
static void BM_HapticSesTem1Iterations(benchmark::State& s) { stroke(s, tem1(), true, int(s.range(0))); }
BENCHMARK(BM_HapticSesTem1Iterations)->Arg(2)->Arg(4)->Arg(12);


// One SES distance query at points along the stroke (the proxy's own queries hit the hint; these
// are spread 0.2 Å apart, so they mostly do too).
static void BM_SesQueryTem1(benchmark::State& state) {
  const SesSurface ses(tem1().atoms, 1.4);
  glm::dvec3 centre(0.0);
  for (const auto& a : tem1().atoms) centre += glm::dvec3(a);
  centre /= double(tem1().atoms.size());
  std::vector<glm::dvec3> points;
  SurfacePoint p;
  for (int i = 0; i < 64; ++i) {
    const double t = 0.05 * i;
    glm::dvec3 x = centre + glm::dvec3(std::cos(t), std::sin(t), 0.2) * 40.0;
    // walk in until within 0.5 Å of the SES
    while (!ses.closest(x, 0.5, p)) x += glm::normalize(centre - x) * 0.25;
    points.push_back(x);
  }
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ses.closest(points[k++ % points.size()], 1.0 + state.range(0) * 0.0, p));
  }
}
BENCHMARK(BM_SesQueryTem1)->Arg(0);
// Building the SES contact surface (its reduced surface and grids), once per structure or frame.
static void BM_SesBuildTem1(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(SesSurface(tem1().atoms, 1.4).candidates());
}
BENCHMARK(BM_SesBuildTem1)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
