// OpenVDB side of the quad remeshing comparison (docs/remesh_openvdb.md, docs/performance.md
// "Remeshing: OpenVDB side by side"): one part of an FE shell deck through OpenVDB 10's
// tools::meshToLevelSet (--mode signed, narrow band of 3 voxels) or
// tools::meshToUnsignedDistanceField (--mode unsigned, the isosurface at half a voxel: a closed,
// double-sided shell round the sheet, which is what OpenVDB can make of an open surface), then
// tools::volumeToMesh (adaptivity 0: quads only). The result is measured by tessera's own
// fe::measure_remesh, the code `tessera fe remesh --json` reports with, so both tools are judged
// the same way. Voxel size default: the part's median element edge, as tessera's default.
// Volume and mesh steps are timed best of 3. Built only with -DTESSERA_BENCH_OPENVDB=ON.
//
//   bench_openvdb_remesh DECK [--part PID] [--size H] [--mode signed|unsigned] [--adaptivity A]
//                        [--threads N] [--write OUT.off] [--json]
#include <openvdb/openvdb.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/VolumeToMesh.h>
#include <tbb/global_control.h>

#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tessera/fe/remesh/remesh.hpp"
#include "tessera/fe/remesh/remesh_figures.hpp"
#include "tessera/io/fe/fe_io.hpp"

using namespace tessera;

namespace {

enum class Mode { signed_level_set, unsigned_distance };

struct Args {
  std::string deck, write;
  std::int64_t part_id = 0;  // 0: every shell of the model
  std::optional<double> size;
  Mode mode = Mode::signed_level_set;
  double adaptivity = 0;
  int threads = 0;  // 0: TBB's default (every core)
  bool json = false;
};

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr,
               "bench_openvdb_remesh: %s\nusage: bench_openvdb_remesh DECK [--part PID] [--size H] [--mode signed|unsigned] "
               "[--adaptivity A] [--threads N] [--write OUT.off] [--json]\n",
               why);
  std::exit(2);
}

Args parse_args(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(("missing value after " + s).c_str());
      return argv[++i];
    };
    if (s == "--part") a.part_id = std::stoll(value());
    else if (s == "--size") a.size = std::stod(value());
    else if (s == "--adaptivity") a.adaptivity = std::stod(value());
    else if (s == "--threads") a.threads = std::stoi(value());
    else if (s == "--write") a.write = value();
    else if (s == "--json") a.json = true;
    else if (s == "--mode") {
      const std::string m = value();
      if (m == "signed") a.mode = Mode::signed_level_set;
      else if (m == "unsigned") a.mode = Mode::unsigned_distance;
      else usage("--mode is signed or unsigned");
    } else if (s.starts_with("--")) usage(("unknown option " + s).c_str());
    else if (a.deck.empty()) a.deck = s;
    else usage("one DECK only");
  }
  if (a.deck.empty()) usage("no DECK");
  if (a.size && !(*a.size > 0)) usage("--size must be positive");
  if (a.adaptivity < 0 || a.adaptivity > 1) usage("--adaptivity is in [0, 1]");
  return a;
}

double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;  // KiB on Linux
}

// The median over the part's element edges (each node pair once), as tessera's default voxel size.
double median_edge(const fe::FeModel& model, const std::vector<std::int32_t>& shells) {
  std::vector<std::pair<std::int32_t, std::int32_t>> edges;
  for (const std::int32_t s : shells) {
    const auto c = model.shell_corners(std::size_t(s));
    const int n = model.shell_corner_count(std::size_t(s));
    for (int k = 0; k < n; ++k) edges.emplace_back(std::minmax(c[std::size_t(k)], c[std::size_t((k + 1) % n)]));
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<double> lengths;
  for (const auto& [a, b] : edges) {
    const double l = glm::length(model.node_position(std::size_t(a)) - model.node_position(std::size_t(b)));
    if (l > 0 && std::isfinite(l)) lengths.push_back(l);
  }
  if (lengths.empty()) return 0;
  std::nth_element(lengths.begin(), lengths.begin() + std::ptrdiff_t(lengths.size() / 2), lengths.end());
  return lengths[lengths.size() / 2];
}

// The part as OpenVDB's input, positions relative to `centre` (its points are single precision).
// The centre is a multiple of the voxel size, so the grid sits on the model as it would with
// world coordinates as they are (index = position / h): no sheet is put on voxels by the shift.
struct VdbInput {
  glm::dvec3 centre{0.0};
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> triangles;
  std::vector<openvdb::Vec4I> quads;
};

VdbInput vdb_input(const fe::FeModel& model, const std::vector<std::int32_t>& shells, double h) {
  VdbInput in;
  std::vector<std::int32_t> index(model.node_count(), -1);
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const std::int32_t s : shells)
    for (int k = 0; k < model.shell_corner_count(std::size_t(s)); ++k) {
      const glm::dvec3 p = model.node_position(std::size_t(model.shell_corners(std::size_t(s))[std::size_t(k)]));
      lo = glm::min(lo, p), hi = glm::max(hi, p);
    }
  in.centre = glm::round(0.5 * (lo + hi) / h) * h;
  const auto node = [&](std::int32_t n) {
    std::int32_t& i = index[std::size_t(n)];
    if (i < 0) {
      i = std::int32_t(in.points.size());
      const glm::dvec3 p = model.node_position(std::size_t(n)) - in.centre;
      in.points.emplace_back(float(p.x), float(p.y), float(p.z));
    }
    return openvdb::Index32(i);
  };
  for (const std::int32_t s : shells) {
    const auto c = model.shell_corners(std::size_t(s));
    if (model.shell_corner_count(std::size_t(s)) == 3) in.triangles.emplace_back(node(c[0]), node(c[1]), node(c[2]));
    else in.quads.emplace_back(node(c[0]), node(c[1]), node(c[2]), node(c[3]));
  }
  return in;
}

// Best of `runs` wall times of `step` (seconds).
double best_of(int runs, const std::function<void()>& step) {
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    step();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

// Connected pieces of a face mesh (faces sharing a node), and edges used by more than two faces.
struct Topology {
  int components = 0;
  int nonmanifold_edges = 0;
};

Topology topology(const fe::QuadMesh& mesh) {
  std::vector<std::int32_t> parent(mesh.nodes.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](std::int32_t v) {
    while (parent[std::size_t(v)] != v) v = parent[std::size_t(v)] = parent[std::size_t(parent[std::size_t(v)])];
    return v;
  };
  std::map<std::pair<std::int32_t, std::int32_t>, int> uses;
  std::vector<char> used(mesh.nodes.size(), 0);
  for (const auto& f : mesh.faces) {
    const int n = f[3] < 0 ? 3 : 4;
    for (int k = 0; k < n; ++k) {
      const std::int32_t a = f[std::size_t(k)], b = f[std::size_t((k + 1) % n)];
      used[std::size_t(a)] = 1;
      parent[std::size_t(root(a))] = root(b);
      ++uses[std::minmax(a, b)];
    }
  }
  Topology t;
  for (std::size_t v = 0; v < mesh.nodes.size(); ++v)
    if (used[v] && root(std::int32_t(v)) == std::int32_t(v)) ++t.components;
  for (const auto& [e, n] : uses) t.nonmanifold_edges += n > 2;
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse_args(argc, argv);
  std::unique_ptr<tbb::global_control> threads;
  if (args.threads > 0) threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, args.threads);
  try {
    openvdb::initialize();
    const auto t_read = std::chrono::steady_clock::now();
    io::FeReadResult read = io::read_fe_file(args.deck);
    for (const auto& w : read.warnings) std::cerr << "bench_openvdb_remesh: warning: " << w << "\n";
    const double read_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_read).count();
    const fe::FeModel& model = read.model;
    std::vector<std::int32_t> shells;
    if (args.part_id) {
      const std::int32_t p = model.find_part(args.part_id);
      if (p < 0) throw std::runtime_error(args.deck + ": no part with PID " + std::to_string(args.part_id));
      shells = model.part_shells(p);
    } else {
      for (std::size_t s = 0; s < model.shell_count(); ++s) shells.push_back(std::int32_t(s));
    }
    if (shells.empty()) throw std::runtime_error(args.deck + ": no shells to remesh");

    const double h = args.size ? *args.size : median_edge(model, shells);
    if (!(h > 0)) throw std::runtime_error(args.deck + ": every element edge has zero length; give --size");
    const VdbInput in = vdb_input(model, shells, h);
    const openvdb::math::Transform::Ptr xform = openvdb::math::Transform::createLinearTransform(h);

    // Volume (best of 3): a narrow-band level set of 3 voxels either side, or an unsigned
    // distance field of as many voxels, whose isosurface at half a voxel is meshed.
    constexpr float band = 3.0f;
    const bool is_signed = args.mode == Mode::signed_level_set;
    const double isovalue = is_signed ? 0.0 : 0.5 * h;  // grid values are world distances
    openvdb::FloatGrid::Ptr grid;
    const double volume_seconds = best_of(3, [&] {
      grid = is_signed ? openvdb::tools::meshToLevelSet<openvdb::FloatGrid>(*xform, in.points, in.triangles, in.quads, band)
                       : openvdb::tools::meshToUnsignedDistanceField<openvdb::FloatGrid>(*xform, in.points, in.triangles, in.quads, band);
    });
    std::vector<openvdb::Vec3s> points;
    std::vector<openvdb::Vec3I> triangles;
    std::vector<openvdb::Vec4I> quads;
    const double mesh_seconds = best_of(3, [&] {
      points.clear(), triangles.clear(), quads.clear();
      openvdb::tools::volumeToMesh(*grid, points, triangles, quads, isovalue, args.adaptivity);
    });

    // OpenVDB's polygons as a tessera face mesh, back at the model's position.
    fe::QuadMesh mesh;
    mesh.nodes.reserve(points.size());
    for (const auto& p : points) mesh.nodes.push_back(in.centre + glm::dvec3(p.x(), p.y(), p.z()));
    for (const auto& q : quads) mesh.faces.push_back({std::int32_t(q[0]), std::int32_t(q[1]), std::int32_t(q[2]), std::int32_t(q[3])});
    for (const auto& t : triangles) mesh.faces.push_back({std::int32_t(t[0]), std::int32_t(t[1]), std::int32_t(t[2]), -1});

    const auto t_measure = std::chrono::steady_clock::now();
    const fe::RemeshFigures f = fe::measure_remesh(mesh, model, shells);
    const Topology topo = topology(mesh);
    const double measure_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_measure).count();
    // Undefined where either side has no boundary (measure_remesh then says 0).
    const std::size_t input_boundary_edges = fe::part_boundary_segments(model, shells).size();
    const bool boundary_defined = f.boundary_edges > 0 && input_boundary_edges > 0;
    if (!args.write.empty()) io::write_fe_model(fe::quad_mesh_model(mesh), args.write, io::fe_format_from_extension(args.write));

    // Active voxels on the inner side of the isovalue: none for a sheet whose level set came out all exterior.
    long long inside_voxels = 0;
    for (auto v = grid->cbeginValueOn(); v; ++v) inside_voxels += *v < isovalue;
    const int total = f.quads + f.trias;
    const nlohmann::json hausdorff = mesh.faces.empty() ? nlohmann::json(nullptr)
                                                        : nlohmann::json{f.hausdorff_to_original, f.hausdorff_from_original};
    const double grid_mib = double(grid->memUsage()) / (1024.0 * 1024.0);
    const char* mode = is_signed ? "signed" : "unsigned";
    if (args.json) {
      nlohmann::json j{{"tool", "openvdb"},
                       {"openvdb_version", OPENVDB_LIBRARY_VERSION_STRING},
                       {"file", args.deck},
                       {"part", args.part_id},
                       {"mode", mode},
                       {"input_shells", shells.size()},
                       {"input_boundary_edges", input_boundary_edges},
                       {"quads", f.quads},
                       {"trias", f.trias},
                       {"quad_share", total ? double(f.quads) / total : 0.0},
                       {"min_angle", f.min_angle_deg},
                       {"max_angle", f.max_angle_deg},
                       {"max_warping", f.max_warping_deg},
                       {"hausdorff", hausdorff},
                       {"boundary_distance", boundary_defined ? nlohmann::json(f.boundary_distance) : nlohmann::json(nullptr)},
                       {"out_of_range", f.out_of_range},
                       {"angle_histogram", f.angle_histogram},
                       {"boundary_edges", f.boundary_edges},
                       {"components", topo.components},
                       {"nonmanifold_edges", topo.nonmanifold_edges},
                       {"voxel_size", h},
                       {"isovalue", isovalue},
                       {"adaptivity", args.adaptivity},
                       {"valid_voxels", grid->activeVoxelCount()},
                       {"inside_voxels", inside_voxels},
                       {"memory_mib", grid_mib},
                       {"leaf_nodes", grid->tree().leafCount()},  // 8^3 voxels each; the rest of memory_mib is the tree's upper nodes
                       {"peak_rss_mib", peak_rss_mib()},
                       {"threads", args.threads},
                       {"volume_seconds", volume_seconds},
                       {"mesh_seconds", mesh_seconds},
                       {"remesh_seconds", volume_seconds + mesh_seconds},
                       {"measure_seconds", measure_seconds},
                       {"read_seconds", read_seconds}};
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    std::printf("%s part %lld (%s, voxel %.4g): %zu shells (%zu boundary edges) -> %d quads, %d triangles (%.1f%% quads), %d pieces, %d boundary edges\n",
                args.deck.c_str(), static_cast<long long>(args.part_id), mode, h, shells.size(), input_boundary_edges, f.quads, f.trias,
                total ? 100.0 * f.quads / total : 0.0, topo.components, f.boundary_edges);
    std::printf("  volume %.3f s + mesh %.3f s (best of 3); %lld active voxels (%lld inside), grid %.1f MiB, peak RSS %.1f MiB\n",
                volume_seconds, mesh_seconds, static_cast<long long>(grid->activeVoxelCount()), inside_voxels, grid_mib, peak_rss_mib());
    std::printf("  angles %.1f .. %.1f deg, warping up to %.1f deg, %d elements out of 30..150 deg\n", f.min_angle_deg,
                f.max_angle_deg, f.max_warping_deg, f.out_of_range);
    if (mesh.faces.empty()) std::printf("  Hausdorff undefined (empty mesh), boundary ");
    else std::printf("  Hausdorff %.4g (new to old) / %.4g (old to new), boundary ", f.hausdorff_to_original, f.hausdorff_from_original);
    if (boundary_defined) std::printf("within %.4g\n", f.boundary_distance);
    else std::printf("distance undefined (no boundary)\n");
    if (!args.write.empty()) std::printf("  wrote %s\n", args.write.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_openvdb_remesh: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
