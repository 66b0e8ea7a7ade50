// CGAL side of the hole-filling comparison (docs/holes_cgal.md): the holes fe::detect_holes finds
// in a deck, each filled by CGAL 5.5's Polygon_mesh_processing::triangulate_refine_and_fair_hole
// (defaults) in one Surface_mesh of the whole model, and triangulate_hole alone timed on a copy.
// --measure takes a deck some other tool filled (the original plus new shells and nodes) and
// measures its patches with the same code, so both sides are measured the same way.
//
// Per hole: time, new faces and vertices, whether fairing succeeded, minimum angle, largest edge
// ratio (longest / shortest edge of a new face), the share of new faces with minimum angle >= 30
// degrees and edge ratio <= 2 (share_in_target) and with minimum angle >= 10 degrees, continuity
// (for each loop edge the angle between the normal of the new face and the normal of the original
// element across it, orientation-independent: 0 = the patch continues the surface), and the new
// faces that intersect any other face of the model or of a patch (in mode CGAL also counted by
// PMP::self_intersections on the filled Surface_mesh, as a cross-check). Built only with
// -DTESSERA_BENCH_CGAL=ON.
//
//   bench_cgal_fill DECK [--max-holes N] [--repeat N] [--write FILLED_DECK] [--json]
//     --repeat: timed runs of each call, the fastest reported (5); --write: the deck with CGAL's
//     patches added, so that --measure on it reproduces these figures (a check of both modes)
//   bench_cgal_fill --measure ORIGINAL_DECK FILLED_DECK [--json]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "tessera/fe/holes/holes.hpp"
#include "tessera/fe/topology/topology.hpp"
#include "tessera/io/fe/fe_io.hpp"

using namespace tessera;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using V = Mesh::Vertex_index;
using F = Mesh::Face_index;
using H = Mesh::Halfedge_index;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- measuring (both modes) ----

// A corner of a face: a key that says which vertex it is (a model node index, or past the node
// count a vertex CGAL added) and its position.
struct Corner {
  std::int64_t key;
  glm::dvec3 p;
};
using Polygon = std::vector<Corner>;

// One patch as both modes hand it to the measuring code.
struct PatchInput {
  std::vector<Polygon> faces;                          // the new faces (triangles, or quads a tool made)
  std::vector<std::array<std::int64_t, 2>> loop_edges;  // consecutive nodes of the loop it closes
  std::vector<Polygon> across;                         // per loop edge: the original element on its other side (empty: none)
  std::vector<std::int32_t> across_shell;              // its shell index (-1: none)
  std::size_t new_vertices = 0;
};

struct Figures {
  std::size_t faces = 0, vertices = 0;
  double min_angle_deg = kNaN, max_edge_ratio = kNaN;
  std::size_t in_target = 0, min_angle_10 = 0;  // faces with min angle >= 30 and edge ratio <= 2; with min angle >= 10
  double continuity_sum = 0, continuity_max = kNaN;
  std::size_t continuity_edges = 0;   // loop edges measured
  std::size_t continuity_missing = 0; // loop edges with no new face or no original element on them
  std::size_t misoriented_edges = 0;  // loop edges the patch runs along in the same direction as the element across (inconsistent orientation)
  std::size_t self_intersecting = 0;  // new faces intersecting another face (filled in by self_intersections())
  std::size_t coplanar_overlap = 0;   // of those, faces overlapping a (near-)coplanar face: laid over other elements, folded onto a neighbour
  std::size_t self_intersecting_pmp = 0;  // mode CGAL only: the same from PMP::self_intersections on the filled Surface_mesh
};

glm::dvec3 newell(const Polygon& f) {
  glm::dvec3 n(0.0);
  for (std::size_t i = 0; i < f.size(); ++i) {
    const glm::dvec3 &a = f[i].p, &b = f[(i + 1) % f.size()].p;
    n += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  const double l = glm::length(n);
  return l > 0 ? n / l : n;
}

// +1 when the polygon runs a -> b, -1 when b -> a, 0 when it has no such edge.
int direction(const Polygon& f, std::int64_t a, std::int64_t b) {
  for (std::size_t i = 0; i < f.size(); ++i) {
    const auto u = f[i].key, w = f[(i + 1) % f.size()].key;
    if (u == a && w == b) return 1;
    if (u == b && w == a) return -1;
  }
  return 0;
}

// Corner angles (the project's quad convention for quads: the angles at the 4 corners in 3D) and
// longest / shortest edge.
void face_quality(const Polygon& f, double& min_angle, double& edge_ratio) {
  min_angle = 180;
  double lmin = INFINITY, lmax = 0;
  const std::size_t n = f.size();
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3 u = f[(i + 1) % n].p - f[i].p, w = f[(i + n - 1) % n].p - f[i].p;
    const double lu = glm::length(u), lw = glm::length(w);
    lmin = std::min(lmin, lu), lmax = std::max(lmax, lu);
    if (lu == 0 || lw == 0) {
      min_angle = 0;
      continue;
    }
    min_angle = std::min(min_angle, std::acos(std::clamp(glm::dot(u, w) / (lu * lw), -1.0, 1.0)) * 180 / M_PI);
  }
  edge_ratio = lmin > 0 ? lmax / lmin : INFINITY;
}

Figures measure(const PatchInput& in) {
  Figures r;
  r.faces = in.faces.size();
  r.vertices = in.new_vertices;
  for (const Polygon& f : in.faces) {
    double a = 0, e = 0;
    face_quality(f, a, e);
    r.min_angle_deg = std::isnan(r.min_angle_deg) ? a : std::min(r.min_angle_deg, a);
    r.max_edge_ratio = std::isnan(r.max_edge_ratio) ? e : std::max(r.max_edge_ratio, e);
    if (a >= 30 && e <= 2) ++r.in_target;
    if (a >= 10) ++r.min_angle_10;
  }
  for (std::size_t i = 0; i < in.loop_edges.size(); ++i) {
    const auto [a, b] = in.loop_edges[i];
    const Polygon* patch_face = nullptr;
    int dn = 0;
    for (const Polygon& f : in.faces)
      if ((dn = direction(f, a, b)) != 0) {
        patch_face = &f;
        break;
      }
    const int dorig = in.across[i].empty() ? 0 : direction(in.across[i], a, b);
    if (!patch_face || dorig == 0) {
      ++r.continuity_missing;
      continue;
    }
    glm::dvec3 nn = newell(*patch_face);
    const glm::dvec3 no = newell(in.across[i]);
    if (dn == dorig) nn = -nn, ++r.misoriented_edges;  // consistent faces run a shared edge in opposite directions
    const double deg = std::acos(std::clamp(glm::dot(nn, no), -1.0, 1.0)) * 180 / M_PI;
    r.continuity_sum += deg;
    r.continuity_max = std::isnan(r.continuity_max) ? deg : std::max(r.continuity_max, deg);
    ++r.continuity_edges;
  }
  return r;
}

// New faces (of every patch) that intersect another face: any element of the model (quads split
// along corners 0-2; T-joint elements the Surface_mesh had to leave out included) or another new
// face. A triangle soup, so that both modes test the same way; vertices at exactly the same
// position count as one (a touch at an unmerged coincident node is no intersection). The pair
// test is CGAL's for self intersections (PMP::self_intersections): no shared vertex, triangle
// against triangle; one shared vertex, each opposite edge against the other triangle; a shared
// edge, the opposite vertices coplanar with it on the same side; near-coplanar pairs by the area
// they share (below). Returns per patch the faces intersecting anything and those of them that
// overlap a near-coplanar face; degenerate (collinear) new triangles are counted in `degenerate`.
std::vector<std::array<std::size_t, 2>> self_intersections(const fe::FeModel& model, const std::vector<std::int32_t>& original_shells,
                                            const std::vector<PatchInput>& patches, std::size_t& degenerate) {
  struct Tri {
    std::array<int, 3> v;
    int patch, face;  // patch -1: a model element (face = shell)
  };
  std::vector<K::Point_3> pts;
  std::map<std::array<double, 3>, int> at;
  auto id = [&](const glm::dvec3& p) {
    auto [it, fresh] = at.try_emplace({p.x, p.y, p.z}, int(pts.size()));
    if (fresh) pts.emplace_back(p.x, p.y, p.z);
    return it->second;
  };
  std::vector<Tri> tris;
  auto add = [&](const std::vector<glm::dvec3>& c, int patch, int face) {
    std::vector<std::array<std::size_t, 3>> split{{0, 1, 2}};
    if (c.size() == 4) split.push_back({0, 2, 3});
    for (const auto& t : split) tris.push_back({{id(c[t[0]]), id(c[t[1]]), id(c[t[2]])}, patch, face});
  };
  for (auto s : original_shells) {
    std::array<std::int32_t, 4> c{};
    const int k = fe::distinct_corners(model, s, c);
    if (k < 3) continue;
    std::vector<glm::dvec3> p;
    for (int i = 0; i < k; ++i) p.push_back(model.node_position(std::size_t(c[std::size_t(i)])));
    add(p, -1, s);
  }
  for (std::size_t p = 0; p < patches.size(); ++p)
    for (std::size_t f = 0; f < patches[p].faces.size(); ++f) {
      std::vector<glm::dvec3> c;
      for (const Corner& q : patches[p].faces[f]) c.push_back(q.p);
      add(c, int(p), int(f));
    }
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;
  std::vector<Box> all, fresh;
  degenerate = 0;
  for (std::size_t i = 0; i < tris.size(); ++i) {
    const auto& t = tris[i];
    const bool collinear = t.v[0] == t.v[1] || t.v[1] == t.v[2] || t.v[0] == t.v[2] || CGAL::collinear(pts[t.v[0]], pts[t.v[1]], pts[t.v[2]]);
    if (collinear) {
      degenerate += t.patch >= 0;
      continue;
    }
    const CGAL::Bbox_3 b = pts[t.v[0]].bbox() + pts[t.v[1]].bbox() + pts[t.v[2]].bbox();
    all.emplace_back(b, i);
    if (t.patch >= 0) fresh.emplace_back(b, i);
  }
  auto crosses = [&](const Tri& a, const Tri& b) {
    int shared = 0;
    std::array<int, 3> ia{}, ib{};  // which corner of b each corner of a is (-1 none)
    for (int i = 0; i < 3; ++i) {
      ia[i] = -1;
      for (int j = 0; j < 3; ++j)
        if (a.v[i] == b.v[j]) ia[i] = j, ++shared;
    }
    const auto P = [&](int v) -> const K::Point_3& { return pts[std::size_t(v)]; };
    const K::Triangle_3 ta(P(a.v[0]), P(a.v[1]), P(a.v[2])), tb(P(b.v[0]), P(b.v[1]), P(b.v[2]));
    if (shared == 0) return CGAL::do_intersect(ta, tb);
    if (shared == 3) return true;  // the same triangle twice
    if (shared == 1) {
      int sa = 0;
      while (ia[sa] < 0) ++sa;
      const int sb = ia[sa];
      const K::Segment_3 oa(P(a.v[(sa + 1) % 3]), P(a.v[(sa + 2) % 3])), ob(P(b.v[(sb + 1) % 3]), P(b.v[(sb + 2) % 3]));
      return CGAL::do_intersect(oa, tb) || CGAL::do_intersect(ob, ta);
    }
    // a shared edge: p, q the corners opposite it
    int pa = 0;
    while (ia[pa] >= 0) ++pa;
    ib = {0, 0, 0};
    for (int i = 0; i < 3; ++i)
      if (ia[i] >= 0) ib[ia[i]] = 1;
    int qb = 0;
    while (ib[qb]) ++qb;
    const K::Point_3 &e0 = P(a.v[(pa + 1) % 3]), &e1 = P(a.v[(pa + 2) % 3]);
    const K::Point_3 &p = P(a.v[pa]), &q = P(b.v[qb]);
    return CGAL::coplanar(e0, e1, p, q) && CGAL::coplanar_orientation(e0, e1, p, q) == CGAL::POSITIVE;
  };
  // Near-coplanar pairs (each within 1e-6 of the longer edge from the other's plane: a patch laid
  // over another part's elements, a fold back onto a neighbour) are decided by the area their
  // projections onto the plane share, not by exact predicates on a tilt of 1e-10 that rounding
  // the coordinates (writing a deck) flips either way; overlap = more than 1e-6 of the smaller.
  auto coplanar_overlap = [&](const Tri& a, const Tri& b, bool& overlap) {
    std::array<glm::dvec3, 3> pa, pb;
    for (int i = 0; i < 3; ++i) {
      const auto &x = pts[std::size_t(a.v[i])], &y = pts[std::size_t(b.v[i])];
      pa[i] = {x.x(), x.y(), x.z()}, pb[i] = {y.x(), y.y(), y.z()};
    }
    const glm::dvec3 na = glm::cross(pa[1] - pa[0], pa[2] - pa[0]), nb = glm::cross(pb[1] - pb[0], pb[2] - pb[0]);
    double l = 0;
    for (int i = 0; i < 3; ++i) l = std::max({l, glm::length(pa[(i + 1) % 3] - pa[i]), glm::length(pb[(i + 1) % 3] - pb[i])});
    const double tol = 1e-6 * l, la = glm::length(na), lb = glm::length(nb);
    for (int i = 0; i < 3; ++i)
      if (std::abs(glm::dot(pb[i] - pa[0], na)) > tol * la || std::abs(glm::dot(pa[i] - pb[0], nb)) > tol * lb) return false;
    const int drop = std::abs(na.x) >= std::abs(na.y) && std::abs(na.x) >= std::abs(na.z) ? 0 : std::abs(na.y) >= std::abs(na.z) ? 1 : 2;
    auto flat = [&](const glm::dvec3& q) { return drop == 0 ? glm::dvec2(q.y, q.z) : drop == 1 ? glm::dvec2(q.z, q.x) : glm::dvec2(q.x, q.y); };
    auto cross2 = [](const glm::dvec2& u, const glm::dvec2& w) { return u.x * w.y - u.y * w.x; };
    auto area = [&](const std::vector<glm::dvec2>& poly) {
      double s2 = 0;
      for (std::size_t i = 0; i < poly.size(); ++i) s2 += cross2(poly[i], poly[(i + 1) % poly.size()]);
      return 0.5 * s2;
    };
    auto ccw = [&](const std::array<glm::dvec3, 3>& q) {
      std::vector<glm::dvec2> t{flat(q[0]), flat(q[1]), flat(q[2])};
      if (area(t) < 0) std::swap(t[1], t[2]);
      return t;
    };
    // Sutherland-Hodgman: a clipped by each edge of b (both convex, counterclockwise).
    std::vector<glm::dvec2> poly = ccw(pa);
    const std::vector<glm::dvec2> clip = ccw(pb);
    const double area_a = area(poly), area_b = area(clip);
    for (std::size_t e = 0; e < 3 && !poly.empty(); ++e) {
      const glm::dvec2 c0 = clip[e], d = clip[(e + 1) % 3] - c0;
      std::vector<glm::dvec2> next;
      for (std::size_t i = 0; i < poly.size(); ++i) {
        const glm::dvec2 &u = poly[i], &w = poly[(i + 1) % poly.size()];
        const double su = cross2(d, u - c0), sw = cross2(d, w - c0);  // > 0: inside (left of the edge)
        if (su >= 0) next.push_back(u);
        if ((su >= 0) != (sw >= 0)) next.push_back(u + (w - u) * (su / (su - sw)));
      }
      poly = std::move(next);
    }
    overlap = poly.size() >= 3 && area(poly) > 1e-6 * std::min(area_a, area_b);
    return true;
  };
  enum class Hit { none, crossing, coplanar };
  auto intersect = [&](const Tri& a, const Tri& b) {
    if (bool overlap = false; coplanar_overlap(a, b, overlap)) return overlap ? Hit::coplanar : Hit::none;
    const bool x = crosses(a, b);
    return x ? Hit::crossing : Hit::none;
  };
  std::vector<std::unordered_set<int>> hit(patches.size()), flat_hit(patches.size());
  auto callback = [&](const Box& x, const Box& y) {
    const Tri &a = tris[x.info()], &b = tris[y.info()];
    if (x.info() == y.info() || (a.patch == b.patch && a.face == b.face)) return;  // itself, the other half of its quad
    const Hit h = intersect(a, b);
    if (h == Hit::none) return;
    for (const Tri* t : {&a, &b})
      if (t->patch >= 0) {
        hit[std::size_t(t->patch)].insert(t->face);
        if (h == Hit::coplanar) flat_hit[std::size_t(t->patch)].insert(t->face);
      }
  };
  CGAL::box_intersection_d(fresh.begin(), fresh.end(), all.begin(), all.end(), callback);
  std::vector<std::array<std::size_t, 2>> count(patches.size());
  for (std::size_t p = 0; p < patches.size(); ++p) count[p] = {hit[p].size(), flat_hit[p].size()};
  return count;
}

// The element using each boundary edge (an edge of exactly one of `shells`), by edge key.
std::unordered_map<std::uint64_t, std::int32_t> boundary_shells(const fe::FeModel& m, const std::vector<std::int32_t>& shells) {
  const auto uses = fe::sorted_edge_uses(m, shells);
  std::unordered_map<std::uint64_t, std::int32_t> out;
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    if (j == i + 1) out.emplace(uses[i].key, uses[i].shell);
    i = j;
  }
  return out;
}

Polygon shell_polygon(const fe::FeModel& m, std::int32_t s) {
  std::array<std::int32_t, 4> c{};
  const int k = fe::distinct_corners(m, s, c);
  Polygon p;
  for (int i = 0; i < k; ++i) p.push_back({c[std::size_t(i)], m.node_position(std::size_t(c[std::size_t(i)]))});
  return p;
}

// Loop edges (consecutive nodes, closing) and the original element across each.
void loop_edges_of(const fe::FeModel& m, const std::vector<std::int32_t>& nodes,
                   const std::unordered_map<std::uint64_t, std::int32_t>& boundary, PatchInput& in) {
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const auto a = nodes[i], b = nodes[(i + 1) % nodes.size()];
    in.loop_edges.push_back({a, b});
    const auto it = boundary.find(fe::edge_key(a, b));
    in.across.push_back(it == boundary.end() ? Polygon{} : shell_polygon(m, it->second));
    in.across_shell.push_back(it == boundary.end() ? -1 : it->second);
  }
}

// ---- one row of the table ----

struct Row {
  int hole = -1, loop = -1, patch = -1;
  std::string loop_kind;
  std::size_t loop_nodes = 0;
  double perimeter = 0;
  bool filled = false;
  std::string reason;  // why not filled
  // CGAL mode
  double seconds = kNaN, seconds_median = kNaN, seconds_triangulate = kNaN;
  std::size_t faces_triangulate = 0;
  bool fairing_ok = false;
  std::size_t relinked = 0;  // loop nodes where the border cycles were re-paired to follow the loop
  // --measure
  std::size_t loop_edges_covered = 0;
  Figures fig;
};

double share(std::size_t n, std::size_t d) { return d ? double(n) / double(d) : kNaN; }
nlohmann::json num(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json to_json(const Row& r, bool cgal) {
  nlohmann::json j = {{"hole", r.hole},
                      {"loop", r.loop},
                      {"loop_kind", r.loop_kind},
                      {"loop_nodes", r.loop_nodes},
                      {"perimeter", r.perimeter},
                      {"filled", r.filled},
                      {"new_faces", r.fig.faces},
                      {"new_vertices", r.fig.vertices},
                      {"min_angle_deg", num(r.fig.min_angle_deg)},
                      {"max_edge_ratio", num(r.fig.max_edge_ratio)},
                      {"share_in_target", num(share(r.fig.in_target, r.fig.faces))},
                      {"share_min_angle_10", num(share(r.fig.min_angle_10, r.fig.faces))},
                      {"continuity_mean_deg", num(r.fig.continuity_edges ? r.fig.continuity_sum / double(r.fig.continuity_edges) : kNaN)},
                      {"continuity_max_deg", num(r.fig.continuity_max)},
                      {"continuity_edges", r.fig.continuity_edges},
                      {"continuity_missing_edges", r.fig.continuity_missing},
                      {"misoriented_edges", r.fig.misoriented_edges},
                      {"self_intersecting_faces", r.fig.self_intersecting},
                      {"coplanar_overlap_faces", r.fig.coplanar_overlap}};
  if (!r.reason.empty()) j["reason"] = r.reason;
  if (cgal) {
    j["self_intersecting_faces_pmp"] = r.fig.self_intersecting_pmp;
    j["seconds"] = num(r.seconds);
    j["seconds_median"] = num(r.seconds_median);
    j["fairing_ok"] = r.fairing_ok;
    j["relinked_nodes"] = r.relinked;
    j["triangulate_hole_seconds"] = num(r.seconds_triangulate);
    j["triangulate_hole_faces"] = r.faces_triangulate;
  } else {
    j["patch"] = r.patch;
    j["loop_edges_covered"] = r.loop_edges_covered;
    j["closes_loop"] = r.filled && r.loop_nodes > 0 && r.loop_edges_covered == r.loop_nodes;
  }
  return j;
}

nlohmann::json totals(const std::vector<Row>& rows, bool cgal) {
  Figures t;
  double seconds = 0, seconds_tri = 0;
  std::size_t filled = 0, failed = 0, fair_fail = 0;
  for (const Row& r : rows) {
    if (!r.filled) {
      ++failed;
      continue;
    }
    ++filled;
    if (std::isfinite(r.seconds)) seconds += r.seconds;
    if (std::isfinite(r.seconds_triangulate)) seconds_tri += r.seconds_triangulate;
    fair_fail += cgal && !r.fairing_ok;
    const Figures& f = r.fig;
    t.faces += f.faces, t.vertices += f.vertices, t.in_target += f.in_target, t.min_angle_10 += f.min_angle_10;
    if (!std::isnan(f.min_angle_deg)) t.min_angle_deg = std::isnan(t.min_angle_deg) ? f.min_angle_deg : std::min(t.min_angle_deg, f.min_angle_deg);
    if (!std::isnan(f.max_edge_ratio)) t.max_edge_ratio = std::isnan(t.max_edge_ratio) ? f.max_edge_ratio : std::max(t.max_edge_ratio, f.max_edge_ratio);
    if (!std::isnan(f.continuity_max)) t.continuity_max = std::isnan(t.continuity_max) ? f.continuity_max : std::max(t.continuity_max, f.continuity_max);
    t.continuity_sum += f.continuity_sum, t.continuity_edges += f.continuity_edges, t.continuity_missing += f.continuity_missing;
    t.misoriented_edges += f.misoriented_edges, t.self_intersecting += f.self_intersecting, t.self_intersecting_pmp += f.self_intersecting_pmp;
    t.coplanar_overlap += f.coplanar_overlap;
  }
  nlohmann::json j = {{"rows", rows.size()},
                      {"filled", filled},
                      {"not_filled", failed},
                      {"new_faces", t.faces},
                      {"new_vertices", t.vertices},
                      {"min_angle_deg", num(t.min_angle_deg)},
                      {"max_edge_ratio", num(t.max_edge_ratio)},
                      {"share_in_target", num(share(t.in_target, t.faces))},
                      {"share_min_angle_10", num(share(t.min_angle_10, t.faces))},
                      {"continuity_mean_deg", num(t.continuity_edges ? t.continuity_sum / double(t.continuity_edges) : kNaN)},
                      {"continuity_max_deg", num(t.continuity_max)},
                      {"continuity_edges", t.continuity_edges},
                      {"continuity_missing_edges", t.continuity_missing},
                      {"misoriented_edges", t.misoriented_edges},
                      {"self_intersecting_faces", t.self_intersecting},
                      {"coplanar_overlap_faces", t.coplanar_overlap}};
  if (cgal) {
    j["self_intersecting_faces_pmp"] = t.self_intersecting_pmp;
    j["seconds"] = seconds;
    j["triangulate_hole_seconds"] = seconds_tri;
    j["fairing_failures"] = fair_fail;
  }
  return j;
}

void print_table(const std::vector<Row>& rows, const nlohmann::json& tot, bool cgal) {
  std::printf("%5s %5s %5s %6s %9s %8s %6s %6s %4s %8s %9s %9s %6s %9s %9s %6s  %s\n", "hole", cgal ? "loop" : "patch", "nodes",
              "filled", cgal ? "time_ms" : "-", cgal ? "tri_ms" : "-", "faces", "verts", cgal ? "fair" : "-", "min_ang", "max_ratio",
              "in_target", "ge10", "cont_mean", "cont_max", "selfx", "note");
  auto f = [](double x, const char* fmt) {
    char b[32];
    if (std::isnan(x)) return std::string("-");
    std::snprintf(b, sizeof b, fmt, x);
    return std::string(b);
  };
  for (const Row& r : rows) {
    const double cm = r.fig.continuity_edges ? r.fig.continuity_sum / double(r.fig.continuity_edges) : kNaN;
    std::string note = r.reason;
    if (!cgal && r.loop >= 0 && r.loop_kind != "hole") note += (note.empty() ? "" : "; ") + std::string("closes a loop of kind ") + r.loop_kind;
    if (!cgal && r.loop >= 0 && r.loop_edges_covered < r.loop_nodes)
      note += (note.empty() ? "" : "; ") + std::to_string(r.loop_edges_covered) + "/" + std::to_string(r.loop_nodes) + " loop edges covered";
    if (r.fig.coplanar_overlap) note += (note.empty() ? "" : "; ") + std::to_string(r.fig.coplanar_overlap) + " of them overlap coplanar faces";
    if (cgal && r.relinked) note += (note.empty() ? "" : "; ") + std::to_string(r.relinked) + " border nodes relinked";
    if (!cgal && r.fig.misoriented_edges) note += (note.empty() ? "" : "; ") + std::to_string(r.fig.misoriented_edges) + " loop edges misoriented";
    std::printf("%5d %5d %5zu %6s %9s %8s %6zu %6zu %4s %8s %9s %9s %6s %9s %9s %6zu  %s\n", r.hole, cgal ? r.loop : r.patch, r.loop_nodes,
                r.filled ? (cgal || r.loop_edges_covered == r.loop_nodes ? "yes" : "part") : "no", f(1e3 * r.seconds, "%.2f").c_str(), f(1e3 * r.seconds_triangulate, "%.2f").c_str(), r.fig.faces,
                r.fig.vertices, cgal ? (r.filled ? (r.fairing_ok ? "ok" : "FAIL") : "-") : "-", f(r.fig.min_angle_deg, "%.2f").c_str(),
                f(r.fig.max_edge_ratio, "%.3f").c_str(), f(share(r.fig.in_target, r.fig.faces), "%.3f").c_str(),
                f(share(r.fig.min_angle_10, r.fig.faces), "%.3f").c_str(), f(cm, "%.2f").c_str(), f(r.fig.continuity_max, "%.2f").c_str(),
                r.fig.self_intersecting, note.c_str());
  }
  auto g = [&](const char* k, const char* fmt) { return tot[k].is_null() ? std::string("-") : f(tot[k].get<double>(), fmt); };
  std::printf("total: %zu filled, %zu not filled", tot["filled"].get<std::size_t>(), tot["not_filled"].get<std::size_t>());
  if (cgal)
    std::printf(", %.4f s (triangulate_hole alone %.4f s), fairing failed %zu, self-intersecting faces by PMP::self_intersections %zu",
                tot["seconds"].get<double>(), tot["triangulate_hole_seconds"].get<double>(), tot["fairing_failures"].get<std::size_t>(),
                tot["self_intersecting_faces_pmp"].get<std::size_t>());
  std::printf(", +%zu faces +%zu vertices, min angle %s deg, max edge ratio %s, share_in_target %s, share >= 10 deg %s, continuity mean %s max %s deg, self-intersecting faces %zu (%zu overlapping coplanar faces)\n",
              tot["new_faces"].get<std::size_t>(), tot["new_vertices"].get<std::size_t>(), g("min_angle_deg", "%.2f").c_str(),
              g("max_edge_ratio", "%.3f").c_str(), g("share_in_target", "%.3f").c_str(), g("share_min_angle_10", "%.3f").c_str(),
              g("continuity_mean_deg", "%.2f").c_str(), g("continuity_max_deg", "%.2f").c_str(), tot["self_intersecting_faces"].get<std::size_t>(),
              tot["coplanar_overlap_faces"].get<std::size_t>());
}

// ---- mode CGAL: one Surface_mesh of the whole model ----

struct ModelMesh {
  Mesh mesh;
  std::vector<V> vertex_of_node;  // null where no face uses the node
  Mesh::Property_map<V, std::int64_t> key;  // the Corner key: node index, or node_count + vertex index for vertices CGAL adds
  std::size_t shells = 0, added = 0, reoriented = 0, orientation_fallbacks = 0;
  std::size_t sheets = 0;                 // sets of shells oriented together (edge-connected across manifold edges)
  std::size_t orientation_conflicts = 0;  // manifold edges a sheet's orientation cannot satisfy (a Moebius-like sheet)
  std::size_t rim_conflicts = 0;          // sheet pairs the holes' loops want turned both ways
  std::size_t skipped_nonmanifold = 0, skipped_degenerate = 0, quads_split_13 = 0;
  std::vector<std::int64_t> skipped_ids;  // element ids of the shells left out
};

// The shells to add first: each loop edge's element, then every other shell at a loop node (a
// shell left out there would put more border edges through the node than the loop's two).
std::vector<std::int32_t> loop_shells(const fe::FeModel& m, const std::vector<const fe::BoundaryLoop*>& loops,
                                      const std::unordered_map<std::uint64_t, std::int32_t>& boundary) {
  std::vector<std::int32_t> out;
  std::vector<char> at_loop(m.node_count(), 0);
  for (const auto* l : loops)
    for (std::size_t i = 0; i < l->nodes.size(); ++i) {
      at_loop[std::size_t(l->nodes[i])] = 1;
      if (auto it = boundary.find(fe::edge_key(l->nodes[i], l->nodes[(i + 1) % l->nodes.size()])); it != boundary.end())
        out.push_back(it->second);
    }
  for (std::size_t s = 0; s < m.shell_count(); ++s) {
    const auto c = m.shell_corners(s);
    for (int i = 0; i < m.shell_corner_count(s); ++i)
      if (at_loop[std::size_t(c[std::size_t(i)])]) {
        out.push_back(std::int32_t(s));
        break;
      }
  }
  return out;
}

// The whole model in one Surface_mesh, shared nodes as shared vertices (in node order). FE decks
// need not be oriented consistently, and a halfedge mesh must be: shells are oriented breadth first
// across their manifold edges into sheets, and the sheets (which meet only at T-joints, where
// nothing ties their orientation) turned so that the elements along each hole run its loop one
// way, and so that where exactly two of a T-joint's elements are at holes those two run the edge
// opposite ways (a T-joint keeps two of its elements; those are the two it must keep). Then the
// shells go in, those at the holes (along a loop edge, then at a loop node) first so that the
// holes' borders are whole. A shell add_face refuses in its planned orientation goes in the other
// way if it can, else it is skipped and counted (a T-joint's third element). Quads go in as quads
// and are then split along corners 0-2.
ModelMesh model_mesh(const fe::FeModel& m, const std::vector<const fe::BoundaryLoop*>& loops,
                     const std::unordered_map<std::uint64_t, std::int32_t>& boundary) {
  const std::vector<std::int32_t> first = loop_shells(m, loops, boundary);
  ModelMesh mm;
  const std::size_t ns = m.shell_count();
  mm.shells = ns;
  std::vector<std::array<std::int32_t, 4>> corners(ns);
  std::vector<int> k(ns);
  for (std::size_t s = 0; s < ns; ++s) k[s] = fe::distinct_corners(m, std::int32_t(s), corners[s]);
  auto runs = [&](std::size_t s, std::int32_t a, std::int32_t b) {  // does shell s run a -> b
    for (int i = 0; i < k[s]; ++i)
      if (corners[s][std::size_t(i)] == a && corners[s][std::size_t((i + 1) % k[s])] == b) return true;
    return false;
  };
  // Orientation: breadth first over edges of exactly two shells.
  std::vector<std::vector<std::pair<std::int32_t, bool>>> adj(ns);  // neighbour, must have the opposite flip
  const auto uses = fe::sorted_edge_uses(m);
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    if (j == i + 2 && uses[i].shell != uses[i + 1].shell) {
      const auto s = uses[i].shell, t = uses[i + 1].shell;
      const bool differ = runs(std::size_t(s), uses[i].lo(), uses[i].hi()) == runs(std::size_t(t), uses[i].lo(), uses[i].hi());
      adj[std::size_t(s)].push_back({t, differ});
      adj[std::size_t(t)].push_back({s, differ});
    }
    i = j;
  }
  std::vector<signed char> flip(ns, -1);
  std::vector<std::int32_t> queue, sheet(ns, -1);
  std::int32_t sheets = 0;
  for (std::size_t seed = 0; seed < ns; ++seed) {
    if (flip[seed] >= 0) continue;
    flip[seed] = 0;
    sheet[seed] = sheets++;
    queue.assign(1, std::int32_t(seed));
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const auto s = std::size_t(queue[q]);
      for (auto [t, differ] : adj[s]) {
        const auto want = static_cast<signed char>(flip[s] ^ (differ ? 1 : 0));
        if (flip[std::size_t(t)] < 0) flip[std::size_t(t)] = want, sheet[std::size_t(t)] = sheet[s], queue.push_back(t);
        else if (flip[std::size_t(t)] != want) ++mm.orientation_conflicts;
      }
    }
  }
  mm.orientation_conflicts /= 2;  // each conflicting edge seen from both sides
  // Sheets along one hole: all to run its loop the same way (parity constraints between sheets).
  std::vector<std::vector<std::pair<std::int32_t, bool>>> sheet_adj(static_cast<std::size_t>(sheets));  // other sheet, must turn differently
  for (const auto* l : loops) {
    std::int32_t s0 = -1;
    bool r0 = false;
    for (std::size_t i = 0; i < l->nodes.size(); ++i) {
      const auto a = l->nodes[i], b = l->nodes[(i + 1) % l->nodes.size()];
      const auto it = boundary.find(fe::edge_key(a, b));
      if (it == boundary.end()) continue;
      const auto s = std::size_t(it->second);
      const bool r = runs(s, a, b) != (flip[s] == 1);
      if (s0 < 0) s0 = std::int32_t(s), r0 = r;
      else if (sheet[s] != sheet[std::size_t(s0)]) {
        sheet_adj[std::size_t(sheet[s])].push_back({sheet[std::size_t(s0)], r != r0});
        sheet_adj[std::size_t(sheet[std::size_t(s0)])].push_back({sheet[s], r != r0});
      }
    }
  }
  // A T-joint takes two of its elements: where exactly two of them are at a hole, those two, so
  // their sheets must run that edge in opposite directions.
  std::vector<char> at_hole(ns, 0);
  for (auto s : first) at_hole[std::size_t(s)] = 1;
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    std::vector<std::size_t> pick;
    for (std::size_t u = i; u < j && j - i >= 3; ++u)
      if (at_hole[std::size_t(uses[u].shell)]) pick.push_back(std::size_t(uses[u].shell));
    if (pick.size() == 2 && sheet[pick[0]] != sheet[pick[1]]) {
      const auto lo = uses[i].lo(), hi = uses[i].hi();
      const bool same = (runs(pick[0], lo, hi) != (flip[pick[0]] == 1)) == (runs(pick[1], lo, hi) != (flip[pick[1]] == 1));
      sheet_adj[std::size_t(sheet[pick[0]])].push_back({sheet[pick[1]], same});
      sheet_adj[std::size_t(sheet[pick[1]])].push_back({sheet[pick[0]], same});
    }
    i = j;
  }
  std::vector<signed char> turn(std::size_t(sheets), -1);
  for (std::int32_t seed = 0; seed < sheets; ++seed) {
    if (turn[std::size_t(seed)] >= 0) continue;
    turn[std::size_t(seed)] = 0;
    queue.assign(1, seed);
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const auto c = std::size_t(queue[q]);
      for (auto [d, differ] : sheet_adj[c]) {
        const auto want = static_cast<signed char>(turn[c] ^ (differ ? 1 : 0));
        if (turn[std::size_t(d)] < 0) turn[std::size_t(d)] = want, queue.push_back(d);
        else if (turn[std::size_t(d)] != want) ++mm.rim_conflicts;
      }
    }
  }
  mm.rim_conflicts /= 2;
  for (std::size_t s = 0; s < ns; ++s) flip[s] = static_cast<signed char>(flip[s] ^ turn[std::size_t(sheet[s])]);
  mm.sheets = std::size_t(sheets);
  mm.vertex_of_node.assign(m.node_count(), Mesh::null_vertex());
  mm.key = mm.mesh.add_property_map<V, std::int64_t>("v:key", -1).first;
  // Vertices in node order (as a mesh file read by CGAL would have them), for every node a shell uses.
  std::vector<char> used(m.node_count(), 0);
  for (std::size_t s = 0; s < ns; ++s)
    for (int i = 0; i < k[s]; ++i) used[std::size_t(corners[s][std::size_t(i)])] = 1;
  for (std::size_t n = 0; n < m.node_count(); ++n)
    if (used[n]) {
      const glm::dvec3 p = m.node_position(n);
      const V v = mm.vertex_of_node[n] = mm.mesh.add_vertex({p.x, p.y, p.z});
      mm.key[v] = std::int64_t(n);
    }
  auto vertex = [&](std::int32_t n) { return mm.vertex_of_node[std::size_t(n)]; };
  std::vector<char> done(ns, 0);
  std::vector<std::pair<F, std::size_t>> quads;
  auto add = [&](std::size_t s) {
    if (done[s]) return;
    done[s] = 1;
    const int n = k[s];
    std::array<std::int32_t, 4> c = corners[s];
    bool repeated = n < 3;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) repeated |= c[std::size_t(i)] == c[std::size_t(j)];
    if (repeated) {
      ++mm.skipped_degenerate;
      mm.skipped_ids.push_back(m.shell_id(s));
      return;
    }
    bool flipped = flip[s] == 1;
    if (flipped) std::reverse(c.begin() + 1, c.begin() + n);  // keeps corner 0, so the 0-2 diagonal
    std::vector<V> vs;
    for (int i = 0; i < n; ++i) vs.push_back(vertex(c[std::size_t(i)]));
    F f = mm.mesh.add_face(vs);
    if (f == Mesh::null_face()) {  // the faces already in disagree with the plan (it does not cross T-joints): the other way round
      std::reverse(vs.begin() + 1, vs.end());
      if ((f = mm.mesh.add_face(vs)) != Mesh::null_face()) flipped = !flipped, ++mm.orientation_fallbacks;
    }
    if (f == Mesh::null_face()) {
      ++mm.skipped_nonmanifold;
      mm.skipped_ids.push_back(m.shell_id(s));
      return;
    }
    ++mm.added;
    mm.reoriented += flipped;
    if (n == 4) quads.push_back({f, s});
  };
  for (auto s : first) add(std::size_t(s));
  for (std::size_t s = 0; s < ns; ++s) add(s);
  for (auto [f, s] : quads) {
    const V v0 = mm.vertex_of_node[std::size_t(corners[s][0])], v2 = mm.vertex_of_node[std::size_t(corners[s][2])];
    H h0, h2;
    for (H h : CGAL::halfedges_around_face(mm.mesh.halfedge(f), mm.mesh)) {
      if (mm.mesh.target(h) == v0) h0 = h;
      if (mm.mesh.target(h) == v2) h2 = h;
    }
    if (CGAL::halfedge(v0, v2, mm.mesh).second) {  // that diagonal is already an edge: split along 1-3
      h0 = mm.mesh.next(h0), h2 = mm.mesh.next(h2);
      ++mm.quads_split_13;
    }
    CGAL::Euler::split_face(h0, h2, mm.mesh);
  }
  return mm;
}

// The border halfedge of the mesh whose border cycle is exactly the loop's walk (either
// direction); empty reason on success. Where a loop node is also on another border (an element
// left out at a T-joint there leaves one), the border cycles through it may be paired the other
// way than the loop goes: the next pointers of the border halfedges at that node are swapped so
// that the cycle follows the loop (a valid halfedge structure either way; `relinked` counts them).
std::string find_border(ModelMesh& mm, const std::vector<std::int32_t>& nodes, H& out, std::size_t& relinked) {
  Mesh& mesh = mm.mesh;
  relinked = 0;
  std::vector<V> vs;
  for (auto n : nodes) {
    const V v = mm.vertex_of_node[std::size_t(n)];
    if (v == Mesh::null_vertex()) return "node " + std::to_string(n) + " of the loop is in no face of the CGAL mesh (its elements were skipped)";
    if (std::find(vs.begin(), vs.end(), v) != vs.end()) return "the loop visits node " + std::to_string(n) + " twice";
    vs.push_back(v);
  }
  const std::size_t n = vs.size();
  if (n < 3) return "loop of fewer than 3 nodes";
  // The border halfedges along the loop, all one way round.
  std::vector<H> hs(n);
  bool found = false;
  for (int way = 0; way < 2 && !found; ++way) {
    found = true;
    for (std::size_t i = 0; i < n && found; ++i) {
      const V a = vs[i], b = vs[(i + 1) % n];
      const auto [h, ok] = way == 0 ? CGAL::halfedge(a, b, mesh) : CGAL::halfedge(b, a, mesh);
      found = ok && mesh.is_border(h);
      hs[way == 0 ? i : n - 1 - i] = h;  // hs in the order the border runs
    }
  }
  if (!found) return "a loop edge is not a border edge of the CGAL mesh (an element along it was skipped, or the elements around disagree in orientation)";
  if (mesh.target(hs[0]) != vs[1]) std::rotate(hs.begin(), hs.end() - 1, hs.end());  // start on the loop's first edge (v1 -> v0)
  // Each border halfedge's next must be the following one.
  for (std::size_t i = 0; i < n; ++i) {
    const H in = hs[i], want = hs[(i + 1) % n], got = mesh.next(in);
    if (got == want) continue;
    const H other = mesh.prev(want);  // another border halfedge into the same node
    mesh.set_next(in, want);
    mesh.set_next(other, got);
    ++relinked;
  }
  std::size_t steps = 0;
  for (H g : CGAL::halfedges_around_face(hs[0], mesh)) {
    if (steps >= n || g != hs[steps]) return "the border cycle in the CGAL mesh does not follow the loop";
    ++steps;
  }
  if (steps != n) return "the border cycle in the CGAL mesh does not follow the loop";
  out = hs[0];
  return {};
}

Polygon face_polygon(const ModelMesh& mm, F f) {
  Polygon p;
  const std::int64_t nn = std::int64_t(mm.vertex_of_node.size());
  for (V v : CGAL::vertices_around_face(mm.mesh.halfedge(f), mm.mesh)) {
    const auto& q = mm.mesh.point(v);
    p.push_back({mm.key[v] >= 0 ? mm.key[v] : nn + std::int64_t(v.idx()), {q.x(), q.y(), q.z()}});
  }
  return p;
}

std::vector<std::int32_t> all_shells(const fe::FeModel& m) {
  std::vector<std::int32_t> s(m.shell_count());
  std::iota(s.begin(), s.end(), 0);
  return s;
}

// The model with the patches added (new nodes, new triangles in the part of the element across
// each patch's first loop edge), written with tessera's writer: input for --measure.
void write_filled(const fe::FeModel& model, const std::vector<PatchInput>& patches, const char* path) {
  fe::FeModel out = model;
  const auto nn = std::int64_t(model.node_count());
  std::unordered_map<std::int64_t, std::int32_t> node_of;
  for (const PatchInput& in : patches) {
    std::int32_t part = 0;
    for (auto s : in.across_shell)
      if (s >= 0) {
        part = model.shell_part(std::size_t(s));
        break;
      }
    for (const Polygon& f : in.faces) {
      fe::NewShell s;
      s.part = part;
      for (std::size_t i = 0; i < f.size() && i < 4; ++i) {
        std::int32_t n = std::int32_t(f[i].key);
        if (f[i].key >= nn) {
          auto [it, fresh] = node_of.try_emplace(f[i].key, -1);
          if (fresh) it->second = out.add_node(f[i].p);
          n = it->second;
        }
        s.corners[i] = n;
      }
      out.add_shell(s);
    }
  }
  io::write_fe_model(out, path);
}

int run_cgal(const char* deck, long max_holes, int repeat, const char* write_path, bool json) {
  const fe::FeModel model = io::read_fe_model(deck);
  const fe::HoleResult holes = fe::detect_holes(model);
  std::vector<const fe::BoundaryLoop*> hole_loops;
  std::vector<int> loop_index;
  for (std::size_t i = 0; i < holes.loops.size(); ++i)
    if (holes.loops[i].kind == fe::LoopClass::hole && (max_holes < 0 || long(hole_loops.size()) < max_holes))
      hole_loops.push_back(&holes.loops[i]), loop_index.push_back(int(i));
  const auto shells = all_shells(model);
  const auto boundary = boundary_shells(model, shells);
  ModelMesh mm = model_mesh(model, hole_loops, boundary);

  auto patch_of = mm.mesh.add_property_map<F, std::int32_t>("f:patch", -1).first;
  std::vector<Row> rows;
  std::vector<PatchInput> patches;
  std::vector<std::size_t> patch_row;
  for (std::size_t h = 0; h < hole_loops.size(); ++h) {
    const fe::BoundaryLoop& loop = *hole_loops[h];
    Row r;
    r.hole = int(h), r.loop = loop_index[h], r.loop_kind = fe::to_string(loop.kind), r.loop_nodes = loop.nodes.size(), r.perimeter = loop.perimeter;
    H border;
    r.reason = find_border(mm, loop.nodes, border, r.relinked);
    if (r.reason.empty()) {
      try {
        // Each call `repeat` times, the fastest kept (the machine is shared; first calls also pay
        // for cold caches): triangulate_hole alone always on a copy (indices are kept), the full
        // fill on copies and last on the model mesh itself, whose patch is measured.
        std::vector<double> tri, full;
        for (int k = 0; k < repeat; ++k) {
          Mesh copy = mm.mesh;
          std::vector<F> tri_faces;
          const auto t0 = std::chrono::steady_clock::now();
          PMP::triangulate_hole(copy, border, std::back_inserter(tri_faces));
          tri.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
          r.faces_triangulate = tri_faces.size();
        }
        std::vector<F> faces;
        std::vector<V> verts;
        for (int k = 0; k < repeat; ++k) {
          Mesh copy;
          if (k + 1 < repeat) copy = mm.mesh;
          Mesh& target = k + 1 < repeat ? copy : mm.mesh;
          faces.clear(), verts.clear();
          const auto t0 = std::chrono::steady_clock::now();
          const auto result = PMP::triangulate_refine_and_fair_hole(target, border, std::back_inserter(faces), std::back_inserter(verts));
          full.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
          r.fairing_ok = std::get<0>(result);
        }
        std::sort(tri.begin(), tri.end());
        std::sort(full.begin(), full.end());
        r.seconds_triangulate = tri.front(), r.seconds = full.front(), r.seconds_median = full[full.size() / 2];
        if (faces.empty()) {
          r.reason = "triangulate_refine_and_fair_hole found no triangulation (the mesh is unchanged)";
        } else {
          r.filled = true;
          PatchInput in;
          for (F f : faces) in.faces.push_back(face_polygon(mm, f)), patch_of[f] = std::int32_t(patches.size());
          in.new_vertices = verts.size();
          loop_edges_of(model, loop.nodes, boundary, in);
          patches.push_back(std::move(in));
          patch_row.push_back(rows.size());
        }
      } catch (const std::exception& e) {
        r.reason = std::string("CGAL threw: ") + e.what();
      }
    }
    rows.push_back(std::move(r));
  }
  for (std::size_t p = 0; p < patches.size(); ++p) rows[patch_row[p]].fig = measure(patches[p]);
  std::size_t degenerate = 0;
  const auto selfx = self_intersections(model, shells, patches, degenerate);
  for (std::size_t p = 0; p < patches.size(); ++p) rows[patch_row[p]].fig.self_intersecting = selfx[p][0], rows[patch_row[p]].fig.coplanar_overlap = selfx[p][1];
  // Cross-check: CGAL's own self-intersection test on the filled mesh, pairs with a new face.
  std::vector<std::pair<F, F>> pairs;
  PMP::self_intersections(mm.mesh, std::back_inserter(pairs));
  std::vector<std::unordered_set<std::uint32_t>> pmp_hit(patches.size());
  for (auto [f, g] : pairs) {
    if (f == g) continue;  // a degenerate face
    for (F x : {f, g})
      if (patch_of[x] >= 0) pmp_hit[std::size_t(patch_of[x])].insert(std::uint32_t(x.idx()));
  }
  for (std::size_t p = 0; p < patches.size(); ++p) rows[patch_row[p]].fig.self_intersecting_pmp = pmp_hit[p].size();

  if (write_path) write_filled(model, patches, write_path);
  const nlohmann::json tot = totals(rows, true);
  nlohmann::json mesh = {{"shells", mm.shells},
                         {"faces_added", mm.added},
                         {"skipped_nonmanifold", mm.skipped_nonmanifold},
                         {"skipped_degenerate", mm.skipped_degenerate},
                         {"reoriented", mm.reoriented},
                         {"orientation_conflicts", mm.orientation_conflicts},
                         {"orientation_fallbacks", mm.orientation_fallbacks},
                         {"sheets", mm.sheets},
                         {"rim_conflicts", mm.rim_conflicts},
                         {"quads_split_13", mm.quads_split_13},
                         {"skipped_shell_ids", mm.skipped_ids},
                         {"degenerate_new_triangles", degenerate}};
  if (json) {
    nlohmann::json out = {{"deck", deck}, {"mode", "cgal"}, {"holes_detected", holes.hole_count}, {"mesh", mesh}, {"holes", nlohmann::json::array()}, {"totals", tot}};
    for (const Row& r : rows) out["holes"].push_back(to_json(r, true));
    std::printf("%s\n", out.dump().c_str());
    return 0;
  }
  std::printf("%s: %d holes detected, %zu filled here; CGAL mesh: %zu shells, %zu added, %zu skipped (non-manifold or orientation), %zu skipped (degenerate), %zu reoriented, %zu orientation conflicts\n",
              deck, holes.hole_count, hole_loops.size(), mm.shells, mm.added, mm.skipped_nonmanifold, mm.skipped_degenerate, mm.reoriented,
              mm.orientation_conflicts);
  print_table(rows, tot, true);
  return 0;
}

// ---- mode --measure: the patches another tool added ----

int run_measure(const char* original_deck, const char* filled_deck, bool json) {
  const fe::FeModel orig = io::read_fe_model(original_deck);
  const fe::FeModel fill = io::read_fe_model(filled_deck);
  const fe::HoleResult holes = fe::detect_holes(orig);
  const fe::HoleResult after = fe::detect_holes(fill);

  std::vector<std::int32_t> old_shells, new_shells;
  for (std::size_t s = 0; s < fill.shell_count(); ++s) (orig.find_shell(fill.shell_id(s)) >= 0 ? old_shells : new_shells).push_back(std::int32_t(s));
  // Patches: new shells connected by edges they share.
  std::vector<std::int32_t> parent(fill.shell_count());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](std::int32_t s) {
    while (parent[std::size_t(s)] != s) s = parent[std::size_t(s)] = parent[std::size_t(parent[std::size_t(s)])];
    return s;
  };
  const auto uses = fe::sorted_edge_uses(fill, new_shells);
  for (std::size_t i = 1; i < uses.size(); ++i)
    if (uses[i].key == uses[i - 1].key) parent[std::size_t(root(uses[i].shell))] = root(uses[i - 1].shell);
  std::map<std::int32_t, std::vector<std::int32_t>> groups;
  for (auto s : new_shells) groups[root(s)].push_back(s);
  std::vector<std::unordered_set<std::uint64_t>> patch_edges;
  std::vector<std::vector<std::int32_t>> patch_shells;
  for (auto& [r, ss] : groups) {
    patch_shells.push_back(ss);
    std::unordered_set<std::uint64_t> e;
    for (const auto& u : fe::sorted_edge_uses(fill, ss)) e.insert(u.key);
    patch_edges.push_back(std::move(e));
  }
  // The original's closed loops in the filled deck's node indices; hole numbers as in mode CGAL.
  struct Loop {
    std::vector<std::int32_t> nodes;  // fill indices (-1: node missing)
    int index, hole;
  };
  std::vector<Loop> loops;
  int hole_no = 0;
  for (std::size_t i = 0; i < holes.loops.size(); ++i) {
    const auto& l = holes.loops[i];
    Loop L{{}, int(i), l.kind == fe::LoopClass::hole ? hole_no++ : -1};
    if (!l.closed) continue;
    for (auto n : l.nodes) L.nodes.push_back(fill.find_node(orig.node_id(std::size_t(n))));
    loops.push_back(std::move(L));
  }
  const auto boundary = boundary_shells(fill, old_shells);
  std::vector<Row> rows;
  std::vector<PatchInput> patches;
  std::vector<char> closed(std::size_t(hole_no), 0);
  for (std::size_t p = 0; p < patch_shells.size(); ++p) {
    // the loop most of whose edges the patch has
    int best = -1;
    std::size_t best_cover = 0;
    for (std::size_t i = 0; i < loops.size(); ++i) {
      std::size_t c = 0;
      const auto& ln = loops[i].nodes;
      for (std::size_t j = 0; j < ln.size(); ++j)
        if (ln[j] >= 0 && ln[(j + 1) % ln.size()] >= 0 && patch_edges[p].count(fe::edge_key(ln[j], ln[(j + 1) % ln.size()]))) ++c;
      if (c > best_cover || (c == best_cover && c > 0 && loops[i].hole >= 0 && loops[std::size_t(best)].hole < 0)) best = int(i), best_cover = c;
    }
    Row r;
    r.patch = int(p), r.filled = true, r.loop_edges_covered = best_cover;
    PatchInput in;
    std::unordered_set<std::int32_t> fresh;
    for (auto s : patch_shells[p]) {
      in.faces.push_back(shell_polygon(fill, s));
      for (const Corner& c : in.faces.back())
        if (orig.find_node(fill.node_id(std::size_t(c.key))) < 0) fresh.insert(std::int32_t(c.key));
    }
    in.new_vertices = fresh.size();
    if (best >= 0) {
      const Loop& L = loops[std::size_t(best)];
      const auto& ol = holes.loops[std::size_t(L.index)];
      r.hole = L.hole, r.loop = L.index, r.loop_kind = fe::to_string(ol.kind), r.loop_nodes = L.nodes.size(), r.perimeter = ol.perimeter;
      if (r.hole >= 0) closed[std::size_t(r.hole)] = 1;
      loop_edges_of(fill, L.nodes, boundary, in);
    } else {
      r.reason = "the patch closes no loop of the original";
    }
    r.fig = measure(in);
    patches.push_back(std::move(in));
    rows.push_back(std::move(r));
  }
  std::size_t degenerate = 0;
  const auto selfx = self_intersections(fill, old_shells, patches, degenerate);
  for (std::size_t p = 0; p < patches.size(); ++p) rows[p].fig.self_intersecting = selfx[p][0], rows[p].fig.coplanar_overlap = selfx[p][1];
  for (const Loop& L : loops)
    if (L.hole >= 0 && !closed[std::size_t(L.hole)]) {
      Row r;
      r.hole = L.hole, r.loop = L.index, r.loop_kind = "hole", r.loop_nodes = L.nodes.size(), r.perimeter = holes.loops[std::size_t(L.index)].perimeter;
      r.reason = "no new shell closes it";
      rows.push_back(std::move(r));
    }
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    return (a.hole < 0 ? INT32_MAX : a.hole) < (b.hole < 0 ? INT32_MAX : b.hole);
  });
  nlohmann::json tot = totals(rows, false);
  std::set<int> holes_closed;
  for (const Row& r : rows)
    if (r.filled && r.hole >= 0 && r.loop_edges_covered == r.loop_nodes) holes_closed.insert(r.hole);
  tot["holes_closed"] = holes_closed.size();
  tot["boundary_loops_after"] = after.hole_count;
  tot["new_shells"] = new_shells.size();
  tot["patches"] = patch_shells.size();
  tot["degenerate_new_triangles"] = degenerate;
  if (json) {
    nlohmann::json out = {{"original", original_deck}, {"filled", filled_deck}, {"mode", "measure"}, {"holes_detected", holes.hole_count},
                          {"holes", nlohmann::json::array()}, {"totals", tot}};
    for (const Row& r : rows) out["holes"].push_back(to_json(r, false));
    std::printf("%s\n", out.dump().c_str());
    return 0;
  }
  std::printf("%s (original %s): %zu new shells in %zu patches; the original has %d holes, the filled deck %d\n", filled_deck, original_deck,
              new_shells.size(), patch_shells.size(), holes.hole_count, after.hole_count);
  print_table(rows, tot, false);
  std::printf("boundary_loops_after: %d\n", after.hole_count);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const char* usage = "usage: bench_cgal_fill DECK [--max-holes N] [--repeat N] [--write FILLED_DECK] [--json]\n       bench_cgal_fill --measure ORIGINAL_DECK FILLED_DECK [--json]\n";
  std::vector<const char*> files;
  long max_holes = -1;
  int repeat = 5;
  const char* write_path = nullptr;
  bool json = false, measure_mode = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--max-holes") && i + 1 < argc) max_holes = std::stol(argv[++i]);
    else if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) repeat = std::max(1, std::stoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--write") && i + 1 < argc) write_path = argv[++i];
    else if (!std::strcmp(argv[i], "--json")) json = true;
    else if (!std::strcmp(argv[i], "--measure")) measure_mode = true;
    else if (argv[i][0] == '-') return std::fprintf(stderr, "bench_cgal_fill: unknown option %s\n%s", argv[i], usage), 2;
    else files.push_back(argv[i]);
  }
  if (files.size() != (measure_mode ? 2u : 1u)) return std::fprintf(stderr, "%s", usage), 2;
  try {
    return measure_mode ? run_measure(files[0], files[1], json) : run_cgal(files[0], max_holes, repeat, write_path, json);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_cgal_fill: error: %s\n", e.what());
    return 1;
  }
}
