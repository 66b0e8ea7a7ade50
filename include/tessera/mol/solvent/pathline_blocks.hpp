#pragma once
// Pathline tracking over one block of frames, and the stitch that joins the blocks of a
// trajectory into exactly the PathlineResult one pass gives (docs/pathlines_mpi.md). This is how
// `tessera mol pathlines` runs on several processes: each tracks its own frame block, one
// stitches. No communication here; the blocks are plain data (pathline_block_codec.hpp turns
// them into bytes).
//
// A block [begin, end) owns the visits whose frames lie in it. Its tracker also reads an
// overlap: max(1, L) frames before begin (the look-back ring of the extension, whether a molecule
// was inside at begin − 1, where its previous visit ended) and up to L frames after end (to finish
// after-extensions of visits that left inside the block); L = the extension's frame limit.
// A visit still inside at end − 1 is handed on open; the next block continues it.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/mol/solvent/pathlines.hpp"
#include "tessera/mol/solvent/roi.hpp"
#include "tessera/mol/structure/molecule.hpp"
#include "tessera/mol/traj/trajectory.hpp"

namespace tessera::mol {

struct FrameBlock {
  std::size_t begin = 0, end = 0;  // frames [begin, end), 0-based
  bool empty() const { return end <= begin; }
  bool operator==(const FrameBlock&) const = default;
};

/// `frames` split into `count` consecutive blocks differing by at most one frame, in order
/// (blocks are empty when count > frames). count 0 counts as 1.
std::vector<FrameBlock> split_frames(std::size_t frames, std::size_t count);

/// The frames block's tracker reads: the block plus its overlap (see above), clamped to the trajectory.
FrameBlock block_reads(FrameBlock block, std::size_t frames, const PathlineParams& params);

/// A visit as one block saw it. Positions are block-local: unwrapped from the first frame the
/// block read (or from the entry, without extension); the stitch moves them onto the one-pass
/// unwrapping.
struct PartialVisit {
  std::uint32_t molecule = 0;        // solvent molecule index (order of the solvent selection)
  std::size_t first_frame = 0;       // first inside frame (the block's begin when open_start)
  std::size_t last_frame = 0;        // last inside frame (begin − 1 when open_start and it left at begin)
  std::size_t path_first_frame = 0;  // frame of positions[0]
  bool open_start = false;           // inside at begin − 1: continues the previous block's open_end visit
  bool open_end = false;             // inside at end − 1 (end < frames): the next block goes on with it
  glm::dvec3 anchor{0.0};            // open_start: block-local unwrapped position at begin − 1 (joins the two parts)
  std::vector<glm::dvec3> positions; // Å, block-local unwrapped, one per frame from path_first_frame
};

/// What one block hands to the stitch.
struct PathlineBlock {
  FrameBlock block;                  // the frames it owns
  std::size_t frames = 0;            // the trajectory's frame count (every block must agree)
  std::size_t solvent_molecules = 0; // molecules the solvent selection picked
  std::size_t frames_end = 0;        // frames up to here were read (< block_reads().end after a failed read)
  double time0_ps = std::numeric_limits<double>::quiet_NaN();  // time of frame 0, when this block read it
  double time1_ps = std::numeric_limits<double>::quiet_NaN();  // time of frame 1, when this block read it
  std::vector<PartialVisit> visits;  // open parts, and the block's whole visits at least persist frames long
  // With an extension every molecule is unwrapped from the block's first read frame: the next
  // block starts its own unwrapping at next_start, and handoff[m] is this block's unwrapped
  // position of molecule m there minus the raw one (the lattice shift the next block inherits).
  std::size_t next_start = 0;
  std::vector<glm::dvec3> handoff;   // per solvent molecule; empty without extension or for the last block
  std::vector<std::string> warnings; // e.g. the ROI lies outside the cell (the block owning frame 0)
  Status status;                     // ok, or the reason tracking stopped (as extract_pathlines)
};

/// Tracks the visits of `block` (reading block_reads(block) from reader). Errors as
/// extract_pathlines, in status; a block outside the trajectory is invalid_input. An empty block
/// reads nothing.
PathlineBlock track_pathline_block(const Molecule& mol, TrajectoryReader& reader, const Roi& roi,
                                   const PathlineParams& params, FrameBlock block,
                                   Progress& progress = Progress::none());

/// Joins the blocks of one trajectory (any order; empty blocks are ignored) into the result of a
/// single pass: open visits joined and their paths moved onto one unwrapping, persist applied,
/// entries / exits / statistics. Blocks that leave gaps, overlap or disagree (frame counts,
/// molecules, parameters) give invalid_input. The first failed block (in frame order) gives the status.
PathlineResult stitch_blocks(const Molecule& mol, const PathlineParams& params, std::vector<PathlineBlock> blocks);

}  // namespace tessera::mol
