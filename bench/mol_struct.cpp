// Bond detection and DSSP on GroEL-GroES (1AON, 58,870 atoms); target < 0.5 s together.
//   ninja -C build bench_mol_struct && ./build/bench/bench_mol_struct
#include <benchmark/benchmark.h>

#include "tessera/io/mol/structure.hpp"
#include "tessera/mol/structure/bonds.hpp"
#include "tessera/mol/structure/secondary_structure.hpp"
#include "tessera/mol/selection/selection.hpp"

using namespace tessera;

namespace {
const mol::Molecule& groel() {
  static mol::Molecule m = [] {
    io::StructureReadParams p;
    p.detect_bonds = false;
    p.compute_secondary = false;
    return io::read_structure(std::string(TESSERA_SHARED_DATA_DIR) + "/mol/pdb/1aon.pdb.gz", p);
  }();
  return m;
}
}  // namespace

static void BM_Read1aon(benchmark::State& s) {
  io::StructureReadParams p;
  p.detect_bonds = false;
  p.compute_secondary = false;
  for (auto _ : s) benchmark::DoNotOptimize(io::read_structure(std::string(TESSERA_SHARED_DATA_DIR) + "/mol/pdb/1aon.pdb.gz", p));
}
BENCHMARK(BM_Read1aon)->Unit(benchmark::kMillisecond);

static void BM_Bonds1aon(benchmark::State& s) {
  mol::Molecule m = groel();
  for (auto _ : s) {
    m.bonds.clear();
    auto r = mol::detect_bonds(m);
    benchmark::DoNotOptimize(r.total);
  }
  s.counters["bonds"] = double(m.bonds.size());
}
BENCHMARK(BM_Bonds1aon)->Unit(benchmark::kMillisecond);

static void BM_Dssp1aon(benchmark::State& s) {
  const mol::Molecule& m = groel();
  std::size_t hb = 0;
  for (auto _ : s) hb = mol::compute_dssp(m).hbonds;
  s.counters["hbonds"] = double(hb);
}
BENCHMARK(BM_Dssp1aon)->Unit(benchmark::kMillisecond);

static void BM_BondsAndDssp1aon(benchmark::State& s) {
  mol::Molecule m = groel();
  for (auto _ : s) {
    m.bonds.clear();
    mol::detect_bonds(m);
    mol::assign_secondary_structure(m);
  }
}
BENCHMARK(BM_BondsAndDssp1aon)->Unit(benchmark::kMillisecond);

static void BM_SelectWithin1aon(benchmark::State& s) {
  const mol::Molecule& m = groel();
  mol::Selection sel("protein and within 6 of resname ADP");
  for (auto _ : s) benchmark::DoNotOptimize(sel.evaluate(m).size());
}
BENCHMARK(BM_SelectWithin1aon)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
