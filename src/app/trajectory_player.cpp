#include "tessera/app/trajectory_player.hpp"

#include <algorithm>
#include <optional>

#include "tessera/core/status.hpp"
#include "tessera/io/traj/open_trajectory.hpp"
#include "tessera/mol/analysis/align.hpp"
#include "tessera/mol/selection/selection.hpp"
#include "tessera/mol/traj/frame_cache.hpp"

namespace tessera::app {

namespace {

void check_atoms(const std::filesystem::path& path, std::size_t file_atoms, std::size_t structure_atoms) {
  if (file_atoms != structure_atoms)
    throw Error(StatusCode::invalid_input, path.string() + ": trajectory has " + std::to_string(file_atoms) + " atoms, the structure " +
                                               std::to_string(structure_atoms));
}

}  // namespace

std::unique_ptr<mol::TrajectoryReader> open_trajectory_reader(const std::filesystem::path& path, std::size_t atom_count) {
  auto reader = io::open_trajectory(path, atom_count);
  check_atoms(path, reader->atom_count(), atom_count);
  return reader;
}

TrajectoryPlayer::TrajectoryPlayer(std::shared_ptr<const mol::Molecule> molecule, std::filesystem::path path,
                                   std::unique_ptr<mol::TrajectoryReader> reader)
    : molecule_(std::move(molecule)), path_(std::filesystem::absolute(path)) {
  check_atoms(path, reader->atom_count(), molecule_->atom_count());
  source_ = std::make_shared<mol::FrameSource>(std::move(reader));
  show(source_->request(0), 0);
}

TrajectoryPlayer::~TrajectoryPlayer() = default;

std::size_t TrajectoryPlayer::frame_count() const { return source_->frame_count(); }

std::unique_ptr<mol::TrajectoryReader> TrajectoryPlayer::open_reader() const {
  return open_trajectory_reader(path_, molecule_->atom_count());
}

void TrajectoryPlayer::show(std::shared_ptr<const mol::Frame> frame, std::size_t index) {
  current_ = std::move(frame);
  frame_ = index;
  ++revision_;
}

void TrajectoryPlayer::set_frame(std::size_t i, int direction) {
  i = std::min(i, source_->frame_count() - 1);
  if (i == frame_ && current_ && current_->index == i) return;
  show(source_->request(i, direction), i);
}

void TrajectoryPlayer::set_frame_interpolated(std::size_t i, float t) {
  const std::size_t last = source_->frame_count() - 1;
  i = std::min(i, last);
  if (t <= 0.0f || i == last) {
    set_frame(i, +1);
    return;
  }
  auto a = source_->request(i, +1), b = source_->request(i + 1, +1);
  auto f = std::make_shared<mol::Frame>();
  mol::interpolate(*a, *b, t, *f);
  f->index = std::size_t(-1);  // not a frame of the file: set_frame(i) must fetch frame i again
  show(std::move(f), i);
}

void TrajectoryPlayer::advance(double dt_s) {
  const std::size_t count = source_->frame_count();
  if (!clock_.playing || count < 2) return;
  accumulator_s_ += dt_s;
  const double step = 1.0 / std::max(0.1f, clock_.fps);
  std::size_t next = frame_;
  while (accumulator_s_ >= step) {
    accumulator_s_ -= step;
    ++next;
  }
  if (next >= count) {
    if (clock_.loop) {
      next = 0;
    } else {
      next = count - 1;
      clock_.playing = false;
    }
  }
  if (clock_.interpolate) set_frame_interpolated(next, float(accumulator_s_ / step));
  else set_frame(next, +1);
}

void TrajectoryPlayer::set_alignment(const std::string& selection) {
  const std::string old = align_selection_;
  align_selection_ = selection;
  try {
    update_transform();
  } catch (...) {
    align_selection_ = old;
    update_transform();
    throw;
  }
}

void TrajectoryPlayer::set_make_whole(bool on) {
  make_whole_ = on;
  update_transform();
}

void TrajectoryPlayer::update_transform() {
  std::vector<std::uint32_t> groups;
  if (make_whole_) groups = mol::residue_groups(*molecule_);
  std::optional<mol::FrameAligner> aligner;
  if (!align_selection_.empty()) {
    auto atoms = mol::Selection(align_selection_).evaluate(*molecule_);
    if (atoms.size() < 3) throw Error(StatusCode::invalid_input, "alignment selection \"" + align_selection_ + "\" has fewer than 3 atoms");
    source_->set_transform({});
    auto first = std::make_shared<mol::Frame>(*source_->request(0));
    if (make_whole_) mol::make_whole(*first, groups);
    aligner.emplace(first->positions, atoms);
  }
  if (!make_whole_ && !aligner) {
    transform_ = {};
  } else {
    // Runs on the prefetch thread (and a haptic grab's path job): everything captured by value.
    transform_ = [groups, aligner, whole = make_whole_](mol::Frame& f) {
      if (whole) mol::make_whole(f, groups);
      if (aligner) (*aligner)(f);
    };
  }
  source_->set_transform(transform_);
  show(source_->request(frame_), frame_);
}

}  // namespace tessera::app
