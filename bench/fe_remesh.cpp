// Quad remeshing speed (docs/performance.md, "Remeshing through a distance volume"): the issue's
// figure is a 10k-element part at the default resolution under 1 s on 2 cores. On the shark
// (10,192 triangles, one part) and the beer can's wall (2,280 quads):
//  - the whole fe::remesh_part call at the default voxel (the part's median edge): volume, dual
//    mesh, rim trim, quad adjustment, relaxation, projection and the figures;
//  - its stages alone: fe::build_distance_volume and fe::extract_dual_mesh.
// Counters: elements in and out, valid voxels, volume memory (MiB).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <string>

#include "tessera/fe/remesh/remesh.hpp"
#include "tessera/io/fe/fe_io.hpp"

using namespace tessera;

namespace {

struct Case {
  fe::FeModel model;
  std::vector<std::int32_t> shells;  // empty: every shell
};

const Case& load(const std::string& path, std::int64_t part_id) {
  static std::map<std::string, Case> cache;
  const std::string key = path + "#" + std::to_string(part_id);
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  Case c;
  c.model = io::read_fe_file(path).model;
  if (part_id)
    for (std::size_t p = 0; p < c.model.part_count(); ++p)
      if (c.model.part(p).id == part_id) c.shells = c.model.part_shells(std::int32_t(p));
  return cache.emplace(key, std::move(c)).first->second;
}

std::string shark() { return (std::filesystem::path(TESSERA_SHARED_DATA_DIR) / "fe" / "cgal__mech-holes-shark.off").string(); }
std::string beer_can() { return (std::filesystem::path(TESSERA_SOURCE_DIR) / "data" / "samples" / "beer_can_mesh.k").string(); }

void BM_Remesh(benchmark::State& state, std::string path, std::int64_t part) {
  const Case& c = load(path, part);
  fe::RemeshResult r;
  for (auto _ : state) {
    r = fe::remesh_part(c.model, c.shells);
    if (!r.status.ok()) state.SkipWithError(r.status.message.c_str());
    benchmark::DoNotOptimize(r.mesh.faces.data());
  }
  state.counters["elements_in"] = double(c.shells.empty() ? c.model.shell_count() : c.shells.size());
  state.counters["elements_out"] = double(r.quads + r.trias);
  state.counters["valid_voxels"] = double(r.valid_voxels);
  state.counters["volume_MiB"] = double(r.memory_bytes) / (1024.0 * 1024.0);
}

void BM_RemeshVolume(benchmark::State& state, std::string path, std::int64_t part) {
  const Case& c = load(path, part);
  for (auto _ : state) {
    const fe::DistanceVolumeResult v = fe::build_distance_volume(c.model, c.shells);
    if (!v.status.ok()) state.SkipWithError(v.status.message.c_str());
    benchmark::DoNotOptimize(v.volume.valid_count());
  }
}

void BM_RemeshDualMesh(benchmark::State& state, std::string path, std::int64_t part) {
  const Case& c = load(path, part);
  const fe::DistanceVolumeResult v = fe::build_distance_volume(c.model, c.shells);
  for (auto _ : state) {
    const fe::DualMeshResult d = fe::extract_dual_mesh(v.volume);
    benchmark::DoNotOptimize(d.mesh.faces.data());
  }
}

}  // namespace

BENCHMARK_CAPTURE(BM_Remesh, shark, shark(), 0)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK_CAPTURE(BM_Remesh, beer_can_wall, beer_can(), 1)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK_CAPTURE(BM_RemeshVolume, shark, shark(), 0)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK_CAPTURE(BM_RemeshDualMesh, shark, shark(), 0)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK_MAIN();
