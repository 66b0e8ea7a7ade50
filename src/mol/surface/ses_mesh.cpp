// build_ses_mesh: f = r_p − dist(x, F) on a grid, then marching tetrahedra. Contents:
//   [ARCS]    the free circle arcs from the RS-edges
//   [FIELD]   splat every candidate free point into per-point minimum distances, z-slab parallel
//   [SNAP]    each vertex onto the exact surface (one step: f is a distance to the free set)
//   [CONTOUR] six tetrahedra per cube, one vertex per crossing grid edge (shared by key)
#include "tessera/mol/surface/ses_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_map>

#include <glm/glm.hpp>

#include "tessera/core/parallel.hpp"
#include "tessera/core/spatial_grid.hpp"

namespace tessera::mol {
namespace {

constexpr double two_pi = 2 * M_PI;

// [ARCS] A free arc of the circle where two grown spheres meet: centre + R (u cos t + v sin t),
// t in [0, sweep], v = axis × u (right-handed about the axis).
struct Arc {
  glm::dvec3 center, u, v;
  double radius = 0, sweep = 0;
};

glm::dvec3 any_perpendicular(const glm::dvec3& a) {
  const glm::dvec3 t = std::abs(a.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  return glm::normalize(glm::cross(a, t));
}

std::vector<Arc> free_arcs(const ReducedSurface& rs) {
  std::vector<Arc> arcs;
  const double rp = rs.probe_radius;
  for (const auto& e : rs.edges) {
    const glm::dvec4 A = rs.atoms[e.atoms[0]], B = rs.atoms[e.atoms[1]];
    const glm::dvec3 a(A), b(B);
    const double L = glm::distance(a, b), sa = A.w + rp, sb = B.w + rp;
    if (!(L > 0)) continue;
    const glm::dvec3 axis = (b - a) / L;
    const double z = (L * L + sa * sa - sb * sb) / (2 * L), R2 = sa * sa - z * z;
    if (!(R2 > 0)) continue;
    Arc arc;
    arc.center = a + z * axis;
    arc.radius = std::sqrt(R2);
    if (e.faces[0] == rs_none) {
      arc.u = any_perpendicular(axis);
      arc.sweep = two_pi;
    } else {
      const glm::dvec3 p0 = rs.faces[e.faces[0]].probe - arc.center, p1 = rs.faces[e.faces[1]].probe - arc.center;
      const glm::dvec3 q0 = p0 - glm::dot(p0, axis) * axis;
      if (!(glm::length(q0) > 0)) continue;
      arc.u = glm::normalize(q0);
      const glm::dvec3 v = glm::cross(axis, arc.u);
      double t = std::atan2(glm::dot(p1, v), glm::dot(p1, arc.u));
      if (t < 0) t += two_pi;
      if (!(t > 1e-12)) continue;  // both faces at one probe (degenerate input): the probe is a candidate already
      arc.sweep = t;
    }
    arc.v = glm::cross(axis, arc.u);
    arcs.push_back(arc);
  }
  return arcs;
}

// Nearest point of the arc to x (the arc's nearer end when x's angle lies outside it).
glm::dvec3 nearest_on_arc(const Arc& c, const glm::dvec3& x) {
  const glm::dvec3 y = x - c.center;
  const double px = glm::dot(y, c.u), py = glm::dot(y, c.v);
  double t = (px == 0 && py == 0) ? 0.0 : std::atan2(py, px);
  if (t < 0) t += two_pi;
  if (t > c.sweep) t = (t - c.sweep < two_pi - t) ? c.sweep : 0.0;
  return c.center + c.radius * (std::cos(t) * c.u + std::sin(t) * c.v);
}

// [FIELD]
struct Grid {
  glm::dvec3 origin{0.0};
  double h = 0.5;
  glm::ivec3 n{0};
  std::size_t index(int i, int j, int k) const { return (std::size_t(k) * n.y + j) * n.x + i; }
  glm::dvec3 point(int i, int j, int k) const { return origin + h * glm::dvec3(i, j, k); }
  // Grid index range [lo, hi] covering [a, b] on axis d, clamped.
  void range(const glm::dvec3& a, const glm::dvec3& b, glm::ivec3& lo, glm::ivec3& hi) const {
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::max(0, int(std::ceil((a[d] - origin[d]) / h)));
      hi[d] = std::min(n[d] - 1, int(std::floor((b[d] - origin[d]) / h)));
    }
  }
};

// Calls f(i, j, k, x) for grid points of the box [a, b] whose k lies in [k0, k1).
template <class F>
void for_box(const Grid& g, const glm::dvec3& a, const glm::dvec3& b, int k0, int k1, F&& f) {
  glm::ivec3 lo, hi;
  g.range(a, b, lo, hi);
  lo.z = std::max(lo.z, k0);
  hi.z = std::min(hi.z, k1 - 1);
  for (int k = lo.z; k <= hi.z; ++k)
    for (int j = lo.y; j <= hi.y; ++j)
      for (int i = lo.x; i <= hi.x; ++i) f(i, j, k, g.point(i, j, k));
}

// What the nearest free point is chosen from: the valid atoms, each one's neighbours whose grown
// spheres meet it (for the radial push's freeness test), the free arcs; the RS-face probes.
struct Candidates {
  std::vector<std::uint32_t> atoms;
  std::vector<std::vector<std::uint32_t>> neighbours;  // parallel to atoms, rs.atoms indices
  std::vector<glm::vec3> centres;                      // parallel to atoms
  std::vector<Arc> arcs;
  double max_grown = 0;
};

Candidates candidates(const ReducedSurface& rs, int threads) {
  Candidates c;
  const double rp = rs.probe_radius;
  for (std::uint32_t i = 0; i < rs.atoms.size(); ++i) {
    const glm::dvec4& a = rs.atoms[i];
    if (a.w > 0 && std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z)) c.atoms.push_back(i), c.max_grown = std::max(c.max_grown, a.w + rp);
  }
  for (auto i : c.atoms) c.centres.emplace_back(glm::dvec3(rs.atoms[i]));
  const SpatialGrid near(c.centres, float(2 * c.max_grown));
  c.neighbours.resize(c.atoms.size());
  parallel_chunks(c.atoms.size(), 64, std::size_t(std::max(0, threads)), [&](std::size_t b, std::size_t e) {
    for (std::size_t k = b; k < e; ++k) {
      const glm::dvec4& A = rs.atoms[c.atoms[k]];
      near.for_each_within(c.centres[k], float(A.w + rp + c.max_grown) * 1.0001f, [&](std::uint32_t m, float) {
        const glm::dvec4& B = rs.atoms[c.atoms[m]];
        if (m != k && glm::distance(glm::dvec3(A), glm::dvec3(B)) < A.w + B.w + 2 * rp) c.neighbours[k].push_back(c.atoms[m]);
      });
    }
  });
  c.arcs = free_arcs(rs);
  return c;
}

// The radial push of x onto atom k's grown sphere when it is free and x lies inside that sphere.
bool radial_push(const ReducedSurface& rs, const Candidates& c, std::size_t k, const glm::dvec3& x, double r, glm::dvec3& q) {
  const glm::dvec4& A = rs.atoms[c.atoms[k]];
  const glm::dvec3 ctr(A);
  const double s = A.w + rs.probe_radius;
  q = ctr + (s / r) * (x - ctr);
  for (auto o : c.neighbours[k]) {
    const glm::dvec4& B = rs.atoms[o];
    const glm::dvec3 w = q - glm::dvec3(B);
    const double sb = B.w + rs.probe_radius;
    if (glm::dot(w, w) < sb * sb * (1 - 1e-12)) return false;
  }
  return true;
}

Status field(const ReducedSurface& rs, const Candidates& cand, const Grid& g, double cut, int threads, const Progress& progress,
             std::vector<float>& f) {
  const double rp = rs.probe_radius;
  const auto& atoms = cand.atoms;
  const auto& arcs = cand.arcs;
  constexpr float inf = std::numeric_limits<float>::infinity();
  std::vector<float> dist(f.size(), inf);        // nearest free candidate found so far
  std::vector<std::uint8_t> inside(f.size(), 0);  // in some grown sphere
  const double reach = rp + cut;                  // candidates farther than this leave f clamped at −cut
  const int nz = g.n.z;
  parallel_chunks(std::size_t(nz), 2, std::size_t(std::max(0, threads)), [&](std::size_t zb, std::size_t ze) {
    const int k0 = int(zb), k1 = int(ze);
    auto take = [&](int i, int j, int k, double d) {
      float& slot = dist[g.index(i, j, k)];
      slot = std::min(slot, float(d));
    };
    for (std::size_t m = 0; m < atoms.size() && !progress.cancelled(); ++m) {
      const glm::dvec4& A = rs.atoms[atoms[m]];
      const glm::dvec3 c(A);
      const double s = A.w + rp, inner = std::max(0.0, A.w - cut);
      for_box(g, c - s, c + s, k0, k1, [&](int i, int j, int k, const glm::dvec3& x) {
        const double r = glm::distance(x, c);
        if (r >= s) return;
        inside[g.index(i, j, k)] = 1;
        if (r < inner || !(r > 0)) return;
        glm::dvec3 q;
        if (radial_push(rs, cand, m, x, r, q)) take(i, j, k, s - r);
      });
    }
    for (std::size_t m = 0; m < arcs.size() && !progress.cancelled(); ++m) {
      const Arc& arc = arcs[m];
      const glm::dvec3 axis = glm::cross(arc.u, arc.v);
      glm::dvec3 ext;
      for (int d = 0; d < 3; ++d) ext[d] = arc.radius * std::sqrt(std::max(0.0, 1 - axis[d] * axis[d])) + reach;
      for_box(g, arc.center - ext, arc.center + ext, k0, k1, [&](int i, int j, int k, const glm::dvec3& x) {
        const double d = glm::distance(x, nearest_on_arc(arc, x));
        if (d <= reach) take(i, j, k, d);
      });
    }
    for (std::size_t m = 0; m < rs.faces.size() && !progress.cancelled(); ++m) {
      const glm::dvec3 p = rs.faces[m].probe;
      for_box(g, p - reach, p + reach, k0, k1, [&](int i, int j, int k, const glm::dvec3& x) {
        const double d = glm::distance(x, p);
        if (d <= reach) take(i, j, k, d);
      });
    }
    for (int k = k0; k < k1; ++k)
      for (std::size_t id = g.index(0, 0, k), e = g.index(0, 0, k + 1); id < e; ++id)
        f[id] = inside[id] ? float(std::max(rp - double(dist[id]), -cut)) : float(rp);
  });
  progress.check();
  return Status::success();
}

// [SNAP] Moves each vertex onto the exact SES: with q the free point nearest to x (within reach), the
// surface point nearest to x is q + r_p (x − q) / |x − q| (f = r_p − |x − q| near x).
void snap(const ReducedSurface& rs, const Candidates& cand, double reach, int threads, const Progress& progress,
          std::vector<glm::dvec3>& vertices) {
  const double rp = rs.probe_radius, step = 0.5;  // arc sample spacing, Å
  const SpatialGrid atoms(cand.centres, float(cand.max_grown));
  std::vector<glm::vec3> samples, probes;
  std::vector<std::uint32_t> sample_arc;
  for (std::uint32_t a = 0; a < cand.arcs.size(); ++a) {
    const Arc& arc = cand.arcs[a];
    const int n = std::max(1, int(std::ceil(arc.sweep * arc.radius / step)));
    for (int k = 0; k <= n; ++k) {
      const double t = arc.sweep * k / n;
      samples.emplace_back(arc.center + arc.radius * (std::cos(t) * arc.u + std::sin(t) * arc.v));
      sample_arc.push_back(a);
    }
  }
  for (const auto& fc : rs.faces) probes.emplace_back(fc.probe);
  const float arc_radius = float(reach + step), face_radius = float(reach);
  const SpatialGrid arc_grid(samples, arc_radius), probe_grid(probes, face_radius);
  parallel_chunks(vertices.size(), 256, std::size_t(std::max(0, threads)), [&](std::size_t b, std::size_t e) {
    for (std::size_t v = b; v < e && !progress.cancelled(); ++v) {
      const glm::dvec3 x = vertices[v];
      double best = reach;
      glm::dvec3 bq(0.0);
      bool found = false;
      auto take = [&](const glm::dvec3& q) {
        const double d = glm::distance(x, q);
        if (d <= best) best = d, bq = q, found = true;
      };
      atoms.for_each_within(glm::vec3(x), float(cand.max_grown), [&](std::uint32_t k, float) {
        const glm::dvec4& A = rs.atoms[cand.atoms[k]];
        const double r = glm::distance(x, glm::dvec3(A));
        glm::dvec3 q;
        if (r > 0 && r < A.w + rp && radial_push(rs, cand, k, x, r, q)) take(q);
      });
      arc_grid.for_each_within(glm::vec3(x), arc_radius, [&](std::uint32_t s, float) { take(nearest_on_arc(cand.arcs[sample_arc[s]], x)); });
      probe_grid.for_each_within(glm::vec3(x), face_radius, [&](std::uint32_t p, float) { take(rs.faces[p].probe); });
      if (found && best > 0) vertices[v] = bq + (rp / best) * (x - bq);
    }
  });
  progress.check();
}

// [CONTOUR] Cube corners by bits (x = 1, y = 2, z = 4); tetrahedron t is 0, e_a, e_a + e_b, 7 for
// the axis permutation (a, b, c); its orientation is the permutation's sign.
constexpr int perms[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};

int inversions(const int* p, int n) {
  int c = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) c += p[i] > p[j];
  return c;
}

void contour(const Grid& g, const std::vector<float>& f, SesMeshResult& out, const Progress& progress) {
  std::unordered_map<std::uint64_t, std::uint32_t> vertex_of;  // grid edge key -> vertex
  auto corner = [&](int i, int j, int k, int bits) { return glm::ivec3(i + (bits & 1), j + ((bits >> 1) & 1), k + ((bits >> 2) & 1)); };
  auto value = [&](const glm::ivec3& p) { return f[g.index(p.x, p.y, p.z)]; };
  // The vertex on the grid edge between corners p (inside) and q (outside) of one cube.
  auto vertex = [&](const glm::ivec3& p, const glm::ivec3& q) -> std::uint32_t {
    const bool fwd = q.x >= p.x && q.y >= p.y && q.z >= p.z;
    const glm::ivec3 lo = fwd ? p : q, hi = fwd ? q : p, d = hi - lo;
    const std::uint64_t key = std::uint64_t(g.index(lo.x, lo.y, lo.z)) * 7 + std::uint64_t(d.x + 2 * d.y + 4 * d.z - 1);
    auto [it, fresh] = vertex_of.try_emplace(key, std::uint32_t(out.vertices.size()));
    if (fresh) {
      const double fp = value(p), fq = value(q), t = fp / (fp - fq);
      out.vertices.push_back(glm::mix(g.point(p.x, p.y, p.z), g.point(q.x, q.y, q.z), t));
    }
    return it->second;
  };
  auto tri = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) { out.triangles.push_back({a, b, c}); };
  for (int k = 0; k + 1 < g.n.z; ++k) {
    progress.check();
    for (int j = 0; j + 1 < g.n.y; ++j)
      for (int i = 0; i + 1 < g.n.x; ++i) {
        int mask = 0;
        for (int b = 0; b < 8; ++b) mask |= (value(corner(i, j, k, b)) < 0) << b;
        if (mask == 0 || mask == 255) continue;
        for (const auto& pm : perms) {
          const int bits[4] = {0, 1 << pm[0], (1 << pm[0]) | (1 << pm[1]), 7};
          glm::ivec3 v[4];
          bool in[4];
          int n_in = 0;
          for (int t = 0; t < 4; ++t) v[t] = corner(i, j, k, bits[t]), in[t] = value(v[t]) < 0, n_in += in[t];
          if (n_in == 0 || n_in == 4) continue;
          const bool flip_tet = inversions(pm, 3) % 2;
          if (n_in == 1 || n_in == 3) {
            int a = 0;
            while (in[a] != (n_in == 1)) ++a;  // the lone vertex
            int o[4] = {a}, m = 1;
            for (int t = 0; t < 4; ++t)
              if (t != a) o[m++] = t;
            const std::uint32_t e1 = n_in == 1 ? vertex(v[a], v[o[1]]) : vertex(v[o[1]], v[a]);
            const std::uint32_t e2 = n_in == 1 ? vertex(v[a], v[o[2]]) : vertex(v[o[2]], v[a]);
            const std::uint32_t e3 = n_in == 1 ? vertex(v[a], v[o[3]]) : vertex(v[o[3]], v[a]);
            // (e1, e2, e3) faces away from the lone vertex for an even (a, o1, o2, o3) of a positive tet.
            const bool flip = (inversions(o, 4) % 2) ^ flip_tet ^ (n_in == 3);
            flip ? tri(e1, e3, e2) : tri(e1, e2, e3);
          } else {
            int o[4], m = 0;
            for (int t = 0; t < 4; ++t)
              if (in[t]) o[m++] = t;
            for (int t = 0; t < 4; ++t)
              if (!in[t]) o[m++] = t;
            const int a = o[0], b = o[1], c = o[2], d = o[3];
            std::uint32_t q[4] = {vertex(v[a], v[c]), vertex(v[a], v[d]), vertex(v[b], v[d]), vertex(v[b], v[c])};
            if ((inversions(o, 4) % 2) ^ flip_tet) std::swap(q[1], q[3]);
            const auto& P = out.vertices;
            if (glm::distance(P[q[0]], P[q[2]]) <= glm::distance(P[q[1]], P[q[3]])) tri(q[0], q[1], q[2]), tri(q[0], q[2], q[3]);
            else tri(q[1], q[2], q[3]), tri(q[1], q[3], q[0]);
          }
        }
      }
  }
}

}  // namespace

SesMeshResult build_ses_mesh(const ReducedSurface& rs, const SesMeshParams& params, Progress& progress) {
  SesMeshResult out;
  try {
    if (!rs.status.ok()) return out.status = Status::error(StatusCode::invalid_input, "reduced surface not ok: " + rs.status.message), out;
    if (!(params.resolution > 0 && params.resolution <= 20))
      return out.status = Status::error(StatusCode::invalid_input, "resolution must lie in (0, 20] points per Å"), out;
    if (!(rs.probe_radius > 0)) return out.status = Status::error(StatusCode::invalid_input, "probe radius must be > 0"), out;
    for (const auto& fc : rs.faces)
      for (auto a : fc.atoms)
        if (a >= rs.atoms.size()) return out.status = Status::error(StatusCode::invalid_input, "face atom out of range"), out;
    for (const auto& e : rs.edges)
      if (e.atoms[0] >= rs.atoms.size() || e.atoms[1] >= rs.atoms.size() ||
          (e.faces[0] != rs_none && (e.faces[0] >= rs.faces.size() || e.faces[1] >= rs.faces.size())))
        return out.status = Status::error(StatusCode::invalid_input, "edge atom or face out of range"), out;
    Grid g;
    g.h = 1.0 / params.resolution;
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (const auto& a : rs.atoms)
      if (a.w > 0 && std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z))
        lo = glm::min(lo, glm::dvec3(a) - a.w), hi = glm::max(hi, glm::dvec3(a) + a.w);
    if (!(lo.x <= hi.x)) return out;  // no atoms: an empty mesh
    // The SES lies inside the atom spheres' box; two spacings more keep the grid's border solvent.
    g.origin = lo - 2 * g.h;
    double points = 1;
    for (int d = 0; d < 3; ++d) points *= std::ceil((hi[d] - lo[d]) / g.h) + 5;
    if (points > ses_mesh_max_grid_points)
      return out.status = Status::error(StatusCode::invalid_input, "grid of " + std::to_string(std::llround(points / 1e6)) +
                                                                       "M points at resolution " + std::to_string(params.resolution) +
                                                                       " is over the 200M limit; lower the resolution"), out;
    for (int d = 0; d < 3; ++d) g.n[d] = int(std::ceil((hi[d] - lo[d]) / g.h)) + 5;
    out.grid = {g.n.x, g.n.y, g.n.z};
    std::vector<float> f(std::size_t(g.n.x) * g.n.y * g.n.z);
    progress.set_stage("SES mesh: field");
    // f is 1-Lipschitz: a grid edge (at most √3 h long) that changes sign has |f| <= √3 h at both ends.
    const Candidates cand = candidates(rs, params.max_threads);
    progress.check();
    if (Status s = field(rs, cand, g, 2 * g.h, params.max_threads, progress, f); !s.ok()) return out.status = s, out;
    progress.set_stage("SES mesh: contour");
    contour(g, f, out, progress);
    progress.set_stage("SES mesh: snap");
    snap(rs, cand, rs.probe_radius + 2 * g.h, params.max_threads, progress, out.vertices);
    const glm::dvec3 o = g.origin + 0.5 * (glm::dvec3(g.n) * g.h);  // fluxes about the centre cancel less
    for (const auto& t : out.triangles) {
      const glm::dvec3 a = out.vertices[t[0]] - o, b = out.vertices[t[1]] - o, c = out.vertices[t[2]] - o;
      out.area += 0.5 * glm::length(glm::cross(b - a, c - a));
      out.volume += glm::dot(a, glm::cross(b, c)) / 6;
    }
    progress.report(1.0);
  } catch (...) {
    out = SesMeshResult{};
    out.status = current_exception_status();
  }
  return out;
}

}  // namespace tessera::mol
