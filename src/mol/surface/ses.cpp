// build_ses: the patches of every RS primitive in parallel, then the sums in patch order (the
// result does not depend on the thread count). docs/ses.md.
#include "tessera/mol/surface/ses.hpp"

#include <algorithm>
#include <cmath>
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

  // Patches are written in place into `out` (1AON: ~40 MB of them); the side arrays hold only
  // what the sums need, so nothing big is copied or zeroed twice.
  progress.set_stage("SES tori");
  out.tori.resize(rs.edges.size());
  std::vector<TorusWork> tori(rs.edges.size());
  for_each_parallel(tori.size(), params.max_threads, progress, [&](std::size_t e) {
    tori[e] = torus_patch(rs, std::uint32_t(e), origin, out.tori[e]);
  });

  // One convex patch per (component, vertex), bounded by the contact arcs of the component's tori.
  progress.set_stage("SES convex patches");
  std::vector<std::uint32_t> comp_begin(n_comp + 1, 0);  // keys of component c: [comp_begin[c], comp_begin[c + 1])
  for (std::uint32_t c = 0; c < n_comp; ++c) comp_begin[c + 1] = comp_begin[c] + std::uint32_t(rs.component_vertices[c].size());
  const std::uint32_t n_keys = comp_begin[n_comp];
  // Key k = (component, atom), ascending as the vertices of each component are.
  auto key_of = [&](std::uint32_t e, int side) -> std::uint32_t {
    const auto& cv = rs.component_vertices[rs.edges[e].component];
    const auto it = std::lower_bound(cv.begin(), cv.end(), rs.edges[e].atoms[side]);
    if (it == cv.end() || *it != rs.edges[e].atoms[side])
      throw Error(StatusCode::invalid_input, "build_ses: edge " + std::to_string(e) + ": atom is no vertex of its component");
    return comp_begin[rs.edges[e].component] + std::uint32_t(it - cv.begin());
  };
  // The (edge, side) contact arcs of each key, in edge order: counts, prefix sums, fill (CSR).
  std::vector<std::uint32_t> edge_key(2 * rs.edges.size()), arc_begin(n_keys + 1, 0), arc_of(2 * rs.edges.size());
  for (std::uint32_t e = 0; e < rs.edges.size(); ++e)
    for (int side = 0; side < 2; ++side) ++arc_begin[(edge_key[2 * e + side] = key_of(e, side)) + 1];
  for (std::uint32_t k = 0; k < n_keys; ++k) arc_begin[k + 1] += arc_begin[k];
  {
    std::vector<std::uint32_t> fill(arc_begin.begin(), arc_begin.end() - 1);
    for (std::uint32_t i = 0; i < 2 * rs.edges.size(); ++i) arc_of[fill[edge_key[i]]++] = i;
  }
  out.convex.resize(n_keys);
  std::vector<double> convex_flux(n_keys);
  for_each_parallel(n_keys, params.max_threads, progress, [&](std::size_t k) {
    thread_local std::vector<CircleArc> arcs;
    arcs.clear();
    const std::uint32_t c = std::uint32_t(std::upper_bound(comp_begin.begin(), comp_begin.end(), std::uint32_t(k)) - comp_begin.begin() - 1);
    const std::uint32_t atom = rs.component_vertices[c][k - comp_begin[c]];
    glm::dvec3 pole(0, 0, 1);
    double best_h = 2;
    for (std::uint32_t i = arc_begin[k]; i < arc_begin[k + 1]; ++i) {
      const std::uint32_t e = arc_of[i] / 2;
      const int side = int(arc_of[i] % 2);
      const TorusWork& t = tori[e];
      const SesTorusPatch& p = out.tori[e];
      if (p.sweep <= 0) continue;
      arcs.push_back(t.contact(p, side));
      // The largest contact cap is never touched by a probe and stays farthest from the arcs.
      if (t.cap_h[side] < best_h) best_h = t.cap_h[side], pole = side == 0 ? p.axis : -p.axis;
    }
    convex_flux[k] = convex_patch(rs, atom, c, arcs, pole, origin, out.convex[k]);
  });

  progress.set_stage("SES concave patches");
  const ProbeGrid grid(rs);
  out.concave.resize(rs.faces.size());
  std::vector<ConcaveWork> concave(rs.faces.size());
  for_each_parallel(concave.size(), params.max_threads, progress, [&](std::size_t f) {
    concave[f] = concave_patch(rs, std::uint32_t(f), grid, origin, out.concave[f]);
  });

  // Sums in patch order.
  out.components.assign(n_comp, {});
  for (std::size_t c = 0; c < n_comp; ++c) out.components[c].outer = rs.components[c].outer;
  std::vector<double> flux(n_comp, 0.0);
  out.atom_area.assign(rs.atoms.size(), 0.0);
  for (std::uint32_t k = 0; k < n_keys; ++k) {
    const SesConvexPatch& p = out.convex[k];
    out.components[p.component].area += p.area;
    flux[p.component] += convex_flux[k];
    out.atom_area[p.atom] += p.area;
  }
  std::vector<std::uint64_t> pairs;  // atom pairs as one key: a plain integer sort
  pairs.reserve(tori.size());
  for (std::size_t e = 0; e < tori.size(); ++e) {
    const SesTorusPatch& p = out.tori[e];
    out.components[p.component].area += p.area;
    flux[p.component] += tori[e].flux;
    for (int k = 0; k < 2; ++k) out.atom_area[p.atoms[k]] += tori[e].atom_area[k];
    pairs.push_back(std::uint64_t(p.atoms[0]) << 32 | p.atoms[1]);
  }
  std::sort(pairs.begin(), pairs.end());
  out.toroidal_pairs = int(std::unique(pairs.begin(), pairs.end()) - pairs.begin());
  std::size_t n_cutting = 0;
  for (const auto& w : concave) n_cutting += w.cutting.size();
  out.cutting_probes.reserve(n_cutting);
  for (std::size_t f = 0; f < concave.size(); ++f) {
    const ConcaveWork& w = concave[f];
    SesConcavePatch& p = out.concave[f];
    p.cutting_begin = std::uint32_t(out.cutting_probes.size());
    p.cutting_count = std::uint32_t(w.cutting.size());
    out.cutting_probes.insert(out.cutting_probes.end(), w.cutting.begin(), w.cutting.end());
    out.components[p.component].area += p.area;
    flux[p.component] += w.flux;
    for (int k = 0; k < 3; ++k) out.atom_area[p.atoms[k]] += w.atom_area[k];
    out.singular += p.singular;
  }
  // Faces on the same three atoms (from both sides): runs of equal sorted triples.
  std::vector<std::array<std::uint32_t, 3>> triples;
  triples.reserve(rs.faces.size());
  for (const auto& f : rs.faces) {
    auto a = f.atoms;
    std::sort(a.begin(), a.end());
    triples.push_back(a);
  }
  std::sort(triples.begin(), triples.end());
  for (std::size_t i = 0, j = 0; i < triples.size(); i = j) {
    while (j < triples.size() && triples[j] == triples[i]) ++j;
    if (j - i > 1) out.double_sided += int(j - i);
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
