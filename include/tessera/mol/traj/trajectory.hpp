#pragma once
// The streaming trajectory interface every molecular feature reads frames through (thesis §3.4).
// A reader holds a frame-offset index (built once, O(frames) integers), never the coordinates, so
// memory stays O(atoms) however long the trajectory is. Formats live in tessera_io
// (io::open_trajectory); algorithms in tessera_mol only see this interface.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tessera/core/status.hpp"
#include "tessera/mol/traj/frame.hpp"

namespace tessera::mol {

/// Where a truncated or corrupt file stopped being readable.
struct TrajectoryDamage {
  bool damaged = false;          // false: every frame the file announces is intact
  std::size_t first_bad_frame = 0;  // frame number (0-based) that could not be read
  std::uint64_t byte_offset = 0;    // offset in the file where reading broke
  std::string message;              // "md.xtc: frame 37 at byte 123456: ..." (empty when intact)
};

class TrajectoryReader {
 public:
  virtual ~TrajectoryReader() = default;

  virtual std::size_t frame_count() const = 0;  // readable frames (up to the last good one)
  virtual std::size_t atom_count() const = 0;
  virtual const char* format() const = 0;       // "XTC", "DCD", ...
  /// Reads frame i (0-based, < frame_count()) into out, reusing its storage. Not thread-safe: one
  /// reader per thread (FrameSource serialises access). Throws tessera::Error(parse_error) with the
  /// byte offset when the frame turns out to be corrupt.
  virtual void read_frame(std::size_t i, Frame& out) = 0;

  /// Ok, or a warning saying where the file broke; frames before that point read normally.
  const TrajectoryDamage& damage() const { return damage_; }
  Status status() const {
    return damage_.damaged ? Status::error(StatusCode::parse_error, damage_.message) : Status::success();
  }

 protected:
  TrajectoryDamage damage_;
};

}  // namespace tessera::mol
