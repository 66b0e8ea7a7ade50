#include <algorithm>
#include <cctype>
#include <cmath>

#include "io/traj/readers.hpp"
#include "tessera/core/status.hpp"

namespace tessera::io {
namespace traj {

FrameIndex load_or_build_index(const BinaryFile& file, const TrajectoryOpenOptions& opt, const char* tag,
                               const std::function<FrameIndex()>& build) {
  std::filesystem::path cache;
  if (opt.use_index_cache) {
    cache = index_cache_path(file, opt.cache_dir, tag);
    if (auto cached = load_index(cache, file)) return std::move(*cached);
  }
  FrameIndex index = build();
  if (opt.use_index_cache) save_index(cache, file, index);
  return index;
}

void mark_damage(FrameIndex& index, const BinaryFile& file, std::size_t frame, std::uint64_t offset,
                 const std::string& what) {
  index.damage.damaged = true;
  index.damage.first_bad_frame = frame;
  index.damage.byte_offset = offset;
  index.damage.message = file.name() + ": frame " + std::to_string(frame) + " at byte " + std::to_string(offset) +
                         ": " + what + "; " + std::to_string(frame) + " good frame(s) before it";
}

bool accept_scanned_frame(FrameIndex& index, const BinaryFile& file, std::uint64_t offset, std::uint64_t natoms,
                          std::uint64_t bytes, const char* error) {
  const std::size_t frame = index.offsets.size();
  if (error) {
    mark_damage(index, file, frame, offset, error);
    return false;
  }
  if (frame == 0) {
    index.atom_count = natoms;
  } else if (natoms != index.atom_count) {
    mark_damage(index, file, frame, offset, "atom count differs from frame 0");
    return false;
  }
  if (offset + bytes > file.size()) {
    mark_damage(index, file, frame, offset, "file ends inside the frame (truncated)");
    return false;
  }
  index.offsets.push_back(offset);
  return true;
}

void throw_frame_error(const BinaryFile& file, std::size_t frame, std::uint64_t offset, const std::string& what) {
  throw ParseError(SourceLocation{file.path().string()},
                   "frame " + std::to_string(frame) + " at byte " + std::to_string(offset) + ": " + what);
}

void check_finite_positions(const BinaryFile& file, std::size_t frame, std::uint64_t offset,
                            const std::vector<glm::vec3>& positions) {
  const float* v = &positions.data()->x;
  const std::size_t n = 3 * positions.size();
  bool bad = false;
  for (std::size_t k = 0; k < n; ++k) bad |= !std::isfinite(v[k]);
  if (!bad) return;
  for (std::size_t a = 0; a < positions.size(); ++a)
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(positions[a][c]))
        throw_frame_error(file, frame, offset,
                          "atom " + std::to_string(a + 1) + " has a non-finite " + "xyz"[c] + " coordinate (" +
                              (std::isnan(positions[a][c]) ? "nan" : "inf") + ")");
}

void check_finite_box(const BinaryFile& file, std::size_t frame, std::uint64_t offset, const mol::Box& box) {
  if (!box.present) return;
  for (int c = 0; c < 3; ++c)
    if (!std::isfinite(box.lengths[c]) || !std::isfinite(box.angles_deg[c]))
      throw_frame_error(file, frame, offset, "the unit cell has a non-finite length or angle");
}

}  // namespace traj

std::unique_ptr<TrajectoryReader> open_trajectory(const std::filesystem::path& path, std::size_t atom_count_hint,
                                                  const TrajectoryOpenOptions& options) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  std::unique_ptr<TrajectoryReader> r;
  if (ext == ".dcd") r = traj::open_dcd(path, options);
  else if (ext == ".xtc") r = traj::open_xtc(path, options);
  else if (ext == ".trr") r = traj::open_trr(path, options);
  else if (ext == ".pdb" || ext == ".ent") r = traj::open_pdb_frames(path, options);
  else if (ext == ".gro") r = traj::open_gro_frames(path, options);
  else
    throw Error(StatusCode::unsupported, path.string() + ": unknown trajectory format \"" + ext +
                                             "\" (expected .dcd, .xtc, .trr, .pdb or .gro)");
  if (atom_count_hint != 0 && r->atom_count() != atom_count_hint)
    throw Error(StatusCode::invalid_input, path.string() + ": trajectory has " + std::to_string(r->atom_count()) +
                                               " atoms, the topology " + std::to_string(atom_count_hint));
  return r;
}

}  // namespace tessera::io
