#pragma once
// Finding every frame of a trajectory that cannot be read, and reading around them: what
// `mol info` reports and what `--skip-bad-frames` uses (docs/trajectory.md, "Damaged files").
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/mol/traj/trajectory.hpp"

namespace tessera::io {

struct FrameCheckResult {
  std::size_t indexed_count = 0;           // frames the reader's index holds (frame_count())
  std::vector<std::size_t> bad_frames;     // of those, the ones that fail to decode (0-based, increasing)
  std::vector<std::string> bad_messages;   // the error of each ("md.xtc: frame 7 at byte 1234: ...")
  mol::TrajectoryDamage scan_damage;       // where the index scan stopped, when it did: frames from
                                           // scan_damage.first_bad_frame on are not in the index
  Status status;                           // ok or cancelled

  std::size_t readable_count() const { return indexed_count - bad_frames.size(); }
  bool damaged() const { return scan_damage.damaged || !bad_frames.empty(); }
  /// The earliest damage as one located message, empty when there is none.
  std::string first_damage() const;
  /// Indices of the frames that read (what keep_frames takes).
  std::vector<std::size_t> readable_frames() const;
};

/// Reads every indexed frame once (O(atoms) memory) and notes the ones that throw.
FrameCheckResult check_frames(mol::TrajectoryReader& reader, Progress& progress = Progress::none());

/// A reader over frames `keep` of `reader` only (increasing indices < reader->frame_count()):
/// frame i of it is frame keep[i] of the file, and Frame::index keeps the file's number. Its
/// damage() is empty; whoever chose `keep` reports what was left out.
std::unique_ptr<mol::TrajectoryReader> keep_frames(std::unique_ptr<mol::TrajectoryReader> reader,
                                                   std::vector<std::size_t> keep);

/// "3, 7, 9-12, 40" (ranges joined), at most `max_items` items, then ", ... (N frames)".
std::string describe_frames(const std::vector<std::size_t>& frames, std::size_t max_items = 10);

}  // namespace tessera::io
