// The piecewise update of the reduced surface (thesis "Dynamic Data Processing"; Sanner & Olson
// 1997). A pair's free arcs depend only on its two atoms and the atoms within reach of its circle,
// and every point of that circle lies at s_x from atom x. So an atom x farther than s_x + s_m from
// every moved atom m (old and new position) keeps all its faces and edges. The update drops the
// faces and edges of the atoms that are not that far (the moved atoms, the faces their probes now
// hit, and their surroundings), treats all their pairs again, and keeps the rest: with motion
// threshold 0 the face set is that of a full build, cavities that open or close included.
#include <algorithm>
#include <unordered_set>

#include "rs_internal.hpp"

namespace tessera::mol {

RsUpdateResult update_reduced_surface(ReducedSurface& rs, std::span<const glm::dvec4> atoms, const ReducedSurfaceParams& params,
                                      const RsUpdateParams& update, Progress& progress) {
  using namespace rs;
  RsUpdateResult res;
  if (atoms.size() != rs.atoms.size()) {
    res.status = Status::error(StatusCode::invalid_input, "reduced surface update: " + std::to_string(atoms.size()) + " atoms, the surface has " +
                                                              std::to_string(rs.atoms.size()));
    return res;
  }
  const std::uint32_t n = std::uint32_t(atoms.size());
  // Moved: over the threshold from the position the surface was built on (a radius change counts).
  std::vector<glm::dvec4> next = rs.atoms;
  std::vector<std::uint32_t> moved;
  const double t2 = update.motion_threshold * update.motion_threshold;
  for (std::uint32_t i = 0; i < n; ++i) {
    const glm::dvec3 d = glm::dvec3(atoms[i]) - glm::dvec3(rs.atoms[i]);
    const bool changed = update.motion_threshold > 0 ? !(glm::dot(d, d) <= t2) : d != glm::dvec3(0.0);
    if (changed || !(atoms[i].w == rs.atoms[i].w)) moved.push_back(i), next[i] = atoms[i];
  }
  res.moved_atoms = int(moved.size());
  if (moved.empty() && rs.status.ok() && rs.probe_radius == params.probe_radius) return res;

  std::unordered_set<FaceKey, FaceKeyHash> before;
  before.reserve(rs.faces.size());
  for (const RsFace& f : rs.faces) before.insert(oriented_key(f.atoms[0], f.atoms[1], f.atoms[2]));
  auto count_changes = [&](const ReducedSurface& now) {
    std::unordered_set<FaceKey, FaceKeyHash> after;
    after.reserve(now.faces.size());
    for (const RsFace& f : now.faces) after.insert(oriented_key(f.atoms[0], f.atoms[1], f.atoms[2]));
    for (const auto& k : after) res.faces_added += !before.count(k);
    for (const auto& k : before) res.faces_removed += !after.count(k);
  };
  // A whole build is cheaper past rebuild_fraction, and needed when the old surface is unsound,
  // was built for another probe, or left its cavities out (their faces would be missing below).
  if (double(moved.size()) > update.rebuild_fraction * double(n) || !rs.status.ok() || rs.probe_radius != params.probe_radius ||
      !params.cavities) {
    ReducedSurface fresh = build_reduced_surface(next, params, progress);
    res.rebuilt = true;
    res.status = fresh.status;
    if (fresh.status.code == StatusCode::cancelled) return res;
    count_changes(fresh);
    rs = std::move(fresh);
    return res;
  }

  res.status = capture_status([&] {
    const AtomTable table = make_atom_table(next, params.probe_radius, params.max_threads);
    // Dirty: the moved atoms and every atom within reach of a moved atom, old or new position.
    std::vector<std::uint8_t> dirty(n, 0);
    for (std::uint32_t m : moved) {
      dirty[m] = 1;
      for (const glm::dvec4& p : {rs.atoms[m], next[m]}) {
        if (!(p.w > 0) || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
        table.for_each_reaching(glm::dvec3(p), p.w + params.probe_radius, [&](std::uint32_t x) { dirty[x] = 1; });
      }
    }
    SurfaceState state;
    state.faces.reserve(rs.faces.size());
    for (const RsFace& f : rs.faces)
      if (!dirty[f.atoms[0]] && !dirty[f.atoms[1]] && !dirty[f.atoms[2]])
        state.faces.emplace(oriented_key(f.atoms[0], f.atoms[1], f.atoms[2]), f.probe);
    auto key_of = [&](std::uint32_t f) { return oriented_key(rs.faces[f].atoms[0], rs.faces[f].atoms[1], rs.faces[f].atoms[2]); };
    for (const RsEdge& e : rs.edges) {
      if (dirty[e.atoms[0]] || dirty[e.atoms[1]]) continue;
      if (e.faces[0] == rs_none) state.edges.push_back({e.atoms[0], e.atoms[1], {}, {}, true});
      else state.edges.push_back({e.atoms[0], e.atoms[1], key_of(e.faces[0]), key_of(e.faces[1]), false});
    }
    for (std::size_t c = 0; c < rs.components.size(); ++c)
      if (rs.components[c].vertices == 1 && rs.components[c].edges == 0 && !dirty[rs.component_vertices[c][0]])
        state.isolated.push_back(rs.component_vertices[c][0]);
    // Every pair of a dirty atom is treated again, but for those with an atom proven buried (no
    // free arc, nothing to find); the others stay as they were.
    std::vector<std::uint8_t> clean(n);
    for (std::uint32_t x = 0; x < n; ++x) clean[x] = !dirty[x];
    const std::vector<std::uint8_t> buried = proven_buried(table, clean);
    std::vector<std::uint8_t> treated(table.nb.size(), 1), touched(n, 0);
    std::vector<std::uint64_t> frontier;
    for (std::uint32_t x = 0; x < n; ++x) {
      if (!dirty[x] || table.state[x] != AtomState::usable) continue;
      if (table.neighbours(x).empty()) state.isolated.push_back(x);
      if (buried[x]) continue;
      for (std::uint32_t y : table.neighbours(x))
        if ((!dirty[y] || x < y) && !buried[y]) frontier.push_back(pair_code(x, y));
    }
    grow(table, state, treated, touched, std::move(frontier), progress);
    ReducedSurface fresh = finalize(table, next, params.probe_radius, state, true);
    count_changes(fresh);
    rs = std::move(fresh);
    return rs.status;
  });
  return res;
}

}  // namespace tessera::mol
