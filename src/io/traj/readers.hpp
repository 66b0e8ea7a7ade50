#pragma once
// Per-format reader factories behind io::open_trajectory, plus the shared index-cache plumbing.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "io/traj/binary_file.hpp"
#include "io/traj/frame_index.hpp"
#include "tessera/io/traj/open_trajectory.hpp"

namespace tessera::io::traj {

std::unique_ptr<mol::TrajectoryReader> open_dcd(const std::filesystem::path& path, const TrajectoryOpenOptions& opt);
std::unique_ptr<mol::TrajectoryReader> open_xtc(const std::filesystem::path& path, const TrajectoryOpenOptions& opt);
std::unique_ptr<mol::TrajectoryReader> open_trr(const std::filesystem::path& path, const TrajectoryOpenOptions& opt);
std::unique_ptr<mol::TrajectoryReader> open_pdb_frames(const std::filesystem::path& path, const TrajectoryOpenOptions& opt);
std::unique_ptr<mol::TrajectoryReader> open_gro_frames(const std::filesystem::path& path, const TrajectoryOpenOptions& opt);

/// Loads the cached index when allowed and current, else runs `build` and caches its result.
FrameIndex load_or_build_index(const BinaryFile& file, const TrajectoryOpenOptions& opt, const char* tag,
                               const std::function<FrameIndex()>& build);

/// Records where a scan broke: "<file>: frame N at byte B: what".
void mark_damage(FrameIndex& index, const BinaryFile& file, std::size_t frame, std::uint64_t offset,
                 const std::string& what);

/// One step of a frame-offset scan: records the frame at `offset` (header said `natoms` atoms and
/// `bytes` bytes, or `error`) and returns false, with the damage noted, where the scan must stop:
/// a bad header, an atom count that differs from frame 0, or a frame running past the end.
bool accept_scanned_frame(FrameIndex& index, const BinaryFile& file, std::uint64_t offset, std::uint64_t natoms,
                          std::uint64_t bytes, const char* error);

/// "file: frame N at byte B: what" as a ParseError, for errors found when decoding a frame.
[[noreturn]] void throw_frame_error(const BinaryFile& file, std::size_t frame, std::uint64_t offset,
                                    const std::string& what);

/// Throws the frame error "atom N (1-based) has a non-finite coordinate" when a position is NaN or
/// infinite, so no analysis ever averages one in (an RMSD of "null").
void check_finite_positions(const BinaryFile& file, std::size_t frame, std::uint64_t offset,
                            const std::vector<glm::vec3>& positions);
/// The same for the cell of a frame.
void check_finite_box(const BinaryFile& file, std::size_t frame, std::uint64_t offset, const mol::Box& box);

}  // namespace tessera::io::traj
