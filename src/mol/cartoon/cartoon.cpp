#include "tessera/mol/cartoon/cartoon.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <string>
#include <thread>

#include <glm/geometric.hpp>

#include "cartoon_profile.hpp"
#include "fresh_storage.hpp"
#include "tessera/core/parallel.hpp"
#include "tessera/mol/cartoon/bspline.hpp"

// [SECTIONS] pieces (frame-dependent chain breaks) · plan (runs of one cross-section, counts,
// offsets) · per piece: orientations, splines, frames, rings, quads, caps · the public calls.

namespace tessera::mol {

namespace {

using cartoon_detail::make_profile;
using cartoon_detail::Profile;
using cartoon_detail::ProfileKind;
using cartoon_detail::resize_for_overwrite;

constexpr int kind_count = 5;
constexpr float tiny = 1e-6f;

/// A drawn run of at least two residues: [first, first + count) of the topology's arrays.
struct Piece {
  std::uint32_t first = 0, count = 0;
  bool nucleic = false;
};

/// Consecutive spline segments [k0, k1) of one piece drawn with one cross-section: they share
/// their rings. Offsets are into the result's vertex and index arrays.
struct RunPlan {
  std::uint32_t k0 = 0, k1 = 0;
  ProfileKind kind = ProfileKind::tube;
  bool cap_start = true, cap_end = true;
  std::uint32_t vertex_offset = 0, index_offset = 0;
};

struct PiecePlan {
  std::uint32_t run_first = 0, run_count = 0;
  std::uint32_t vertex_count = 0;  // the work, for splitting pieces among threads
};

/// Per-thread storage reused from piece to piece.
struct Scratch {
  std::vector<glm::vec3> nodes, directions, controls, direction_controls;
  std::vector<glm::vec3> points, derivatives, widths;
  std::vector<glm::vec3> tangent, across, up;  // the ring frame per sample: t, u (width), v = t × u
};

glm::vec3 any_perpendicular(const glm::vec3& t) {
  const glm::vec3 a = std::abs(t.x) < std::abs(t.y) ? (std::abs(t.x) < std::abs(t.z) ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1))
                                                     : (std::abs(t.y) < std::abs(t.z) ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1));
  return glm::normalize(glm::cross(t, a));
}

class CartoonBuilder {
 public:
  CartoonBuilder(const Molecule& mol, const CartoonTopology& topology, std::span<const glm::vec3> positions,
                 std::span<const SecondaryStructure> ss, const CartoonParams& params, Progress& progress)
      : mol_(mol), topo_(topology), positions_(positions.empty() ? std::span<const glm::vec3>(mol.positions) : positions),
        ss_(ss), params_(params), progress_(progress) {}

  void run(CartoonResult& result) {
    validate();
    progress_.check();
    for (int k = 0; k < kind_count; ++k) profiles_[k] = make_profile(ProfileKind(k), params_);
    find_pieces(result);
    plan(result.geometry);
    progress_.check();
    emit_all(result);
    progress_.report(1.0);
  }

 private:
  // --- input ----------------------------------------------------------------------------------
  void validate() const {
    auto bad = [](const std::string& what) { throw Error(StatusCode::invalid_input, "cartoon: " + what); };
    if (positions_.size() != mol_.atom_count())
      bad(std::to_string(positions_.size()) + " positions for " + std::to_string(mol_.atom_count()) + " atoms");
    if (!ss_.empty() && ss_.size() != mol_.residue_count())
      bad(std::to_string(ss_.size()) + " secondary structures for " + std::to_string(mol_.residue_count()) + " residues");
    if (topo_.atom_count != mol_.atom_count() || topo_.residue_count != mol_.residue_count())
      bad("topology built for another molecule");
    if (params_.segments_per_section < 1 || params_.segments_per_section > 64) bad("segments_per_section outside 1..64");
    if (params_.tube_sides < 3 || params_.tube_sides > 32) bad("tube_sides outside 3..32");
    if (!(params_.break_distance > 0) || !(params_.nucleic_break_distance > 0)) bad("break distances must be positive");
    if (params_.max_threads < 0) bad("max_threads must be 0 (all cores) or more");
  }

  SecondaryStructure ss_of(std::uint32_t residue) const { return ss_.empty() ? mol_.residues[residue].ss : ss_[residue]; }

  // --- pieces: the topology's runs split where successive trace atoms lie too far apart -----------
  void find_pieces(CartoonResult& result) {
    result.residues_skipped = topo_.residues_skipped;
    const float protein2 = params_.break_distance * params_.break_distance;
    const float nucleic2 = params_.nucleic_break_distance * params_.nucleic_break_distance;
    auto close_piece = [&](std::uint32_t first, std::uint32_t count, bool nucleic) {
      if (count >= 2) {
        pieces_.push_back({first, count, nucleic});
        result.residues_drawn += int(count);
      } else {
        result.residues_skipped += int(count);  // one residue makes no curve
      }
    };
    for (std::size_t r = 0; r < topo_.runs.size(); ++r) {
      const auto& run = topo_.runs[r];
      if (r > 0 && topo_.runs[r - 1].chain == run.chain) ++result.chain_breaks;  // a residue without trace atom between
      const float limit2 = run.nucleic ? nucleic2 : protein2;
      std::uint32_t first = run.first;
      for (std::uint32_t i = run.first + 1; i < run.first + run.count; ++i) {
        const glm::vec3 d = positions_[topo_.trace[i]] - positions_[topo_.trace[i - 1]];
        if (glm::dot(d, d) > limit2) {
          close_piece(first, i - first, run.nucleic);
          ++result.chain_breaks;
          first = i;
        }
      }
      close_piece(first, run.first + run.count - first, run.nucleic);
    }
    result.pieces = int(pieces_.size());
  }

  // --- plan: which cross-section each segment gets, and where its vertices go ----------------------
  // Segment k of a piece belongs to the residue nearest its middle, so residue i owns the curve
  // from i - 1/2 to i + 1/2 (the ends of a piece half of that).
  std::uint32_t segment_residue(std::uint32_t k, std::uint32_t n) const {
    const int s = params_.segments_per_section;
    return std::min<std::uint32_t>(n - 1, std::uint32_t((2 * k + 1 + s) / (2 * s)));
  }

  void plan(CartoonGeometry& g) {
    const std::uint32_t s = std::uint32_t(params_.segments_per_section);
    std::vector<ProfileKind> kinds;
    std::uint32_t vertices = 0, indices = 0;
    piece_plans_.resize(pieces_.size());
    for (std::size_t p = 0; p < pieces_.size(); ++p) {
      const Piece& pc = pieces_[p];
      kinds.resize(pc.count);
      for (std::uint32_t i = 0; i < pc.count; ++i) {
        const SecondaryStructure here = ss_of(topo_.residues[pc.first + i]);
        if (pc.nucleic) kinds[i] = ProfileKind::nucleic;
        else if (here == SecondaryStructure::helix) kinds[i] = ProfileKind::helix;
        else if (here != SecondaryStructure::strand) kinds[i] = ProfileKind::tube;
        else {  // the arrow head on the strand's last residue (in this piece)
          const bool last = i + 1 == pc.count || ss_of(topo_.residues[pc.first + i + 1]) != SecondaryStructure::strand;
          kinds[i] = last ? ProfileKind::arrow : ProfileKind::strand;
        }
      }
      PiecePlan& pp = piece_plans_[p];
      pp.run_first = std::uint32_t(runs_.size());
      const std::uint32_t m = (pc.count - 1) * s;
      for (std::uint32_t k0 = 0; k0 < m;) {
        const ProfileKind kind = kinds[segment_residue(k0, pc.count)];
        std::uint32_t k1 = k0 + 1;
        while (k1 < m && kinds[segment_residue(k1, pc.count)] == kind) ++k1;
        RunPlan rp{k0, k1, kind};
        if (kind == ProfileKind::arrow) {
          rp.cap_end = false;  // the tip closes itself
          if (!runs_.empty() && runs_.size() > pp.run_first && runs_.back().kind == ProfileKind::strand)
            runs_.back().cap_end = false;  // the strand's end lies inside the arrow's wider back face
        }
        runs_.push_back(rp);
        k0 = k1;
      }
      pp.run_count = std::uint32_t(runs_.size()) - pp.run_first;
      const std::uint32_t start = vertices;
      for (std::uint32_t r = pp.run_first; r < pp.run_first + pp.run_count; ++r) {
        RunPlan& rp = runs_[r];
        const Profile& pr = profiles_[int(rp.kind)];
        const std::uint32_t outline = std::uint32_t(pr.outline.size()), caps = rp.cap_start + rp.cap_end;
        rp.vertex_offset = vertices;
        rp.index_offset = indices;
        vertices += (rp.k1 - rp.k0 + 1) * std::uint32_t(pr.vertices.size()) + caps * outline;
        indices += (rp.k1 - rp.k0) * std::uint32_t(pr.edges.size()) * 3 + caps * (outline - 2) * 3;
      }
      pp.vertex_count = vertices - start;
    }
    // Fresh storage is faulted in page by page, which can cost more than filling it
    // (fresh_storage.hpp): the four arrays are sized on two threads (independent vectors), and
    // build_cartoon_into keeps them from frame to frame so a trajectory pays it once.
    auto size_a = [&] { resize_for_overwrite(g.positions, vertices), resize_for_overwrite(g.vertex_residue, vertices); };
    auto size_b = [&] { resize_for_overwrite(g.normals, vertices), resize_for_overwrite(g.triangles, indices); };
    if (vertices < big_geometry || threads() < 2) {
      size_a();
      size_b();
    } else {
      std::thread other(size_b);
      size_a();
      other.join();
    }
  }

  // Geometry below this many vertices is built on the calling thread: threads cost more than they save.
  static constexpr std::size_t big_geometry = 60000;
  std::size_t threads() const {
    return params_.max_threads > 0 ? std::size_t(params_.max_threads) : std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, 16);
  }

  // --- emission ---------------------------------------------------------------------------------
  void emit_all(CartoonResult& result) {
    std::vector<int> flips(pieces_.size(), 0);
    // Split the pieces among threads by their vertex counts; each piece writes its own ranges, so
    // the result does not depend on how many threads ran.
    const std::size_t total = result.geometry.positions.size();
    const std::size_t parts = total < big_geometry ? 1 : std::max<std::size_t>(1, std::min(threads(), pieces_.size()));
    std::vector<std::size_t> bounds(parts + 1, pieces_.size());
    bounds[0] = 0;
    for (std::size_t p = 0, part = 1, done = 0; p < pieces_.size() && part < parts; ++p) {
      done += piece_plans_[p].vertex_count;
      while (part < parts && done * parts >= total * part) bounds[part++] = p + 1;
    }
    std::vector<std::exception_ptr> errors(parts);
    parallel_chunks(parts, 1, parts, [&](std::size_t b, std::size_t e) {
      Scratch scratch;
      for (std::size_t part = b; part < e; ++part) {
        try {
          for (std::size_t p = bounds[part]; p < bounds[part + 1]; ++p) flips[p] = emit_piece(p, scratch, result.geometry);
        } catch (...) {
          errors[part] = std::current_exception();
        }
      }
    });
    for (auto& e : errors)
      if (e) std::rethrow_exception(e);
    for (int f : flips) result.flips_corrected += f;
  }

  int emit_piece(std::size_t p, Scratch& s, CartoonGeometry& g) const {
    const Piece& pc = pieces_[p];
    s.nodes.resize(pc.count);
    for (std::uint32_t i = 0; i < pc.count; ++i) s.nodes[i] = positions_[topo_.trace[pc.first + i]];
    const int flips = orientations(pc, s);
    bspline_control_points(s.nodes, params_.interpolate, s.controls);
    sample_bspline(s.controls, params_.segments_per_section, s.points, &s.derivatives);
    // The secondary spline of §3.3.2 runs through Cα + d; since a B-spline is linear in its
    // control points, secondary minus primary is the spline of the directions d alone.
    s.direction_controls.resize(pc.count + 2);
    s.direction_controls.front() = s.directions.front();
    std::copy(s.directions.begin(), s.directions.end(), s.direction_controls.begin() + 1);
    s.direction_controls.back() = s.directions.back();
    sample_bspline(s.direction_controls, params_.segments_per_section, s.widths);
    frames(s);
    const PiecePlan& pp = piece_plans_[p];
    for (std::uint32_t r = pp.run_first; r < pp.run_first + pp.run_count; ++r) emit_run(pc, runs_[r], s, g);
    return flips;
  }

  // The ribbon direction per residue: C→O (thesis, after [CB86]); where C or O is missing (CA-only
  // models, nucleotides) the binormal of the trace, which lies along the C=O of a helix (near its
  // axis) and of a strand (in the sheet plane). Turned back when over π/2 from the previous one.
  int orientations(const Piece& pc, Scratch& s) const {
    const std::uint32_t n = pc.count;
    s.directions.assign(n, glm::vec3(0.0f));
    for (std::uint32_t i = 0; i < n; ++i) {
      glm::vec3 d(0.0f);
      const std::int32_t c = topo_.carbon[pc.first + i], o = topo_.oxygen[pc.first + i];
      if (c >= 0 && o >= 0) d = positions_[std::size_t(o)] - positions_[std::size_t(c)];
      if (glm::dot(d, d) < tiny && i > 0 && i + 1 < n)
        d = glm::cross(s.nodes[i] - s.nodes[i - 1], s.nodes[i + 1] - s.nodes[i]);
      const float len = glm::length(d);
      if (len > tiny) s.directions[i] = d / len;
    }
    // Fill the residues left without a direction from their neighbours (ends of CA-only runs, straight stretches).
    for (std::uint32_t i = 1; i < n; ++i)
      if (s.directions[i] == glm::vec3(0.0f)) s.directions[i] = s.directions[i - 1];
    for (std::uint32_t i = n - 1; i-- > 0;)
      if (s.directions[i] == glm::vec3(0.0f)) s.directions[i] = s.directions[i + 1];
    if (s.directions[0] == glm::vec3(0.0f)) {
      const glm::vec3 chord = s.nodes[n - 1] - s.nodes[0];
      const glm::vec3 d = any_perpendicular(glm::dot(chord, chord) > tiny ? glm::normalize(chord) : glm::vec3(1, 0, 0));
      std::fill(s.directions.begin(), s.directions.end(), d);
    }
    int flips = 0;
    if (params_.flip_correction)
      for (std::uint32_t i = 1; i < n; ++i)
        if (glm::dot(s.directions[i], s.directions[i - 1]) < 0.0f) {
          s.directions[i] = -s.directions[i];
          ++flips;
        }
    return flips;
  }

  // Per sample: the unit tangent t (v15, v03 of Fig. 3.10, here the spline's derivative), the width
  // direction u (v34, v12) made perpendicular to t so sections do not shear, and v = t × u.
  void frames(Scratch& s) const {
    const std::size_t m = s.points.size();
    s.tangent.resize(m);
    s.across.resize(m);
    s.up.resize(m);
    for (std::size_t j = 0; j < m; ++j) {
      glm::vec3 t = s.derivatives[j];
      const float lt = glm::length(t);
      if (lt > tiny) t /= lt;
      else t = j > 0 ? s.tangent[j - 1] : glm::vec3(1, 0, 0);  // coincident trace atoms
      glm::vec3 u = s.widths[j] - glm::dot(s.widths[j], t) * t;
      float lu = glm::length(u);
      if (lu < 1e-4f && j > 0) {
        u = s.across[j - 1] - glm::dot(s.across[j - 1], t) * t;
        lu = glm::length(u);
      }
      u = lu > 1e-4f ? u / lu : any_perpendicular(t);
      if (params_.flip_correction && j > 0 && glm::dot(u, s.across[j - 1]) < 0.0f) u = -u;  // never turn over π/2 per step
      s.tangent[j] = t;
      s.across[j] = u;
      s.up[j] = glm::cross(t, u);
    }
  }

  void emit_run(const Piece& pc, const RunPlan& rp, const Scratch& s, CartoonGeometry& g) const {
    const Profile& pr = profiles_[int(rp.kind)];
    const std::uint32_t pv = std::uint32_t(pr.vertices.size()), segments = rp.k1 - rp.k0;
    // The arrow narrows linearly from arrow_width to a point; its sides lean forward by that slope.
    float lean = 0.0f;
    if (pr.scale_x) {
      float arc = 0.0f;
      for (std::uint32_t j = rp.k0; j < rp.k1; ++j) arc += glm::length(s.points[j + 1] - s.points[j]);
      lean = arc > tiny ? 0.5f * params_.arrow_width / arc : 0.0f;
    }
    glm::vec3* pos = g.positions.data();
    glm::vec3* nrm = g.normals.data();
    std::uint32_t* res = g.vertex_residue.data();
    std::uint32_t v = rp.vertex_offset;
    for (std::uint32_t j = rp.k0; j <= rp.k1; ++j) {
      const glm::vec3 c = s.points[j], t = s.tangent[j], u = s.across[j], w = s.up[j];
      const float scale = pr.scale_x ? 1.0f - float(j - rp.k0) / float(segments) : 1.0f;
      const std::uint32_t residue = topo_.residues[pc.first + segment_residue(std::min(j, rp.k1 - 1), pc.count)];
      for (const auto& pvx : pr.vertices) {
        pos[v] = c + (pvx.x * scale) * u + pvx.y * w;
        glm::vec3 n = pvx.nx * u + pvx.ny * w;
        if (lean != 0.0f && pvx.nx != 0.0f) n = glm::normalize(n + lean * t);
        nrm[v] = n;
        res[v] = residue;
        ++v;
      }
    }
    std::uint32_t* tri = g.triangles.data() + rp.index_offset;
    for (std::uint32_t seg = 0; seg < segments; ++seg) {
      const std::uint32_t a = rp.vertex_offset + seg * pv, b = a + pv;
      for (std::size_t e = 0; e < pr.edges.size(); e += 2) {
        const std::uint32_t m0 = pr.edges[e], m1 = pr.edges[e + 1];
        *tri++ = a + m0, *tri++ = a + m1, *tri++ = b + m1;
        *tri++ = a + m0, *tri++ = b + m1, *tri++ = b + m0;
      }
    }
    // Flat end caps where the cross-section changes or the piece ends: every run is closed.
    auto cap = [&](std::uint32_t j, bool front) {
      const std::uint32_t ring = rp.vertex_offset + (j - rp.k0) * pv, first = v;
      const glm::vec3 n = front ? s.tangent[j] : -s.tangent[j];
      for (std::uint8_t m : pr.outline) {
        pos[v] = pos[ring + m];
        nrm[v] = n;
        res[v] = res[ring + m];
        ++v;
      }
      for (std::uint32_t m = 1; m + 1 < pr.outline.size(); ++m) {
        *tri++ = first;
        *tri++ = front ? first + m : first + m + 1;
        *tri++ = front ? first + m + 1 : first + m;
      }
    };
    if (rp.cap_start) cap(rp.k0, false);
    if (rp.cap_end) cap(rp.k1, true);
  }

  const Molecule& mol_;
  const CartoonTopology& topo_;
  std::span<const glm::vec3> positions_;
  std::span<const SecondaryStructure> ss_;
  const CartoonParams& params_;
  Progress& progress_;
  std::array<Profile, kind_count> profiles_;
  std::vector<Piece> pieces_;
  std::vector<PiecePlan> piece_plans_;
  std::vector<RunPlan> runs_;
};

}  // namespace

void build_cartoon_into(CartoonResult& result, const Molecule& mol, const CartoonTopology& topology,
                       std::span<const glm::vec3> positions, std::span<const SecondaryStructure> ss, const CartoonParams& params,
                       Progress& progress) {
  CartoonGeometry storage = std::move(result.geometry);
  result = CartoonResult{};
  result.geometry = std::move(storage);
  result.status = capture_status([&] { CartoonBuilder(mol, topology, positions, ss, params, progress).run(result); });
  if (!result.status.ok()) {
    const Status status = result.status;
    result = CartoonResult{};  // no half-built geometry beside a failed status
    result.status = status;
  }
}

CartoonResult build_cartoon(const Molecule& mol, const CartoonTopology& topology, std::span<const glm::vec3> positions,
                            std::span<const SecondaryStructure> ss, const CartoonParams& params, Progress& progress) {
  CartoonResult result;
  build_cartoon_into(result, mol, topology, positions, ss, params, progress);
  return result;
}

CartoonResult build_cartoon(const Molecule& mol, std::span<const glm::vec3> positions, std::span<const SecondaryStructure> ss,
                            const CartoonParams& params, Progress& progress) {
  CartoonTopology topology;
  const Status status = capture_status([&] { topology = build_cartoon_topology(mol); });
  if (!status.ok()) {
    CartoonResult result;
    result.status = status;
    return result;
  }
  return build_cartoon(mol, topology, positions, ss, params, progress);
}

}  // namespace tessera::mol
