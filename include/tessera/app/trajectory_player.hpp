#pragma once
// Playback of one trajectory over a structure: the frame source (streamed, LRU + prefetch), the
// alignment / make-whole transform applied to every frame, and the clock. The timeline panel only
// calls it; analyses open readers of their own through open_trajectory_reader().
#include <filesystem>
#include <functional>
#include <memory>
#include <span>
#include <string>

#include <glm/vec3.hpp>

#include "tessera/mol/structure/molecule.hpp"
#include "tessera/mol/traj/frame.hpp"
#include "tessera/mol/traj/trajectory.hpp"

namespace tessera::mol {
class FrameSource;
}

namespace tessera::app {

/// The one way analyses (RMSD, RMSF, jobs on other threads) open a trajectory: a reader of their
/// own, checked against the structure's atom count. Throws tessera::Error naming the file.
std::unique_ptr<mol::TrajectoryReader> open_trajectory_reader(const std::filesystem::path& path, std::size_t atom_count);

struct PlaybackClock {
  bool playing = false;
  bool loop = true;          // wrap to the first frame at the end (else stop there)
  bool interpolate = false;  // blend linearly between frames while playing
  float fps = 10.0f;         // trajectory frames per second
};

class TrajectoryPlayer {
 public:
  /// Takes an opened reader (its atom count must match the structure; throws otherwise).
  TrajectoryPlayer(std::shared_ptr<const mol::Molecule> molecule, std::filesystem::path path,
                   std::unique_ptr<mol::TrajectoryReader> reader);
  ~TrajectoryPlayer();
  TrajectoryPlayer(const TrajectoryPlayer&) = delete;
  TrajectoryPlayer& operator=(const TrajectoryPlayer&) = delete;

  const std::filesystem::path& path() const { return path_; }  // absolute
  std::size_t frame_count() const;
  std::size_t frame() const { return frame_; }
  /// The frame as a real number: the shown frame plus the time played towards the next one (the
  /// haptic servo interpolates the grabbed atom from it at 1 kHz).
  double fractional_frame() const { return double(frame_) + (clock_.playing ? accumulator_s_ * clock_.fps : 0.0); }
  double time_ps() const { return current_ ? current_->time_ps : 0.0; }
  /// Positions of the frame shown now (transformed, interpolated when asked).
  std::span<const glm::vec3> positions() const { return current_->positions; }
  const mol::Frame& current() const { return *current_; }

  /// Shows frame i (clamped); direction tells the prefetcher where playback goes.
  void set_frame(std::size_t i, int direction = +1);
  /// Frame i blended linearly towards frame i+1 by t in [0,1).
  void set_frame_interpolated(std::size_t i, float t);
  /// Fit every frame to the first on a selection (empty: off). Throws for a bad selection or one
  /// of fewer than 3 atoms (the alignment stays as it was).
  void set_alignment(const std::string& selection);
  const std::string& alignment() const { return align_selection_; }
  /// Periodic make-whole of residues split across the box.
  void set_make_whole(bool on);
  bool make_whole() const { return make_whole_; }

  PlaybackClock& clock() { return clock_; }
  const PlaybackClock& clock() const { return clock_; }
  /// Moves the clock on by dt_s seconds while playing: whole frames at clock().fps, wrapping or
  /// stopping at the end, blending between frames when interpolating.
  void advance(double dt_s);

  /// Moves whenever the shown positions change (frame, interpolation, transform).
  std::uint64_t revision() const { return revision_; }
  /// What is done to every frame before it is shown (make-whole, alignment); empty when nothing.
  /// Captured by value, so a job on another thread may call it.
  const std::function<void(mol::Frame&)>& frame_transform() const { return transform_; }
  /// A reader of its own on the same file (for an analysis job).
  std::unique_ptr<mol::TrajectoryReader> open_reader() const;

 private:
  void update_transform();
  void show(std::shared_ptr<const mol::Frame> frame, std::size_t index);
  std::shared_ptr<const mol::Molecule> molecule_;
  std::filesystem::path path_;
  std::shared_ptr<mol::FrameSource> source_;
  std::shared_ptr<const mol::Frame> current_;
  std::size_t frame_ = 0;
  std::string align_selection_;
  bool make_whole_ = false;
  PlaybackClock clock_;
  double accumulator_s_ = 0.0;  // time towards the next frame
  std::function<void(mol::Frame&)> transform_;
  std::uint64_t revision_ = 0;
};

}  // namespace tessera::app
