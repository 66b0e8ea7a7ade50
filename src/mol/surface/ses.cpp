// build_ses: the patches of every RS primitive in parallel, then the sums in patch order (the
// result does not depend on the thread count). docs/ses.md.
#include "tessera/mol/surface/ses.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include <glm/glm.hpp>

#include "mol/surface/ses_patches.hpp"
#include "tessera/core/parallel.hpp"

namespace tessera::mol {
namespace {

using namespace ses_detail;

Status check_input(const ReducedSurface& rs) {
  if (!(rs.probe_radius > 0) || !std::isfinite(rs.probe_radius))
    return Status::error(StatusCode::invalid_input, "build_ses: probe radius must be positive, got " + std::to_string(rs.probe_radius));
  const auto n_atoms = rs.atoms.size(), n_faces = rs.faces.size(), n_comp = rs.components.size();
  auto bad = [](const std::string& what) { return Status::error(StatusCode::invalid_input, "build_ses: " + what); };
  if (rs.component_vertices.size() != n_comp) return bad("component_vertices and components differ in size");
  for (std::size_t e = 0; e < rs.edges.size(); ++e) {
    const auto& edge = rs.edges[e];
    if (edge.atoms[0] >= n_atoms || edge.atoms[1] >= n_atoms || edge.component >= n_comp)
      return bad("edge " + std::to_string(e) + ": atom or component out of range");
    if ((edge.faces[0] == rs_none) != (edge.faces[1] == rs_none) ||
        (edge.faces[0] != rs_none && (edge.faces[0] >= n_faces || edge.faces[1] >= n_faces)))
      return bad("edge " + std::to_string(e) + ": needs two faces or none");
  }
  for (std::size_t f = 0; f < n_faces; ++f)
    for (auto a : rs.faces[f].atoms)
      if (a >= n_atoms || rs.faces[f].component >= n_comp) return bad("face " + std::to_string(f) + ": atom or component out of range");
  for (const auto& cv : rs.component_vertices)
    for (auto a : cv)
      if (a >= n_atoms) return bad("component vertex out of range");
  return Status::success();
}

template <class F>
void for_each_parallel(std::size_t n, int max_threads, const Progress& progress, F&& f) {
  parallel_chunks(n, 32, std::size_t(std::max(0, max_threads)), [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e && !progress.cancelled(); ++i) f(i);
  });
  progress.check();
}

Status build(const ReducedSurface& rs, const SesParams& params, Progress& progress, SesResult& out) {
  if (Status s = check_input(rs); !s.ok()) return s;
  const std::size_t n_comp = rs.components.size();
  // Fluxes about a point inside the molecule: the volume sum cancels less far from the origin.
  glm::dvec3 origin(0.0);
  std::size_t n_vertices = 0;
  for (const auto& cv : rs.component_vertices)
    for (auto a : cv) origin += glm::dvec3(rs.atoms[a]), ++n_vertices;
  if (n_vertices) origin /= double(n_vertices);

  progress.set_stage("SES tori");
  std::vector<TorusWork> tori(rs.edges.size());
  for_each_parallel(tori.size(), params.max_threads, progress, [&](std::size_t e) { tori[e] = torus_patch(rs, std::uint32_t(e), origin); });

  // One convex patch per (component, vertex), bounded by the contact arcs of the component's tori.
  progress.set_stage("SES convex patches");
  std::vector<std::pair<std::uint32_t, std::uint32_t>> keys;  // (component, atom), ascending
  for (std::uint32_t c = 0; c < n_comp; ++c)
    for (auto a : rs.component_vertices[c]) keys.push_back({c, a});
  std::sort(keys.begin(), keys.end());
  std::vector<std::vector<std::pair<std::uint32_t, int>>> arcs_of(keys.size());  // (edge, side)
  for (std::uint32_t e = 0; e < rs.edges.size(); ++e)
    for (int side = 0; side < 2; ++side) {
      auto it = std::lower_bound(keys.begin(), keys.end(), std::pair{rs.edges[e].component, rs.edges[e].atoms[side]});
      if (it == keys.end() || *it != std::pair{rs.edges[e].component, rs.edges[e].atoms[side]})
        throw Error(StatusCode::invalid_input, "build_ses: edge " + std::to_string(e) + ": atom is no vertex of its component");
      arcs_of[it - keys.begin()].push_back({e, side});
    }
  std::vector<ConvexWork> convex(keys.size());
  for_each_parallel(keys.size(), params.max_threads, progress, [&](std::size_t k) {
    std::vector<CircleArc> arcs;
    glm::dvec3 pole(0, 0, 1);
    double best_h = 2;
    for (auto [e, side] : arcs_of[k]) {
      const TorusWork& t = tori[e];
      if (t.patch.sweep <= 0) continue;
      arcs.push_back(t.contact[side]);
      // The largest contact cap is never touched by a probe and stays farthest from the arcs.
      if (t.cap_h[side] < best_h) best_h = t.cap_h[side], pole = side == 0 ? t.patch.axis : -t.patch.axis;
    }
    convex[k] = convex_patch(rs, keys[k].second, keys[k].first, arcs, pole, origin);
  });

  progress.set_stage("SES concave patches");
  const ProbeGrid grid(rs);
  std::vector<ConcaveWork> concave(rs.faces.size());
  for_each_parallel(concave.size(), params.max_threads, progress, [&](std::size_t f) { concave[f] = concave_patch(rs, std::uint32_t(f), grid, origin); });

  // Sums in patch order.
  out.components.assign(n_comp, {});
  for (std::size_t c = 0; c < n_comp; ++c) out.components[c].outer = rs.components[c].outer;
  std::vector<double> flux(n_comp, 0.0);
  out.atom_area.assign(rs.atoms.size(), 0.0);
  for (const auto& w : convex) {
    out.convex.push_back(w.patch);
    out.components[w.patch.component].area += w.patch.area;
    flux[w.patch.component] += w.flux;
    out.atom_area[w.patch.atom] += w.patch.area;
  }
  std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (const auto& w : tori) {
    out.tori.push_back(w.patch);
    out.components[w.patch.component].area += w.patch.area;
    flux[w.patch.component] += w.flux;
    for (int k = 0; k < 2; ++k) out.atom_area[w.patch.atoms[k]] += w.atom_area[k];
    pairs.insert({w.patch.atoms[0], w.patch.atoms[1]});
  }
  out.toroidal_pairs = int(pairs.size());
  for (auto& w : concave) {
    w.patch.cutting_begin = std::uint32_t(out.cutting_probes.size());
    w.patch.cutting_count = std::uint32_t(w.cutting.size());
    out.cutting_probes.insert(out.cutting_probes.end(), w.cutting.begin(), w.cutting.end());
    out.concave.push_back(w.patch);
    out.components[w.patch.component].area += w.patch.area;
    flux[w.patch.component] += w.flux;
    for (int k = 0; k < 3; ++k) out.atom_area[w.patch.atoms[k]] += w.atom_area[k];
    out.singular += w.patch.singular;
  }
  std::set<std::array<std::uint32_t, 3>> triples, twice;
  for (const auto& f : rs.faces) {
    auto a = f.atoms;
    std::sort(a.begin(), a.end());
    if (!triples.insert(a).second) twice.insert(a);
  }
  for (const auto& f : rs.faces) {
    auto a = f.atoms;
    std::sort(a.begin(), a.end());
    out.double_sided += int(twice.count(a));
  }
  // Divergence theorem, ν out of the molecule: a cavity's surface encloses negative volume.
  for (std::size_t c = 0; c < n_comp; ++c) {
    const double v = flux[c] / 3;
    out.components[c].volume = std::abs(v);
    out.area += out.components[c].area;
    out.volume += v;
    if (out.components[c].outer) out.outer_area += out.components[c].area, out.outer_volume += v;
  }
  return Status::success();
}

}  // namespace

SesResult build_ses(const ReducedSurface& rs, const SesParams& params, Progress& progress) {
  SesResult out;
  out.status = capture_status([&] { return build(rs, params, progress, out); });
  if (!out.status.ok()) {
    SesResult failed;
    failed.status = out.status;
    return failed;
  }
  return out;
}

}  // namespace tessera::mol
