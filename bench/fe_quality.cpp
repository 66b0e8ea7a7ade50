// Element quality throughput (docs/performance.md, "FE quality"):
//  - read + build the model + all metrics for a ~1,000,000-element Nastran deck made by tiling
//    W1000BOstat (5,740 shells) 175 times on a grid with offset IDs; the deck (~80 MB) is written
//    once into the build tree (bench/fe_quality_tiled_1m.bdf) by the bench itself.
//  - recolour a 103k-element model by another metric (metric array -> RGBA through the ramp).
// Peak memory: VmHWM of this process after resetting it (clear_refs 5) once the deck is written,
// so it covers reading and the metrics only.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "tessera/app/mesh_document.hpp"
#include "tessera/app/picking/mesh_picking.hpp"
#include "tessera/core/camera.hpp"
#include "tessera/fe/quality/quality.hpp"
#include "tessera/fe/quality/quality_colors.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/fe/fe_io.hpp"

using namespace tessera;

namespace {

const std::filesystem::path source_deck = std::filesystem::path(TESSERA_SHARED_DATA_DIR) / "fe/pynastran__W1000BOstat.dat";

/// `copies` copies of the shells of `m` (and the nodes they use), each shifted along x and y on a
/// square grid, node and element ids offset per copy, parts shared.
fe::FeModel tile(const fe::FeModel& m, int copies) {
  fe::FeModel t;
  for (std::size_t p = 0; p < m.part_count(); ++p) t.push_part(m.part(p));
  const Bounds b = m.bounds();
  const glm::dvec3 size = b.size();
  const int side = int(std::ceil(std::sqrt(double(copies))));
  std::int64_t shell_step = 1;  // over shells only: bar/spring ids would push shell ids past 8 digits
  for (std::size_t s = 0; s < m.shell_count(); ++s) shell_step = std::max(shell_step, m.shell_id(s) + 1);
  const std::int64_t node_step = m.max_node_id() + 1;
  t.reserve(m.node_count() * copies, m.shell_count() * copies);
  for (int k = 0; k < copies; ++k) {
    const glm::dvec3 shift{1.1 * size.x * (k % side), 1.1 * size.y * (k / side), 0.0};
    const std::int32_t base = std::int32_t(t.node_count());
    for (std::size_t n = 0; n < m.node_count(); ++n) t.push_node(m.node_id(n) + k * node_step, m.node_position(n) + shift);
    for (std::size_t s = 0; s < m.shell_count(); ++s) {
      auto c = m.shell_corners(s);
      for (auto& i : c)
        if (i >= 0) i += base;
      t.push_shell(m.shell_id(s) + k * shell_step, m.shell_part(s), c, m.shell_corner_count(s) == 4 ? "CQUAD4" : "CTRIA3");
    }
  }
  return t;
}

std::filesystem::path build_dir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::temp_directory_path() : exe.parent_path();
}

/// Writes `copies` tiles of `m` as a Nastran deck: GRIDs in free field (full precision, the shift
/// would not fit 8 columns), shells in small field as in the source deck, one PSHELL per part.
void write_tiled_deck(const fe::FeModel& m, int copies, const std::filesystem::path& path) {
  const fe::FeModel t = tile(m, copies);
  std::string out = "SOL 101\nCEND\nBEGIN BULK\nMAT1,1,7.E4,,0.33\n";
  char buf[160];
  for (std::size_t p = 0; p < t.part_count(); ++p) {
    std::snprintf(buf, sizeof buf, "PSHELL,%lld,1,%g,1,,1\n", (long long)t.part(p).id, t.part(p).thickness > 0 ? t.part(p).thickness : 1.0);
    out += buf;
  }
  for (std::size_t n = 0; n < t.node_count(); ++n) {
    const glm::dvec3 x = t.node_position(n);
    std::snprintf(buf, sizeof buf, "GRID,%lld,,%.10g,%.10g,%.10g\n", (long long)t.node_id(n), x.x, x.y, x.z);
    out += buf;
  }
  for (std::size_t s = 0; s < t.shell_count(); ++s) {
    const auto c = t.shell_corners(s);
    auto id = [&](int k) { return (long long)t.node_id(std::size_t(c[k])); };
    const long long pid = t.part(std::size_t(t.shell_part(s))).id;
    if (c[3] < 0)
      std::snprintf(buf, sizeof buf, "CTRIA3  %8lld%8lld%8lld%8lld%8lld\n", (long long)t.shell_id(s), pid, id(0), id(1), id(2));
    else
      std::snprintf(buf, sizeof buf, "CQUAD4  %8lld%8lld%8lld%8lld%8lld%8lld\n", (long long)t.shell_id(s), pid, id(0), id(1),
                    id(2), id(3));
    out += buf;
  }
  out += "ENDDATA\n";
  io::write_file_atomic(path, out);
}

std::filesystem::path tiled_deck() {
  static const std::filesystem::path path = [] {
    const auto p = build_dir() / "fe_quality_tiled_1m.bdf";
    if (!std::filesystem::exists(p)) write_tiled_deck(io::read_fe_model(source_deck), 175, p);
    std::ofstream("/proc/self/clear_refs") << "5";  // restart the peak-RSS count (VmHWM)
    return p;
  }();
  return path;
}

double peak_rss_mib() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0;
}

void BM_ReadAndQuality_1M(benchmark::State& state) {
  const auto path = tiled_deck();
  std::size_t shells = 0;
  for (auto _ : state) {
    const fe::FeModel m = io::read_fe_model(path);
    const fe::QualityResult q = fe::compute_quality(m);
    shells = m.shell_count();
    benchmark::DoNotOptimize(q.hard_failing_element_count);
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(shells));
  state.counters["shells"] = double(shells);
  state.counters["peak_rss_MiB"] = peak_rss_mib();
  state.counters["deck_MiB"] = double(std::filesystem::file_size(path)) / (1024.0 * 1024.0);
}
BENCHMARK(BM_ReadAndQuality_1M)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Read_1M(benchmark::State& state) {
  const auto path = tiled_deck();
  for (auto _ : state) benchmark::DoNotOptimize(io::read_fe_model(path).shell_count());
}
BENCHMARK(BM_Read_1M)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_QualityOnly_1M(benchmark::State& state) {
  const fe::FeModel m = io::read_fe_model(tiled_deck());
  for (auto _ : state) benchmark::DoNotOptimize(fe::compute_quality(m).hard_failing_element_count);
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(m.shell_count()));
}
BENCHMARK(BM_QualityOnly_1M)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_Recolour_100k(benchmark::State& state) {
  static const fe::FeModel m = tile(io::read_fe_model(source_deck), 18);  // 103,320 shells
  static const fe::QualityResult q = fe::compute_quality(m);
  std::vector<Rgba> rgba(m.shell_count());
  int k = 0;
  for (auto _ : state) {
    const fe::Metric metric = fe::all_metrics[k++ % fe::metric_count];  // a different metric each frame
    fe::quality_colors(q.field[metric], fe::default_color_params(metric), rgba);
    benchmark::DoNotOptimize(rgba.data());
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(m.shell_count()));
  state.counters["shells"] = double(m.shell_count());
}
BENCHMARK(BM_Recolour_100k)->Unit(benchmark::kMicrosecond);

/// Box selection over the whole view of a 103k-shell model, plain vs visible only (one Embree
/// occlusion ray per candidate); arg 0 = nodes, 1 = elements.
void BM_BoxSelect_100k(benchmark::State& state) {
  static app::MeshDocument doc(std::make_shared<fe::FeModel>(tile(io::read_fe_model(source_deck), 18)));
  Camera cam;
  cam.set_view(StandardView::iso);
  cam.fit(doc.bounds());
  const glm::dmat4 vp = cam.proj(16.0 / 9.0) * cam.view();
  const std::vector<glm::dvec2> all = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  const bool elements = state.range(0) != 0, visible = state.range(1) != 0;
  app::select_in_polygon(doc, all, vp, elements, false, visible);  // builds the BVH once, outside the loop
  std::size_t n = 0;
  for (auto _ : state) n = app::select_in_polygon(doc, all, vp, elements, false, visible);
  state.counters["selected"] = double(n);
  state.counters["candidates"] = double(elements ? doc.model().shell_count() : doc.model().node_count());
}
BENCHMARK(BM_BoxSelect_100k)->ArgsProduct({{0, 1}, {0, 1}})->ArgNames({"elements", "visible"})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
