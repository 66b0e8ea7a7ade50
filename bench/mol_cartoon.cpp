// Cartoon geometry ([MOL-CARTOON]): GroEL-GroES (1AON, 8,029 residues in 21 chains) built in one
// call (topology included), target < 30 ms on 2 cores; one TEM-1 trajectory frame (263 residues)
// over a topology built once into the previous frame's storage, target < 2 ms.
//   ninja -C build bench_mol_cartoon && ./build/bench/bench_mol_cartoon
#include <benchmark/benchmark.h>

#include <string>

#include "tessera/io/mol/structure.hpp"
#include "tessera/io/traj/open_trajectory.hpp"
#include "tessera/mol/cartoon/cartoon.hpp"
#include "tessera/mol/structure/secondary_structure.hpp"
#include "tessera/mol/traj/frame.hpp"

using namespace tessera;

namespace {

std::string data(const char* rel) { return std::string(TESSERA_SHARED_DATA_DIR) + "/mol/" + rel; }

void report(benchmark::State& s, const mol::CartoonResult& r) {
  s.counters["residues"] = double(r.residues_drawn);
  s.counters["vertices"] = double(r.geometry.positions.size());
  s.counters["triangles"] = double(r.geometry.triangles.size() / 3);
}

}  // namespace

static void BM_Cartoon_1aon(benchmark::State& s) {
  io::StructureReadParams p;
  p.detect_bonds = false;
  static const mol::Molecule m = io::read_structure(data("pdb/1aon.pdb.gz"), p);  // HELIX/SHEET records
  mol::CartoonParams cp;
  cp.max_threads = int(s.range(0));
  mol::CartoonResult r;
  for (auto _ : s) {
    r = mol::build_cartoon(m, {}, {}, cp);
    benchmark::DoNotOptimize(r.geometry.positions.data());
  }
  report(s, r);
}
BENCHMARK(BM_Cartoon_1aon)->Name("BM_Cartoon/1aon")->Arg(2)->Arg(1)->ArgName("threads")->Unit(benchmark::kMillisecond);

// The same rebuilt into the previous result's storage (a layer recomputing after a change).
static void BM_Cartoon_1aon_rebuild(benchmark::State& s) {
  io::StructureReadParams p;
  p.detect_bonds = false;
  static const mol::Molecule m = io::read_structure(data("pdb/1aon.pdb.gz"), p);
  static const auto topo = mol::build_cartoon_topology(m);
  mol::CartoonParams cp;
  cp.max_threads = int(s.range(0));
  mol::CartoonResult r;
  for (auto _ : s) {
    mol::build_cartoon_into(r, m, topo, {}, {}, cp);
    benchmark::DoNotOptimize(r.geometry.positions.data());
  }
  report(s, r);
}
BENCHMARK(BM_Cartoon_1aon_rebuild)->Name("BM_Cartoon/1aon_rebuild")->Arg(2)->Arg(1)->ArgName("threads")->Unit(benchmark::kMillisecond);

static void BM_Cartoon_tem1_frame(benchmark::State& s) {
  static const mol::Molecule m = io::read_structure(data("traj/tem1/tem1_water.pqr"));
  static const auto ss = mol::compute_dssp(m).per_residue;
  static const auto topo = mol::build_cartoon_topology(m);
  auto traj = io::open_trajectory(data("traj/tem1/tem1_water_40ps.xtc"), m.atom_count(), {.use_index_cache = false});
  std::vector<mol::Frame> frames(traj->frame_count());
  for (std::size_t i = 0; i < frames.size(); ++i) traj->read_frame(i, frames[i]);
  mol::CartoonResult r;
  std::size_t i = 0;
  for (auto _ : s) {
    mol::build_cartoon_into(r, m, topo, frames[i++ % frames.size()].positions, ss);
    benchmark::DoNotOptimize(r.geometry.positions.data());
  }
  report(s, r);
  s.counters["frames"] = double(frames.size());
}
BENCHMARK(BM_Cartoon_tem1_frame)->Name("BM_Cartoon/tem1_frame")->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
