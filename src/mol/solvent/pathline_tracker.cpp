// Streaming pathline tracking over one frame block (pathline_blocks.hpp): the state machine of
// thesis §3.6.2's pathline extraction (visits, extension before entry from a ring and after exit,
// unwrapping by minimum image between consecutive frames), run over the block and its overlap.
#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "mol/solvent/solvent_molecules.hpp"
#include "tessera/mol/solvent/pathline_blocks.hpp"

namespace tessera::mol {
namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

// Frames the extension may reach before entry / after exit (0 = no extension).
std::size_t extension_limit(const PathlineParams& p) {
  return p.extend_frames > 0 ? p.extend_frames : (p.extend_angstrom > 0.0 ? p.extend_max_frames : 0);
}

// Is the geometric ROI's bounding box clear of the cell's bounding box (frame 0)?
bool outside_cell(const Roi& roi, const Box& cell) {
  glm::dvec3 lo, hi;
  if (!cell.present || !roi.bounds(lo, hi)) return false;
  const glm::dmat3 m(cell.matrix());
  glm::dvec3 clo(std::numeric_limits<double>::max()), chi(-std::numeric_limits<double>::max());
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 corner = double(c & 1) * m[0] + double((c >> 1) & 1) * m[1] + double((c >> 2) & 1) * m[2];
    clo = glm::min(clo, corner), chi = glm::max(chi, corner);
  }
  for (int k = 0; k < 3; ++k)
    if (hi[k] < clo[k] || lo[k] > chi[k]) return true;
  return false;
}

// One frame at a time, in order from reads.begin. Frames before the block (warm-up) only set
// the state the block's first frame needs; frames after it only finish after-extensions.
class BlockTracker {
 public:
  BlockTracker(const Molecule& mol, const Roi& roi, const PathlineParams& params, const detail::SolventMolecules& solvent,
               FrameBlock block, FrameBlock reads, PathlineBlock& out)
      : mol_(mol), roi_(roi), solvent_(solvent), block_(block), reads_(reads), out_(out), nmol_(solvent.size()),
        persist_(params.persist), limit_(extension_limit(params)),
        length_(params.extend_angstrom > 0.0 ? params.extend_angstrom : std::numeric_limits<double>::infinity()),
        unwrap_all_(limit_ > 0), ring_(limit_ * nmol_), raw_(nmol_), unwrapped_(nmol_), last_inside_(nmol_, kNone),
        inside_(roi.geometric() ? 0 : nmol_, 0), track_of_(nmol_, -1) {
    // With an extension the next block unwraps from its own first read frame: hand it the shift there.
    if (unwrap_all_ && block.end < out.frames) {
      out.next_start = block_reads({block.end, block.end + 1}, out.frames, params).begin;
      out.handoff.resize(nmol_);
    }
  }

  bool extending() const { return extending_count_ > 0; }

  void frame(std::size_t f, const Frame& frame) {
    if (f == block_.begin) begin_block();
    if (f == block_.end) end_block();
    record_times(f, frame);
    const PeriodicCell cell(frame.box);
    // With an extension every molecule is unwrapped each frame (the look-back ring needs them);
    // without, only the molecules on a path are (a path's unwrapping starts where it enters).
    if (unwrap_all_)
      for (std::size_t m = 0; m < nmol_; ++m) {
        const glm::dvec3 p(frame.positions[solvent_.first_atom[m]]);
        unwrapped_[m] = f == reads_.begin ? p : unwrapped_[m] + cell.minimum_image(p - raw_[m]);
        raw_[m] = p;
        if (f == out_.next_start && !out_.handoff.empty()) out_.handoff[m] = unwrapped_[m] - p;
      }
    if (!roi_.geometric()) {
      std::fill(inside_.begin(), inside_.end(), 0);
      std::vector<std::int32_t>& of_atom = molecule_of_atom();
      for (std::uint32_t a : roi_.compiled()->evaluate(mol_, frame.positions, frame.box.present ? &frame.box : nullptr))
        if (of_atom[a] >= 0) inside_[std::size_t(of_atom[a])] = 1;
    }
    const bool warm = f < block_.begin, post = f >= block_.end;
    for (std::size_t m = 0; m < nmol_; ++m) {
      const glm::vec3& pf = frame.positions[solvent_.first_atom[m]];
      const bool in = roi_.geometric() ? roi_.contains(glm::dvec3(pf), cell) : inside_[m] != 0;
      Track* t = track_of_[m] >= 0 ? &tracks_[std::size_t(track_of_[m])] : nullptr;
      if (post) {  // the next block owns entries from here; only after-extensions go on
        if (t && t->extending) in ? close(*t) : extend(*t, m);
        continue;
      }
      if (!unwrap_all_ && t && t->in_visit) {
        const glm::dvec3 p(pf);
        unwrapped_[m] += cell.minimum_image(p - raw_[m]);
        raw_[m] = p;
      }
      if (in) {
        if (!t) t = &new_track(std::uint32_t(m));
        if (!t->in_visit) enter(*t, m, f, glm::dvec3(pf), warm);
        t->path.last_frame = f;
        if (!warm) t->path.positions.push_back(unwrapped_[m]);
        last_inside_[m] = f;
      } else if (t) {
        if (t->in_visit) {
          t->in_visit = false;
          t->extending = limit_ > 0 && !warm;  // an extension after a warm-up exit is the previous block's
          extending_count_ += t->extending;
          t->after_frames = 0;
          t->after_length = 0.0;
          if (!t->extending) close(*t);
        }
        if (t->extending) extend(*t, m);
      }
    }
    if (limit_ > 0)
      for (std::size_t m = 0; m < nmol_; ++m) ring_[(f % limit_) * nmol_ + m] = unwrapped_[m];
  }

  /// After the last frame read (the trajectory's end, the overlap's end, or a failed read).
  void finish(bool read_all) {
    if (read_all && !ended_ && block_.end < out_.frames) end_block();
    for (Track& t : tracks_)
      if (t.in_visit || t.extending) close(t);
  }

 private:
  struct Track {
    std::uint32_t molecule = 0;
    bool in_visit = false;        // inside the ROI at the last frame
    bool extending = false;       // after exit, still recording the after-extension
    std::size_t after_frames = 0; // frames recorded after exit
    double after_length = 0.0;    // Å recorded after exit
    PartialVisit path;
  };

  Track& new_track(std::uint32_t m) {
    track_of_[m] = std::int32_t(tracks_.size());
    tracks_.emplace_back();
    tracks_.back().molecule = m;
    return tracks_.back();
  }

  // A visit starts at frame f: the before-extension from the ring, not back into the molecule's
  // previous visit, not before frame 0 (the ring holds the block's overlap, so it reaches back).
  void enter(Track& t, std::size_t m, std::size_t f, const glm::dvec3& p, bool warm) {
    if (t.extending) close(t);
    if (!unwrap_all_) unwrapped_[m] = raw_[m] = p;
    t.path = PartialVisit{};
    t.path.molecule = t.molecule;
    t.path.first_frame = f;
    t.path.path_first_frame = f;
    t.in_visit = true;
    if (warm) return;  // the block's own visits only
    std::vector<glm::dvec3> before;
    double len = 0.0;
    glm::dvec3 last = unwrapped_[m];
    for (std::size_t k = 1; k <= limit_ && k <= f && len < length_; ++k) {
      const std::size_t g = f - k;
      if (last_inside_[m] != kNone && g <= last_inside_[m]) break;
      const glm::dvec3 q = ring_[(g % limit_) * nmol_ + m];
      len += glm::length(q - last);
      last = q;
      before.push_back(q);
    }
    t.path.path_first_frame = f - before.size();
    t.path.positions.assign(before.rbegin(), before.rend());
  }

  void extend(Track& t, std::size_t m) {
    // An open_start part that leaves at once has no position yet: the previous one is its anchor.
    const glm::dvec3 prev = t.path.positions.empty() ? t.path.anchor : t.path.positions.back();
    t.path.positions.push_back(unwrapped_[m]);
    t.after_length += glm::length(unwrapped_[m] - prev);
    if (++t.after_frames >= limit_ || t.after_length >= length_) close(t);
  }

  // A visit begun and ended in this block is final: one shorter than persist is dropped here, so
  // memory holds the kept paths (and the open parts, whose length only the stitch knows).
  void close(Track& t) {
    extending_count_ -= t.extending;
    t.extending = false;
    t.in_visit = false;
    const bool whole = !t.path.open_start && !t.path.open_end;
    if (begun_ && !(whole && t.path.last_frame - t.path.first_frame + 1 < persist_)) out_.visits.push_back(std::move(t.path));
    t.path = PartialVisit{};
  }

  // Visits inside at begin − 1 go on as open_start parts; extensions under way are the previous block's.
  void begin_block() {
    begun_ = true;
    if (block_.begin == reads_.begin) return;
    for (Track& t : tracks_) {
      t.extending = false;
      if (!t.in_visit) continue;
      t.path = PartialVisit{};
      t.path.molecule = t.molecule;
      t.path.first_frame = block_.begin;
      t.path.last_frame = block_.begin - 1;
      t.path.path_first_frame = block_.begin;
      t.path.open_start = true;
      t.path.anchor = unwrapped_[t.molecule];  // frame begin − 1: not yet moved on
    }
    extending_count_ = 0;
  }

  // Visits inside at end − 1 are handed on open; the next block continues them.
  void end_block() {
    ended_ = true;
    for (Track& t : tracks_)
      if (t.in_visit) {
        t.path.open_end = true;
        close(t);
      }
  }

  void record_times(std::size_t f, const Frame& frame) {
    if (f == 0) {
      out_.time0_ps = frame.time_ps;
      if (block_.begin == 0 && roi_.geometric() && outside_cell(roi_, frame.box))
        out_.warnings.push_back(std::string("the ROI (").append(roi_.describe()).append(") lies outside the periodic cell of frame 0"));
    } else if (f == 1) {
      out_.time1_ps = frame.time_ps;
    }
  }

  std::vector<std::int32_t>& molecule_of_atom() {
    if (of_atom_.empty()) {
      of_atom_.assign(mol_.atom_count(), -1);
      for (std::size_t m = 0; m < nmol_; ++m) {
        const Residue& r = mol_.residues[solvent_.residue[m]];
        for (std::uint32_t a = r.first_atom; a < r.first_atom + r.atom_count; ++a) of_atom_[a] = std::int32_t(m);
      }
    }
    return of_atom_;
  }

  const Molecule& mol_;
  const Roi& roi_;
  const detail::SolventMolecules& solvent_;
  FrameBlock block_, reads_;
  PathlineBlock& out_;
  std::size_t nmol_, persist_, limit_;
  double length_;                       // Å budget of an extension (infinite: frames only)
  bool unwrap_all_;
  std::vector<glm::dvec3> ring_;        // ring_[(frame % limit_) * nmol_ + m]: unwrapped first atom
  std::vector<glm::dvec3> raw_, unwrapped_;
  std::vector<std::size_t> last_inside_;  // per molecule: last frame inside (where its previous visit ended)
  std::vector<std::uint8_t> inside_;    // selection ROI: per molecule, this frame
  std::vector<std::int32_t> of_atom_;   // selection ROI: atom -> solvent molecule (−1: not solvent)
  std::vector<Track> tracks_;           // molecules that entered at least once
  std::vector<std::int32_t> track_of_;  // molecule -> index into tracks_
  std::size_t extending_count_ = 0;
  bool begun_ = false, ended_ = false;
};

}  // namespace

std::vector<FrameBlock> split_frames(std::size_t frames, std::size_t count) {
  count = std::max<std::size_t>(count, 1);
  std::vector<FrameBlock> blocks(count);
  const std::size_t base = frames / count, extra = frames % count;
  std::size_t at = 0;
  for (std::size_t k = 0; k < count; ++k) {
    blocks[k].begin = at;
    at += base + (k < extra ? 1 : 0);
    blocks[k].end = at;
  }
  return blocks;
}

FrameBlock block_reads(FrameBlock block, std::size_t frames, const PathlineParams& params) {
  if (block.empty()) return {block.begin, block.begin};
  const std::size_t limit = extension_limit(params), before = std::max<std::size_t>(limit, 1);
  return {block.begin >= before ? block.begin - before : 0, std::min(frames, block.end + limit)};
}

PathlineBlock track_pathline_block(const Molecule& mol, TrajectoryReader& reader, const Roi& roi,
                                   const PathlineParams& params, FrameBlock block, Progress& progress) {
  PathlineBlock out;
  out.block = block;
  const std::size_t n = reader.frame_count();
  out.frames = n;
  if (params.persist == 0) {
    out.status = Status::error(StatusCode::invalid_input, "pathlines: persist must be at least 1 frame");
    return out;
  }
  if (reader.atom_count() != mol.atom_count()) {
    out.status = Status::error(StatusCode::invalid_input, std::string("pathlines: the trajectory has ")
                                                              .append(std::to_string(reader.atom_count()))
                                                              .append(" atoms, the structure ")
                                                              .append(std::to_string(mol.atom_count())));
    return out;
  }
  const detail::SolventMolecules solvent = detail::solvent_molecules(mol, params.solvent);
  if (!solvent.status.ok()) {
    out.status = solvent.status;
    return out;
  }
  out.solvent_molecules = solvent.size();
  if (block.begin > block.end || block.end > n) {
    out.status = Status::error(StatusCode::invalid_input, std::string("pathlines: frame block [")
                                                              .append(std::to_string(block.begin)).append(", ")
                                                              .append(std::to_string(block.end)).append(") lies outside the trajectory's ")
                                                              .append(std::to_string(n)).append(" frames"));
    return out;
  }
  const FrameBlock reads = block_reads(block, n, params);
  std::size_t f = reads.begin;
  Status pass;
  if (!block.empty()) {
    BlockTracker tracker(mol, roi, params, solvent, block, reads, out);
    Frame frame;
    pass = capture_status([&]() -> Status {
      for (; f < reads.end; ++f) {
        if (f >= block.end && !tracker.extending()) break;  // the overlap after the block is only for extensions
        progress.check();
        reader.read_frame(f, frame);
        if (frame.positions.size() != mol.atom_count())
          return Status::error(StatusCode::invalid_input,
                               std::string("pathlines: frame ").append(std::to_string(f)).append(" has ")
                                   .append(std::to_string(frame.positions.size())).append(" atoms, the structure ")
                                   .append(std::to_string(mol.atom_count())).append("; paths up to frame ")
                                   .append(f == 0 ? std::string("none") : std::to_string(f - 1)));
        tracker.frame(f, frame);
        progress.report((long long)(f - reads.begin + 1), (long long)(reads.end - reads.begin));
      }
      return Status::success();
    });
    tracker.finish(pass.ok());
  }
  out.frames_end = pass.ok() ? reads.end : f;
  if (!pass.ok()) {
    out.status = pass;
    if (pass.code == StatusCode::parse_error)
      out.status.message.append(f == 0 ? std::string("; no frame read") : std::string("; paths up to frame ").append(std::to_string(f - 1)));
  } else if (block.end == n && !reader.status().ok()) {  // the file broke after its last readable frame
    out.status = reader.status();
    out.status.message.append("; paths up to frame ").append(std::to_string(n == 0 ? 0 : n - 1));
  }
  return out;
}

}  // namespace tessera::mol
