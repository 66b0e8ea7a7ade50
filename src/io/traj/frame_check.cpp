#include "tessera/io/traj/frame_check.hpp"

#include <stdexcept>

namespace tessera::io {
namespace {

class KeptFrames final : public mol::TrajectoryReader {
 public:
  KeptFrames(std::unique_ptr<mol::TrajectoryReader> base, std::vector<std::size_t> keep)
      : base_(std::move(base)), keep_(std::move(keep)) {
    for (std::size_t k = 0; k < keep_.size(); ++k)
      if (keep_[k] >= base_->frame_count() || (k > 0 && keep_[k] <= keep_[k - 1]))
        throw Error(StatusCode::invalid_input, "keep_frames: frame list is not increasing within the trajectory");
  }
  std::size_t frame_count() const override { return keep_.size(); }
  std::size_t atom_count() const override { return base_->atom_count(); }
  const char* format() const override { return base_->format(); }
  void read_frame(std::size_t i, mol::Frame& out) override {
    if (i >= keep_.size()) throw Error(StatusCode::invalid_input, "frame index out of range");
    base_->read_frame(keep_[i], out);
  }

 private:
  std::unique_ptr<mol::TrajectoryReader> base_;
  std::vector<std::size_t> keep_;
};

}  // namespace

std::string FrameCheckResult::first_damage() const {
  if (!bad_messages.empty()) return bad_messages.front();
  return scan_damage.damaged ? scan_damage.message : std::string();
}

std::vector<std::size_t> FrameCheckResult::readable_frames() const {
  std::vector<std::size_t> out;
  out.reserve(readable_count());
  std::size_t b = 0;
  for (std::size_t i = 0; i < indexed_count; ++i) {
    if (b < bad_frames.size() && bad_frames[b] == i) { ++b; continue; }
    out.push_back(i);
  }
  return out;
}

FrameCheckResult check_frames(mol::TrajectoryReader& reader, Progress& progress) {
  FrameCheckResult r;
  r.indexed_count = reader.frame_count();
  r.scan_damage = reader.damage();
  mol::Frame f;
  try {
    for (std::size_t i = 0; i < r.indexed_count; ++i) {
      progress.check();
      try {
        reader.read_frame(i, f);
      } catch (const Cancelled&) {
        throw;
      } catch (const Error& e) {
        r.bad_frames.push_back(i);
        r.bad_messages.push_back(e.what());
      }
      progress.report((long long)i + 1, (long long)r.indexed_count);
    }
  } catch (const Cancelled&) {
    r.status = Status::cancelled();
  }
  return r;
}

std::unique_ptr<mol::TrajectoryReader> keep_frames(std::unique_ptr<mol::TrajectoryReader> reader,
                                                   std::vector<std::size_t> keep) {
  if (!reader) throw Error(StatusCode::invalid_input, "keep_frames needs a reader");
  return std::make_unique<KeptFrames>(std::move(reader), std::move(keep));
}

std::string describe_frames(const std::vector<std::size_t>& frames, std::size_t max_items) {
  std::string out;
  std::size_t items = 0, k = 0;
  while (k < frames.size()) {
    std::size_t j = k;
    while (j + 1 < frames.size() && frames[j + 1] == frames[j] + 1) ++j;
    if (items == max_items) {
      out += ", ... (" + std::to_string(frames.size()) + " frames)";
      return out;
    }
    if (!out.empty()) out += ", ";
    out += std::to_string(frames[k]);
    if (j > k) out += "-" + std::to_string(frames[j]);
    ++items;
    k = j + 1;
  }
  return out;
}

}  // namespace tessera::io
