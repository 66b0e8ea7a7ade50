// The full reduced surface (Sanner; thesis §3.3.3): an initial face at the leftmost atom (eq. 3.1),
// then RS-edges treated in waves (eq. 3.2) until every edge has its two faces; then a restart from
// every atom no component has touched, which finds the other molecules and the internal cavities.
// A wave's pairs are treated in parallel and merged in order, so the thread count changes nothing.
#include <algorithm>

#include "rs_internal.hpp"
#include "tessera/core/parallel.hpp"

namespace tessera::mol::rs {
namespace {

bool mark(const AtomTable& t, std::vector<std::uint8_t>& treated, std::uint32_t a, std::uint32_t b) {
  const std::size_t s = t.slot(std::min(a, b), std::max(a, b));
  if (s == ~std::size_t(0) || treated[s]) return false;
  treated[s] = 1;
  return true;
}

}  // namespace

void grow(const AtomTable& table, SurfaceState& state, std::vector<std::uint8_t>& treated, std::vector<std::uint8_t>& touched,
          std::vector<std::uint64_t> frontier, Progress& progress) {
  std::vector<std::uint64_t> next;
  std::vector<WaveOut> parts;
  auto add_face = [&](const FaceRec& f) {
    if (!state.faces.emplace(f.key, f.probe).second) return;
    const auto& a = f.key.atoms;
    for (int k = 0; k < 3; ++k) {
      touched[a[k]] = 1;
      if (mark(table, treated, a[k], a[(k + 1) % 3])) next.push_back(pair_code(a[k], a[(k + 1) % 3]));
    }
  };
  while (!frontier.empty()) {
    progress.check();
    treat_pairs(table, frontier, parts);
    next.clear();
    for (WaveOut& out : parts)
      for (Degenerate& d : out.degenerate) {
        if (!state.degenerate_seen.insert(d.atoms).second) continue;
        for (const FaceRec& f : d.faces) add_face(f);
        state.edges.insert(state.edges.end(), d.diagonals.begin(), d.diagonals.end());
      }
    for (const WaveOut& out : parts)
      for (const FaceRec& f : out.faces) add_face(f);
    for (const WaveOut& out : parts)
      for (const EdgeRec& e : out.edges) {
        touched[e.i] = touched[e.j] = 1;
        state.edges.push_back(e);
      }
    frontier.swap(next);
  }
}

}  // namespace tessera::mol::rs

namespace tessera::mol {

ReducedSurface build_reduced_surface(std::span<const glm::dvec4> atoms, const ReducedSurfaceParams& params, Progress& progress) {
  using namespace rs;
  ReducedSurface out;
  out.probe_radius = params.probe_radius;
  if (!(params.probe_radius >= 0) || !std::isfinite(params.probe_radius)) {
    out.atoms.assign(atoms.begin(), atoms.end());
    out.status = Status::error(StatusCode::invalid_input, "reduced surface: probe radius must be >= 0 and finite");
    return out;
  }
  Status status = capture_status([&] {
    const AtomTable table = make_atom_table(atoms, params.probe_radius, params.max_threads);
    const std::uint32_t n = std::uint32_t(atoms.size());
    SurfaceState state;
    state.faces.reserve(2 * std::size_t(n));  // about 1.5 faces per atom in proteins
    state.edges.reserve(3 * std::size_t(n));
    std::vector<std::uint8_t> treated(table.nb.size(), 0), touched(n, 0);
    auto pairs_of = [&](std::uint32_t i, std::vector<std::uint64_t>& into) {
      for (std::uint32_t j : table.neighbours(i))
        if (mark(table, treated, i, j)) into.push_back(pair_code(i, j));
    };
    // The initial face: the leftmost point of all grown atoms is free, so its atom is on the
    // outside (smallest x − r rather than x, which a bigger neighbour could cover).
    std::uint32_t left = n;
    for (std::uint32_t i = 0; i < n; ++i)
      if (table.state[i] == AtomState::usable && !table.neighbours(i).empty() &&
          (left == n || table.spheres[i].c.x - table.spheres[i].s < table.spheres[left].c.x - table.spheres[left].s))
        left = i;
    if (left < n) {
      std::vector<std::uint64_t> frontier;
      pairs_of(left, frontier);
      grow(table, state, treated, touched, std::move(frontier), progress);
      progress.report(0.5);
    }
    // Restart from every untouched atom at once: its untreated pairs either are buried or seed
    // another component (a separate molecule, a cavity). Not found: a cavity lined only by atoms
    // that are vertices of another component too, and reached by none of their treated pairs.
    // A pair with a free arc has two accessible atoms: pairs with a proven buried atom are skipped.
    const std::vector<std::uint8_t> buried = proven_buried(table, touched);
    std::vector<std::uint64_t> frontier;
    for (std::uint32_t i = 0; i < n; ++i) {
      if (table.state[i] != AtomState::usable || buried[i]) continue;
      if (table.neighbours(i).empty() && !touched[i]) state.isolated.push_back(i);
      // Each pair from its lower atom (the test is symmetric), its slot at hand.
      for (std::size_t q = table.nb_start[i]; q < table.nb_start[i + 1]; ++q)
        if (const std::uint32_t j = table.nb[q]; j > i && !buried[j] && (!touched[i] || !touched[j]) && !treated[q]) {
          treated[q] = 1;
          frontier.push_back(pair_code(i, j));
        }
    }
    // Two outer vertices whose pair no face named may still roll the probe all the way round.
    std::vector<std::uint64_t> both_touched;
    for (std::uint32_t i = 0; i < n; ++i)
      if (touched[i])
        for (std::size_t q = table.nb_start[i]; q < table.nb_start[i + 1]; ++q)
          if (const std::uint32_t j = table.nb[q]; j > i && touched[j] && !treated[q]) both_touched.push_back(pair_code(i, j));
    for (std::uint64_t p : free_tori(table, both_touched)) state.edges.push_back({std::uint32_t(p >> 32), std::uint32_t(p), {}, {}, true});
    grow(table, state, treated, touched, std::move(frontier), progress);
    out = finalize(table, atoms, params.probe_radius, state, params.cavities);
  });
  if (!status.ok()) {
    out = ReducedSurface{};
    out.probe_radius = params.probe_radius;
    out.atoms.assign(atoms.begin(), atoms.end());
    out.status = std::move(status);
  }
  return out;
}

}  // namespace tessera::mol
