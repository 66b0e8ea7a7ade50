// FE deck reading throughput (docs/performance.md, "FE model + I/O"): a ~1,000,000-shell Nastran
// deck tiled from W1000BOstat (5,740 shells x 175, ids renumbered so they fit 8 columns), written
// once into the build tree in two layouts: small-field GRIDs and free-field GRIDs. Also the
// whole-model topology and the lossless write-back of the same deck.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "tessera/fe/topology/topology.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/fe/fe_io.hpp"

using namespace tessera;

namespace {

std::filesystem::path deck(bool free_field) {
  const auto dir = std::filesystem::path(TESSERA_SHARED_DATA_DIR).parent_path().parent_path() / "main";
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  const auto p = (ec ? std::filesystem::temp_directory_path() : exe.parent_path()) /
                 (free_field ? "fe_read_tiled_1m_free.bdf" : "fe_read_tiled_1m_small.bdf");
  if (std::filesystem::exists(p)) return p;
  const fe::FeModel m = io::read_fe_model(std::filesystem::path(TESSERA_SHARED_DATA_DIR) / "fe/pynastran__W1000BOstat.dat");
  const int copies = 175, side = 14;
  const glm::dvec3 size = m.bounds().size();
  std::string out = "BEGIN BULK\n";
  char b[160];
  for (std::size_t q = 0; q < m.part_count(); ++q) {
    std::snprintf(b, sizeof b, "PSHELL  %8lld       1     1.2\n", (long long)m.part(q).id);
    out += b;
  }
  const long long nn = (long long)m.node_count(), ns = (long long)m.shell_count();
  for (int k = 0; k < copies; ++k) {
    const glm::dvec3 shift{1.1 * size.x * (k % side), 1.1 * size.y * (k / side), 0.0};
    for (std::size_t n = 0; n < m.node_count(); ++n) {
      const glm::dvec3 x = m.node_position(n) + shift;
      if (free_field) std::snprintf(b, sizeof b, "GRID,%lld,,%.9g,%.9g,%.9g\n", k * nn + (long long)n + 1, x.x, x.y, x.z);
      else std::snprintf(b, sizeof b, "GRID    %8lld        %8.2f%8.2f%8.2f\n", k * nn + (long long)n + 1, x.x, x.y, x.z);
      out += b;
    }
    for (std::size_t s = 0; s < m.shell_count(); ++s) {
      const auto c = m.shell_corners(s);
      const long long id = k * ns + (long long)s + 1, pid = m.part(m.shell_part(s)).id;
      auto g = [&](int i) { return k * nn + (long long)c[i] + 1; };
      if (c[3] < 0) std::snprintf(b, sizeof b, "CTRIA3  %8lld%8lld%8lld%8lld%8lld\n", id, pid, g(0), g(1), g(2));
      else std::snprintf(b, sizeof b, "CQUAD4  %8lld%8lld%8lld%8lld%8lld%8lld\n", id, pid, g(0), g(1), g(2), g(3));
      out += b;
    }
  }
  out += "ENDDATA\n";
  io::write_file_atomic(p, out);
  return p;
}

void BM_ReadNastran_1M_SmallField(benchmark::State& state) {
  const auto p = deck(false);
  std::size_t shells = 0;
  for (auto _ : state) shells = io::read_fe_model(p).shell_count();
  state.counters["shells"] = double(shells);
  state.counters["MiB"] = double(std::filesystem::file_size(p)) / (1 << 20);
}
BENCHMARK(BM_ReadNastran_1M_SmallField)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_ReadNastran_1M_FreeField(benchmark::State& state) {
  const auto p = deck(true);
  for (auto _ : state) benchmark::DoNotOptimize(io::read_fe_model(p).shell_count());
  state.counters["MiB"] = double(std::filesystem::file_size(p)) / (1 << 20);
}
BENCHMARK(BM_ReadNastran_1M_FreeField)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Topology_1M(benchmark::State& state) {
  const fe::FeModel m = io::read_fe_model(deck(false));
  for (auto _ : state) benchmark::DoNotOptimize(fe::analyze_topology(m).component_count);
}
BENCHMARK(BM_Topology_1M)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_WriteBack_1M(benchmark::State& state) {
  const fe::FeModel m = io::read_fe_model(deck(false));
  for (auto _ : state) benchmark::DoNotOptimize(io::format_fe_model(m, io::FeFormat::nastran).size());
}
BENCHMARK(BM_WriteBack_1M)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
