#pragma once
// The reduced-surface machinery shared by rs_*.cpp (private to src/mol/surface):
//   AtomTable     the atoms grown by the probe, their neighbours within reach (uniform grid)
//   treat_pairs   the treatment of RS-edges: every free arc of an atom pair (rs_pair.cpp)
//   triangulate   four or more atoms on one probe sphere (rs_degenerate.cpp)
//   SurfaceState  faces by key, edges, isolated atoms, as the build and the update grow them
//   finalize      canonical order, edge links, components (rs_components.cpp)
#include <algorithm>
#include <array>
#include <atomic>
#include <thread>
#include <cstdint>
#include <set>
#include <span>
#include <utility>
#include <vector>

#include <glm/vec4.hpp>

#include "rs_geometry.hpp"
#include "tessera/mol/surface/reduced_surface.hpp"

namespace tessera::mol::rs {

enum class AtomState : std::uint8_t { usable, ignored, inside };  // inside: within another grown atom, or its duplicate

struct AtomTable {
  std::vector<Sphere> spheres;
  std::vector<AtomState> state;
  std::vector<std::uint32_t> nb_start, nb;  // CSR: usable neighbours within reach (|d| < s_i + s_j), ascending
  double tol = 0;                           // length tolerance, relative to the coordinates' scale
  double cell = 1;                          // grid cell: 2 r_max + 2 r_p
  int threads = 1;
  // The uniform grid (3×3×3 cells cover everything within reach).
  glm::dvec3 origin{0.0};
  glm::ivec3 dims{0};
  std::vector<std::uint32_t> cell_start, cell_atoms;

  std::span<const std::uint32_t> neighbours(std::uint32_t i) const { return {nb.data() + nb_start[i], nb.data() + nb_start[i + 1]}; }
  /// The slot of j in i's neighbour list, or ~0 when j is not within reach.
  std::size_t slot(std::uint32_t i, std::uint32_t j) const;
  /// Calls f(j) for every usable atom j with |c_j − p| < s_j + extra (extra <= s_max).
  template <class F>
  void for_each_reaching(const glm::dvec3& p, double extra, F&& f) const;
};

/// Grows the atoms by rp, drops invalid and enclosed ones, finds neighbours on the grid.
AtomTable make_atom_table(std::span<const glm::dvec4> atoms, double rp, int threads);

/// An RS-edge as the treatment finds it: faces by key (free: no faces).
struct EdgeRec {
  std::uint32_t i = 0, j = 0;  // i < j
  FaceKey f0, f1;              // the probe turns right-handed about c_j − c_i from f0 to f1
  bool free = false;
};

struct FaceRec {
  FaceKey key;
  glm::dvec3 probe{0.0};
};

/// Four or more atoms on one probe sphere: a fan from the lowest atom over their cyclic order.
struct Degenerate {
  std::vector<std::uint32_t> atoms;  // sorted: the vertex's name
  std::vector<std::uint32_t> ring;   // cyclic order seen along the contacts, starting at the lowest atom
  std::vector<FaceRec> faces;        // faces[t]: ring[0], ring[t+1], ring[t+2]
  std::vector<EdgeRec> diagonals;    // between two faces at the same probe (sweep 0)
  /// The face holding side {a, b} of the ring; nullptr when a and b are not neighbours in it.
  const FaceRec* side_face(std::uint32_t a, std::uint32_t b) const;
};
/// Whether four atoms (sorted) touch one probe sphere, the one near p: some triple's probe (the
/// one nearer p) lies within ~4 tol of the fourth atom's sphere. A function of the quadruple
/// alone (its triples in a fixed order), so whichever triple a pair found, the answer is the same.
bool four_on_probe_sphere(const AtomTable& table, const std::array<std::uint32_t, 4>& sorted, const glm::dvec3& p);
Degenerate triangulate(const AtomTable& table, std::vector<std::uint32_t> atoms, const glm::dvec3& probe);

/// Atoms proven buried (every patch of the grown sphere inside one neighbour); `skip`ped atoms
/// and those not proven are 0 (rs_burial.cpp).
std::vector<std::uint8_t> proven_buried(const AtomTable& table, std::span<const std::uint8_t> skip);

struct WaveOut {
  std::vector<EdgeRec> edges;  // free ones too
  std::vector<FaceRec> faces;  // the faces the edges name (repeats allowed)
  std::vector<Degenerate> degenerate;
};

/// Treats each pair (pair_code) independently, on up to table.threads threads, into consecutive
/// runs of the pairs: parts[0], parts[1], ... (cleared first; more parts than needed stay empty),
/// read in that order the output is in the pairs' order whatever the thread count.
void treat_pairs(const AtomTable& table, std::span<const std::uint64_t> pairs, std::vector<WaveOut>& parts);

/// The pairs among `pairs` whose circle no atom blocks (free edges), in order.
std::vector<std::uint64_t> free_tori(const AtomTable& table, std::span<const std::uint64_t> pairs);

/// FaceKey → V, open addressing over a dense array of entries (kept in insertion order):
/// iterating, inserting and finding without a node per face.
template <class V>
class FaceMap {
 public:
  using Entry = std::pair<FaceKey, V>;
  std::size_t size() const { return entries_.size(); }
  void reserve(std::size_t n) {
    entries_.reserve(n);
    if (2 * n > slots_.size()) rehash(n);
  }
  /// The entry of `key` and whether it is new (an existing one keeps its value).
  std::pair<const Entry*, bool> emplace(const FaceKey& key, const V& value) {
    if (2 * (entries_.size() + 1) > slots_.size()) rehash(entries_.size() + 1);
    std::size_t h = FaceKeyHash{}(key) & mask_;
    for (;; h = (h + 1) & mask_) {
      const std::uint32_t e = slots_[h];
      if (e == empty) break;
      if (entries_[e].first == key) return {&entries_[e], false};
    }
    slots_[h] = std::uint32_t(entries_.size());
    entries_.emplace_back(key, value);
    return {&entries_.back(), true};
  }
  const V* find(const FaceKey& key) const {
    if (slots_.empty()) return nullptr;
    for (std::size_t h = FaceKeyHash{}(key) & mask_;; h = (h + 1) & mask_) {
      const std::uint32_t e = slots_[h];
      if (e == empty) return nullptr;
      if (entries_[e].first == key) return &entries_[e].second;
    }
  }
  std::size_t count(const FaceKey& key) const { return find(key) != nullptr; }
  auto begin() const { return entries_.begin(); }
  auto end() const { return entries_.end(); }

 private:
  static constexpr std::uint32_t empty = ~0u;
  void rehash(std::size_t n) {
    std::size_t cap = 16;
    while (cap < 2 * n) cap *= 2;
    cap *= 2;
    slots_.assign(cap, empty);
    mask_ = cap - 1;
    for (std::uint32_t e = 0; e < entries_.size(); ++e) {
      std::size_t h = FaceKeyHash{}(entries_[e].first) & mask_;
      while (slots_[h] != empty) h = (h + 1) & mask_;
      slots_[h] = e;
    }
  }
  std::vector<Entry> entries_;
  std::vector<std::uint32_t> slots_;
  std::size_t mask_ = 0;
};

struct SurfaceState {
  FaceMap<glm::dvec3> faces;
  std::vector<EdgeRec> edges;
  std::vector<std::uint32_t> isolated;           // atoms alone (no neighbour within reach)
  std::set<std::vector<std::uint32_t>> degenerate_seen;
};

/// The ReducedSurface of a state: faces sorted by (atoms, probe), edges by (atoms, faces), links,
/// components with Euler counts and outer flags. A face side without exactly one edge, or an edge
/// naming a missing face, is reported in status (internal).
ReducedSurface finalize(const AtomTable& table, std::span<const glm::dvec4> atoms, double rp, const SurfaceState& state,
                        bool keep_cavities);

/// Grows `state` from the pairs in `frontier` until no untreated pair is left; `treated` has one
/// flag per slot of table.nb (pairs stored at the lower atom). Marks RS-vertices in `touched`.
void grow(const AtomTable& table, SurfaceState& state, std::vector<std::uint8_t>& treated, std::vector<std::uint8_t>& touched,
          std::vector<std::uint64_t> frontier, Progress& progress);

/// f(begin, end) over [0, n) in runs of `chunk`, taken in turn from a counter by up to `threads`
/// threads: a core busy with other work takes fewer runs. f must be safe to run concurrently.
template <class F>
void dynamic_chunks(std::size_t n, std::size_t chunk, int threads, F&& f) {
  const std::size_t runs = (n + chunk - 1) / chunk, t = std::min<std::size_t>(std::size_t(std::max(threads, 1)), runs);
  if (t <= 1) {
    if (n) f(std::size_t(0), n);
    return;
  }
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t r; (r = next.fetch_add(1)) < runs;) f(r * chunk, std::min(n, (r + 1) * chunk));
  };
  std::vector<std::thread> pool;
  for (std::size_t k = 1; k < t; ++k) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
}

template <class F>
void AtomTable::for_each_reaching(const glm::dvec3& p, double extra, F&& f) const {
  if (cell_atoms.empty()) return;
  const glm::ivec3 c = glm::clamp(glm::ivec3(glm::floor((p - origin) / cell)), glm::ivec3(-1), dims);
  for (int z = std::max(c.z - 1, 0); z <= std::min(c.z + 1, dims.z - 1); ++z)
    for (int y = std::max(c.y - 1, 0); y <= std::min(c.y + 1, dims.y - 1); ++y) {
      const std::size_t row = (std::size_t(z) * dims.y + y) * dims.x;
      const int x0 = std::max(c.x - 1, 0), x1 = std::min(c.x + 1, dims.x - 1);
      if (x0 > x1) continue;
      for (std::uint32_t k = cell_start[row + x0]; k < cell_start[row + x1 + 1]; ++k) {
        const std::uint32_t j = cell_atoms[k];
        const glm::dvec3 d = spheres[j].c - p;
        const double r = spheres[j].s + extra;
        if (glm::dot(d, d) < r * r) f(j);
      }
    }
}

}  // namespace tessera::mol::rs
