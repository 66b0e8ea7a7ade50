// build_ses (SES patches, exact area and volume) from a reduced surface built once per molecule:
// crambin (1CRN, 327 atoms) and GroEL-GroES (1AON, 58,870 atoms), on 1 and 2 threads.
// Target on 1AON: < 0.4 s on 2 threads (docs/ses.md "Performance").
//   ninja -C build bench_mol_ses && ./build/bench/bench_mol_ses
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "tessera/io/mol/structure.hpp"
#include "tessera/io/mol/xyzr.hpp"
#include "tessera/mol/surface/reduced_surface.hpp"
#include "tessera/mol/surface/ses.hpp"

using namespace tessera;

namespace {

const std::string data_dir = std::string(TESSERA_SHARED_DATA_DIR) + "/mol/pdb/";

// The RS is the input, not what is measured: built once, on all cores.
const mol::ReducedSurface& crambin() {
  static const mol::ReducedSurface rs = [] {
    const std::vector<glm::dvec4> spheres = io::read_xyzr(data_dir + "1crn.xyzr");
    return mol::build_reduced_surface(spheres);
  }();
  return rs;
}

const mol::ReducedSurface& groel() {
  static const mol::ReducedSurface rs = [] {
    io::StructureReadParams p;
    p.detect_bonds = false;
    p.compute_secondary = false;
    const mol::Molecule m = io::read_structure(data_dir + "1aon.pdb.gz", p);
    std::vector<glm::dvec4> spheres;
    spheres.reserve(m.atom_count());
    for (std::size_t i = 0; i < m.atom_count(); ++i) spheres.push_back(glm::dvec4(glm::dvec3(m.positions[i]), m.radius[i]));
    return mol::build_reduced_surface(spheres);
  }();
  return rs;
}

void run(benchmark::State& s, const mol::ReducedSurface& rs) {
  if (!rs.status.ok()) {
    s.SkipWithError(rs.status.message.c_str());
    return;
  }
  const mol::SesParams params{.max_threads = int(s.range(0))};
  double area = 0;
  for (auto _ : s) {
    const mol::SesResult r = mol::build_ses(rs, params);
    area = r.area;
    benchmark::DoNotOptimize(area);
  }
  s.counters["area"] = area;
  s.counters["faces"] = double(rs.faces.size());
}

}  // namespace

static void BM_Ses1crn(benchmark::State& s) { run(s, crambin()); }
BENCHMARK(BM_Ses1crn)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

static void BM_Ses1aon(benchmark::State& s) { run(s, groel()); }
BENCHMARK(BM_Ses1aon)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
