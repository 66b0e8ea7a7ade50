// The treatment of RS-edges (eq. 3.2, Sanner's "treatment of an RS-edge"): the probe rolls about
// two atoms on their circle; every atom of the edge's vicinity blocks an arc of it. Rotating the
// probe from a face to the smallest angle where it meets another atom is walking the circle from
// the end of one blocked arc to the start of the next: the pair's free arcs are its RS-edges, their
// ends its faces. One pair is treated whole, so the result does not depend on where the walk began.
#include <algorithm>
#include <array>

#include "rs_internal.hpp"

namespace tessera::mol::rs {
namespace {

struct Interval {
  double from = 0, to = 0;  // pseudo angles, from in [0, 4), to in (from, from + 4)
  std::uint32_t from_atom = 0, to_atom = 0;
  glm::dvec2 from_dir{0.0}, to_dir{0.0};
};

class PairTreatment {
 public:
  PairTreatment(const AtomTable& table, WaveOut& out) : t_(table), out_(out) {}

  void treat(std::uint32_t i, std::uint32_t j) {
    i_ = i, j_ = j;
    if (!pair_circle(t_.spheres[i], t_.spheres[j], 10 * t_.tol, c_)) return;
    arcs_.clear();
    for (std::uint32_t k : t_.neighbours(i)) {
      if (k == j) continue;
      const BlockedArc b = blocked_arc(c_, t_.spheres[k], t_.tol);
      if (b.kind == BlockedArc::none) continue;
      if (b.kind == BlockedArc::all) return;  // a buried pair
      Interval iv{pseudo_angle(b.from.x, b.from.y), pseudo_angle(b.to.x, b.to.y), k, k, b.from, b.to};
      if (iv.to <= iv.from) iv.to += pseudo_turn;
      arcs_.push_back(iv);
    }
    if (arcs_.empty()) {  // the probe rolls all the way round: a free edge
      out_.edges.push_back({i, j, {}, {}, true});
      return;
    }
    candidates_.clear();
    for (const Interval& iv : arcs_) candidates_.push_back(iv.from_atom);
    merge_arcs();

    if (arcs_.empty()) return;
    for (std::size_t m = 0; m < arcs_.size(); ++m) {
      const Interval& a = arcs_[m];
      const Interval& b = arcs_[(m + 1) % arcs_.size()];
      const glm::dvec3 p0 = point(a.to_dir), p1 = point(b.from_dir);
      touching_at(p0, a.to_atom, touch0_);
      touching_at(p1, b.from_atom, touch1_);
      // Both ends at one degenerate vertex: the arc lies inside the vertex (the diagonal of a
      // fan, or rounding between two blocked arcs that meet there), no RS-edge.
      if (!touch0_.empty() && touch0_ == touch1_) continue;
      EdgeRec e{i, j};
      e.f0 = face_at(a.to_atom, p0, touch0_, true);
      e.f1 = face_at(b.from_atom, p1, touch1_, false);
      out_.edges.push_back(e);
    }
  }

 private:
  glm::dvec3 point(const glm::dvec2& dir) const { return c_.center + c_.radius * (dir.x * c_.u + dir.y * c_.v); }

  /// The union of the blocked arcs, in order round the circle; empty when they cover it. Arcs
  /// that overlap or meet merge; a gap between them, however small, is a free arc (its ends
  /// decide whether it lies inside a degenerate vertex, see treat()).
  void merge_arcs() {
    std::sort(arcs_.begin(), arcs_.end(), [](const Interval& a, const Interval& b) {
      return a.from != b.from ? a.from < b.from : a.from_atom < b.from_atom;
    });
    std::size_t w = 0;
    for (std::size_t r = 1; r < arcs_.size(); ++r) {
      Interval& cur = arcs_[w];
      if (arcs_[r].from <= cur.to) {
        if (arcs_[r].to > cur.to) cur.to = arcs_[r].to, cur.to_atom = arcs_[r].to_atom, cur.to_dir = arcs_[r].to_dir;
      } else {
        arcs_[++w] = arcs_[r];
      }
    }
    arcs_.resize(w + 1);
    // The last arc may run past a full turn over the first ones.
    std::size_t first = 0;
    Interval& last = arcs_.back();
    while (arcs_.size() - first > 1 && last.to >= arcs_[first].from + pseudo_turn) {
      if (arcs_[first].to + pseudo_turn > last.to)
        last.to = arcs_[first].to + pseudo_turn, last.to_atom = arcs_[first].to_atom, last.to_dir = arcs_[first].to_dir;
      ++first;
    }
    arcs_.erase(arcs_.begin(), arcs_.begin() + std::ptrdiff_t(first));
    if (arcs_.size() == 1 && arcs_[0].to >= arcs_[0].from + pseudo_turn) arcs_.clear();
  }

  /// The atoms on the probe sphere at p, an end of a free arc where the probe meets atom k: empty
  /// when only i, j, k touch it, else all of them, sorted (a degenerate vertex). An atom x near p
  /// joins when the quadruple {i, j, k, x} is degenerate (four_on_probe_sphere): decided from the
  /// sorted quadruple alone, so every pair that reaches this vertex, from whichever of its
  /// triples, decides the same.
  void touching_at(const glm::dvec3& p, std::uint32_t k, std::vector<std::uint32_t>& out) const {
    out.clear();
    for (const std::uint32_t x : candidates_) {
      if (x == k) continue;
      const Sphere& s = t_.spheres[x];
      const glm::dvec3 d = p - s.c;
      if (std::abs(glm::dot(d, d) - s.s * s.s) >= 2 * s.s * near_vertex_) continue;
      std::array<std::uint32_t, 4> q{i_, j_, k, x};
      std::sort(q.begin(), q.end());
      if (four_on_probe_sphere(t_, q, p)) out.push_back(x);
    }
    if (out.empty()) return;
    out.insert(out.end(), {i_, j_, k});
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }

  /// The face at one end of a free arc: where the probe leaves atom k's blocked arc (start) or
  /// meets it (end); `touching` from touching_at (a degenerate vertex when not empty).
  FaceKey face_at(std::uint32_t k, const glm::dvec3& p, const std::vector<std::uint32_t>& touching, bool start) {
    if (!touching.empty()) {
      Degenerate d = triangulate(t_, touching, p);
      if (const FaceRec* f = d.side_face(i_, j_)) {
        const FaceKey key = f->key;
        out_.degenerate.push_back(std::move(d));
        return key;
      }
      // Not a side of the ring (an atom inside it): fall back to the triple; the closure check reports a gap.
    }
    // Leaving k (start), the probe is on the side of (c_j − c_i) × (c_k − c_i); meeting it, on the other.
    const FaceKey key = start ? oriented_key(i_, j_, k) : oriented_key(j_, i_, k);
    glm::dvec3 up, down;
    const auto& a = key.atoms;
    if (!triple_probes(t_.spheres[a[0]], t_.spheres[a[1]], t_.spheres[a[2]], up, down)) up = down = p;
    out_.faces.push_back({key, key.side ? down : up});
    return key;
  }

  const AtomTable& t_;
  WaveOut& out_;
  std::uint32_t i_ = 0, j_ = 0;
  Circle c_;
  std::vector<Interval> arcs_;
  std::vector<std::uint32_t> candidates_;  // the atoms that block an arc
  std::vector<std::uint32_t> touch0_, touch1_;
  // Atoms this close to a face's probe (Å) are tested as a fourth atom of its vertex: far wider
  // than the degenerate tolerance, so the triple that looks is never what decides.
  static constexpr double near_vertex_ = 1e-3;
};

}  // namespace

void treat_pairs(const AtomTable& table, std::span<const std::uint64_t> pairs, std::vector<WaveOut>& parts) {
  const std::size_t n = pairs.size(), min_chunk = 128;
  const std::size_t chunks = std::max<std::size_t>(1, std::min<std::size_t>(std::size_t(table.threads) * 8, n / min_chunk));
  if (parts.size() < chunks) parts.resize(chunks);
  for (auto& p : parts) p.edges.clear(), p.faces.clear(), p.degenerate.clear();
  const std::size_t step = (n + chunks - 1) / chunks;
  // Chunks taken in turn (a core busy elsewhere takes fewer), each written to its own part.
  dynamic_chunks(chunks, 1, table.threads, [&](std::size_t cb, std::size_t ce) {
    for (std::size_t c = cb; c < ce; ++c) {
      PairTreatment pt(table, parts[c]);
      for (std::size_t q = c * step; q < std::min(n, (c + 1) * step); ++q) pt.treat(std::uint32_t(pairs[q] >> 32), std::uint32_t(pairs[q]));
    }
  });
}

std::vector<std::uint64_t> free_tori(const AtomTable& table, std::span<const std::uint64_t> pairs) {
  std::vector<std::uint8_t> free(pairs.size(), 0);
  dynamic_chunks(pairs.size(), 1024, table.threads, [&](std::size_t b, std::size_t e) {
    for (std::size_t q = b; q < e; ++q) {
      const std::uint32_t i = std::uint32_t(pairs[q] >> 32), j = std::uint32_t(pairs[q]);
      Circle c;
      if (!pair_circle(table.spheres[i], table.spheres[j], 10 * table.tol, c)) continue;
      bool blocked = false;
      for (std::uint32_t k : table.neighbours(i))
        if (k != j && blocks_some(c, table.spheres[k], table.tol)) {
          blocked = true;
          break;
        }
      free[q] = !blocked;
    }
  });
  std::vector<std::uint64_t> out;
  for (std::size_t q = 0; q < pairs.size(); ++q)
    if (free[q]) out.push_back(pairs[q]);
  return out;
}

}  // namespace tessera::mol::rs
