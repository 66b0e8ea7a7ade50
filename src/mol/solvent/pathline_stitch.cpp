// Joins frame blocks' partial visits into the one-pass PathlineResult (pathline_blocks.hpp).
// Positions are moved onto the one-pass unwrapping by a per-molecule shift: for a visit handed on
// open, the joined path's position at begin − 1 minus the part's anchor; for a visit of the
// block's own with an extension, the shift chained through the blocks' handoffs; without
// extension none (a path's unwrapping starts at its entry in both). The shifts are sums of whole
// cell vectors of float cells added to float positions, exact in double (docs/pathlines_mpi.md),
// so the stitched positions are the one-pass ones bit for bit.
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <map>
#include <string_view>

#include <glm/geometric.hpp>

#include "mol/solvent/solvent_molecules.hpp"
#include "tessera/mol/solvent/pathline_blocks.hpp"

namespace tessera::mol {
namespace {

double polyline_length(const std::vector<glm::vec3>& p) {
  double s = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) s += glm::length(glm::dvec3(p[i]) - glm::dvec3(p[i - 1]));
  return s;
}

// Messages are appended, not chained with operator+ (GCC 12's false -Wrestrict).
std::string cat(std::initializer_list<std::string_view> parts) {
  std::string s;
  for (std::string_view p : parts) s.append(p);
  return s;
}

std::string range_text(std::size_t a, std::size_t b) { return cat({"[", std::to_string(a), ", ", std::to_string(b), ")"}); }

Status refuse(std::string_view what) { return Status::error(StatusCode::invalid_input, cat({"pathline blocks: ", what})); }

}  // namespace

PathlineResult stitch_blocks(const Molecule& mol, const PathlineParams& params, std::vector<PathlineBlock> blocks) {
  PathlineResult result;
  if (params.persist == 0) {
    result.status = Status::error(StatusCode::invalid_input, "pathlines: persist must be at least 1 frame");
    return result;
  }
  if (blocks.empty()) {
    result.status = refuse("none given");
    return result;
  }
  std::stable_sort(blocks.begin(), blocks.end(), [](const PathlineBlock& a, const PathlineBlock& b) {
    return a.block.begin != b.block.begin ? a.block.begin < b.block.begin : a.block.end < b.block.end;
  });
  // Input errors (counts, selection, the block itself) are the same in every block: the first says it.
  for (const PathlineBlock& b : blocks)
    if (b.status.code == StatusCode::invalid_input && b.frames_end == 0 && b.visits.empty() && b.solvent_molecules == 0) {
      result.status = b.status;
      return result;
    }
  const std::size_t frames = blocks.front().frames, nmol = blocks.front().solvent_molecules;
  const detail::SolventMolecules solvent = detail::solvent_molecules(mol, params.solvent);
  if (!solvent.status.ok()) {
    result.status = solvent.status;
    return result;
  }
  for (const PathlineBlock& b : blocks)
    if (b.frames != frames || b.solvent_molecules != nmol || nmol != solvent.size()) {
      result.status = refuse(cat({"the blocks disagree on the trajectory (", std::to_string(b.frames), " frames, ",
                                  std::to_string(b.solvent_molecules), " solvent molecules; first block ", std::to_string(frames),
                                  ", ", std::to_string(nmol), "; the structure has ", std::to_string(solvent.size()), ")"}));
      return result;
    }
  result.solvent_molecules = nmol;
  result.frames = frames;

  // The blocks must tile [0, frames); the first failed one (frame order) ends the result there.
  std::vector<PathlineBlock*> used;
  std::size_t cursor = 0;
  for (PathlineBlock& b : blocks) {
    if (b.block.empty()) {
      if (!b.status.ok() && result.status.ok()) result.status = b.status;  // e.g. damage reported by an empty last block
      continue;
    }
    if (!result.status.ok()) break;
    if (b.block.begin != cursor) {
      result.status = refuse(b.block.begin > cursor ? cat({"frames ", range_text(cursor, b.block.begin), " are in no block"})
                                                    : cat({"blocks overlap at frame ", std::to_string(b.block.begin)}));
      return result;
    }
    cursor = b.block.end;
    used.push_back(&b);
    if (!b.status.ok()) {
      result.status = b.status;
      result.frames = std::min(b.frames_end, frames);
    }
  }
  if (result.status.ok() && cursor != frames) {
    result.status = refuse(cat({"frames ", range_text(cursor, frames), " are in no block"}));
    return result;
  }
  for (const PathlineBlock* b : used)
    result.warnings.insert(result.warnings.end(), b->warnings.begin(), b->warnings.end());
  double time0 = std::nan(""), time1 = std::nan("");
  for (const PathlineBlock& b : blocks) {
    if (std::isnan(time0)) time0 = b.time0_ps;
    if (std::isnan(time1)) time1 = b.time1_ps;
  }
  if (result.frames >= 2 && !std::isnan(time0) && !std::isnan(time1)) result.frame_dt_ps = time1 - time0;

  // Join in frame order. open[m]: index of molecule m's visit still going on, or −1.
  const bool chained = !used.empty() && !used.front()->handoff.empty();
  std::vector<glm::dvec3> shift(chained ? nmol : 0, glm::dvec3(0.0));
  std::vector<PartialVisit> whole;
  std::vector<std::int64_t> open(nmol, -1);
  for (std::size_t k = 0; k < used.size(); ++k) {
    PathlineBlock& b = *used[k];
    for (PartialVisit& p : b.visits) {
      if (p.molecule >= nmol) {
        result.status = refuse(cat({"a visit names solvent molecule ", std::to_string(p.molecule), " of ", std::to_string(nmol)}));
        return result;
      }
      if (p.open_start) {
        if (open[p.molecule] < 0 || whole[std::size_t(open[p.molecule])].positions.empty()) {
          result.status = refuse(cat({"block ", range_text(b.block.begin, b.block.end), " continues a visit of molecule ",
                                      std::to_string(p.molecule), " that the block before did not hand on"}));
          return result;
        }
        PartialVisit& w = whole[std::size_t(open[p.molecule])];
        const glm::dvec3 d = w.positions.back() - p.anchor;
        for (const glm::dvec3& q : p.positions) w.positions.push_back(q + d);
        w.last_frame = std::max(w.last_frame, p.last_frame);
        w.open_end = p.open_end;
        if (!p.open_end) open[p.molecule] = -1;
        continue;
      }
      whole.push_back(std::move(p));
      if (chained)
        for (glm::dvec3& q : whole.back().positions) q += shift[p.molecule];
      if (p.open_end) open[p.molecule] = std::int64_t(whole.size() - 1);
    }
    if (chained && k + 1 < used.size()) {
      if (b.handoff.size() != nmol || b.next_start != block_reads(used[k + 1]->block, frames, params).begin) {
        result.status = refuse(cat({"block ", range_text(b.block.begin, b.block.end), " hands no unwrapping shift to the next block"}));
        return result;
      }
      for (std::size_t m = 0; m < nmol; ++m) shift[m] += b.handoff[m];
    }
  }

  // Persist after joining: a visit's length is known only now.
  std::stable_sort(whole.begin(), whole.end(), [](const PartialVisit& a, const PartialVisit& b) {
    return a.molecule != b.molecule ? a.molecule < b.molecule : a.first_frame < b.first_frame;
  });
  std::map<std::uint32_t, SolventPath> kept;
  for (PartialVisit& p : whole) {
    if (p.last_frame - p.first_frame + 1 < params.persist) continue;
    Pathline v;
    v.first_frame = p.first_frame;
    v.last_frame = p.last_frame;
    v.path_first_frame = p.path_first_frame;
    v.positions.reserve(p.positions.size());
    for (const glm::dvec3& q : p.positions) v.positions.push_back(glm::vec3(q));
    v.length_angstrom = polyline_length(v.positions);
    kept[p.molecule].visits.push_back(std::move(v));
  }
  const double dt = result.frame_dt_ps;
  double total_frames = 0.0;
  for (auto& [m, sp] : kept) {
    const Residue& r = mol.residues[solvent.residue[m]];
    sp.residue = solvent.residue[m];
    sp.resid = r.resid;
    sp.resname = r.name;
    for (const Pathline& p : sp.visits) {
      sp.residence_ps += double(p.frames()) * dt;
      sp.path_length_angstrom += p.length_angstrom;
      total_frames += double(p.frames());
      ++result.path_count;
      if (p.first_frame > 0) ++result.entries;
      if (p.last_frame + 1 < result.frames) ++result.exits;
    }
    result.molecules.push_back(std::move(sp));
  }
  result.molecule_count = result.molecules.size();
  result.mean_residence_ps = result.path_count ? total_frames / double(result.path_count) * dt : 0.0;
  return result;
}

}  // namespace tessera::mol
