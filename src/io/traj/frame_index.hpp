#pragma once
// The frame-offset index: byte offset of every frame (plus the end of the last one), built once by
// scanning the file and optionally cached on disk keyed by path, size and mtime.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tessera/mol/traj/trajectory.hpp"

namespace tessera::io::traj {

class BinaryFile;

struct FrameIndex {
  std::uint64_t atom_count = 0;
  std::vector<std::uint64_t> offsets;  // frame_count()+1 entries: start of each frame, then end
  mol::TrajectoryDamage damage;        // where the scan stopped, when it stopped early

  std::size_t frame_count() const { return offsets.empty() ? 0 : offsets.size() - 1; }
};

/// Where the cache for `file` lives (dir empty: $XDG_CACHE_HOME/tessera/traj-index or ~/.cache/...).
std::filesystem::path index_cache_path(const BinaryFile& file, const std::filesystem::path& dir,
                                       const char* format_tag);
/// Loads a cached index if it exists and matches the file's size and mtime; never throws.
std::optional<FrameIndex> load_index(const std::filesystem::path& cache, const BinaryFile& file);
/// Best effort (a read-only cache directory just means no cache); never throws.
void save_index(const std::filesystem::path& cache, const BinaryFile& file, const FrameIndex& index);

}  // namespace tessera::io::traj
