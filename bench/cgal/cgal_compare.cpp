// CGAL side of the relaxation comparison (docs/performance.md "Relaxation: CGAL side by side"):
// every part of a deck triangulated (quads split along corners 0-2, as the viewer draws them),
// then CGAL 5.5's Polygon_mesh_processing::tangential_relaxation and angle_and_area_smoothing,
// each on a fresh copy. Per part and method: time, minimum angle, a 10-degree angle histogram,
// the distance of the result to the original part surface measured with fe::deviation (so both
// sides of the comparison are measured the same way), and how far the constrained vertices
// (boundary and feature edges, dihedral angle above 15 degrees, as the thesis default) end up
// from their original polylines. Built only with -DTESSERA_BENCH_CGAL=ON.
//
//   bench_cgal_compare DECK [--iterations N] [--json]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/angle_and_area_smoothing.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/tangential_relaxation.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tessera/fe/deviation/deviation.hpp"
#include "tessera/io/fe/fe_io.hpp"

using namespace tessera;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using V = Mesh::Vertex_index;
using E = Mesh::Edge_index;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

struct PartMesh {
  Mesh mesh;
  fe::TriangleSurface original;  // the same triangles, for fe::deviation
};

PartMesh part_mesh(const fe::FeModel& m, std::int32_t part) {
  PartMesh pm;
  std::map<std::int32_t, V> vmap;
  auto vertex = [&](std::int32_t n) {
    auto [it, fresh] = vmap.try_emplace(n);
    if (fresh) {
      const glm::dvec3 p = m.node_position(std::size_t(n));
      it->second = pm.mesh.add_vertex({p.x, p.y, p.z});
      pm.original.positions.push_back(p);
    }
    return it->second;
  };
  for (auto s : m.part_shells(part)) {
    const auto c = m.shell_corners(std::size_t(s));
    std::vector<std::array<std::int32_t, 3>> tris{{c[0], c[1], c[2]}};
    if (m.shell_corner_count(std::size_t(s)) == 4) tris.push_back({c[0], c[2], c[3]});
    for (const auto& t : tris) {
      const V a = vertex(t[0]), b = vertex(t[1]), d = vertex(t[2]);
      if (pm.mesh.add_face(a, b, d) == Mesh::null_face()) continue;  // non-manifold: left out of this part's mesh
      for (V v : {a, b, d}) pm.original.triangles.push_back(std::uint32_t(v.idx()));
    }
  }
  pm.original.used.assign(pm.original.positions.size(), 0);
  for (auto i : pm.original.triangles) pm.original.used[i] = 1;
  return pm;
}

fe::TriangleSurface surface_of(const Mesh& mesh) {
  fe::TriangleSurface s;
  std::vector<std::uint32_t> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), 0);
  for (V v : mesh.vertices()) {
    index[v.idx()] = std::uint32_t(s.positions.size());
    const auto& p = mesh.point(v);
    s.positions.push_back({p.x(), p.y(), p.z()});
  }
  for (auto f : mesh.faces())
    for (V v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) s.triangles.push_back(index[v.idx()]);
  s.used.assign(s.positions.size(), 0);  // vertices of faces left out (non-manifold) are not measured
  for (auto i : s.triangles) s.used[i] = 1;
  return s;
}

struct Angles {
  double min_deg = 180;
  std::array<int, 18> histogram{};  // 10-degree bins
};
Angles angles(const Mesh& mesh) {
  Angles a;
  for (auto f : mesh.faces()) {
    std::array<glm::dvec3, 3> p;
    int i = 0;
    for (V v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      const auto& q = mesh.point(v);
      p[std::size_t(i++)] = {q.x(), q.y(), q.z()};
    }
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 u = p[std::size_t((k + 1) % 3)] - p[std::size_t(k)], w = p[std::size_t((k + 2) % 3)] - p[std::size_t(k)];
      const double lu = glm::length(u), lw = glm::length(w);
      if (lu == 0 || lw == 0) continue;
      const double deg = std::acos(std::clamp(glm::dot(u, w) / (lu * lw), -1.0, 1.0)) * 180 / M_PI;
      a.min_deg = std::min(a.min_deg, deg);
      a.histogram[std::size_t(std::min(17, int(deg / 10)))]++;
    }
  }
  return a;
}

double point_segment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double t = glm::dot(ab, ab) > 0 ? std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

struct Run {
  double seconds = 0;
  Angles angles;
  fe::DeviationResult dev;
  double constrained_max = 0;  // model units: constrained vertices from the original polylines
  std::size_t constrained_count = 0;
};

template <class F>
Run run(const PartMesh& pm, double crease_deg, F&& method) {
  Mesh mesh = pm.mesh;
  auto ecm = mesh.add_property_map<E, bool>("e:constrained", false).first;
  PMP::detect_sharp_edges(mesh, crease_deg, ecm);
  for (E e : mesh.edges())
    if (mesh.is_border(e)) put(ecm, e, true);
  // The original polylines: the constrained edges before the method runs.
  std::vector<std::array<glm::dvec3, 2>> lines;
  std::vector<V> constrained;
  auto vcm = mesh.add_property_map<V, bool>("v:constrained", false).first;
  for (E e : mesh.edges())
    if (get(ecm, e)) {
      const V a = mesh.source(mesh.halfedge(e)), b = mesh.target(mesh.halfedge(e));
      const auto& p = mesh.point(a);
      const auto& q = mesh.point(b);
      lines.push_back({glm::dvec3(p.x(), p.y(), p.z()), glm::dvec3(q.x(), q.y(), q.z())});
      for (V v : {a, b})
        if (!get(vcm, v)) put(vcm, v, true), constrained.push_back(v);
    }
  Run r;
  const auto t0 = std::chrono::steady_clock::now();
  method(mesh, ecm);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.angles = angles(mesh);
  fe::DeviationParams dp;
  r.dev = fe::deviation(surface_of(mesh), pm.original, dp);
  for (V v : constrained) {
    if (mesh.is_removed(v)) continue;
    const auto& p = mesh.point(v);
    double d = INFINITY;
    for (const auto& l : lines) d = std::min(d, point_segment({p.x(), p.y(), p.z()}, l[0], l[1]));
    r.constrained_max = std::max(r.constrained_max, d);
    ++r.constrained_count;
  }
  return r;
}

nlohmann::json to_json(const Run& r) {
  return {{"seconds", r.seconds},
          {"min_angle_deg", r.angles.min_deg},
          {"angle_histogram_10deg", r.angles.histogram},
          {"max_distance", r.dev.max},
          {"mean_distance", r.dev.mean},
          {"hausdorff", r.dev.hausdorff},
          {"constrained_vertices", r.constrained_count},
          {"constrained_max_distance", r.constrained_max}};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_cgal_compare DECK [--iterations N] [--json]\n");
    return 2;
  }
  unsigned iterations = 10;
  bool json = false;
  for (int i = 2; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--iterations") && i + 1 < argc) iterations = unsigned(std::stoul(argv[++i]));
    else if (!std::strcmp(argv[i], "--json")) json = true;
  }
  const double crease = 15.0;
  fe::FeModel model;
  try {
    model = io::read_fe_model(argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_cgal_compare: error: %s\n", e.what());
    return 1;
  }
  nlohmann::json out = {{"deck", argv[1]}, {"iterations", iterations}, {"crease_angle_deg", crease}, {"parts", nlohmann::json::array()}};
  if (!json)
    std::printf("%-8s %-10s %6s %9s %8s %11s %11s %11s  %s\n", "part", "method", "tris", "time_ms", "min_ang", "max_dist",
                "mean_dist", "constr_max", "angle histogram (10 deg bins)");
  for (std::size_t p = 0; p < model.part_count(); ++p) {
    const PartMesh pm = part_mesh(model, std::int32_t(p));
    if (pm.mesh.number_of_faces() < 2) continue;
    const Run before = run(pm, crease, [](Mesh&, auto&) {});
    const Run tangential = run(pm, crease, [&](Mesh& m, auto& ecm) {
      PMP::tangential_relaxation(m, CGAL::parameters::number_of_iterations(iterations).edge_is_constrained_map(ecm));
    });
    const Run smoothing = run(pm, crease, [&](Mesh& m, auto& ecm) {
      PMP::angle_and_area_smoothing(m, CGAL::parameters::number_of_iterations(iterations).edge_is_constrained_map(ecm).use_safety_constraints(true));
    });
    nlohmann::json part = {{"part_id", model.part(p).id}, {"triangles", pm.mesh.number_of_faces()}, {"input", to_json(before)},
                           {"tangential_relaxation", to_json(tangential)}, {"angle_and_area_smoothing", to_json(smoothing)}};
    out["parts"].push_back(part);
    if (json) continue;
    for (auto [name, r] : {std::pair{"input", &before}, {"tangential", &tangential}, {"angle_area", &smoothing}}) {
      std::string h;
      for (int c : r->angles.histogram) h += std::to_string(c) + " ";
      std::printf("%-8lld %-10s %6zu %9.2f %8.2f %11.4g %11.4g %11.4g  %s\n", (long long)model.part(p).id, name,
                  std::size_t(pm.mesh.number_of_faces()), 1e3 * r->seconds, r->angles.min_deg, r->dev.max, r->dev.mean,
                  r->constrained_max, h.c_str());
    }
  }
  if (json) std::printf("%s\n", out.dump().c_str());
  return 0;
}
