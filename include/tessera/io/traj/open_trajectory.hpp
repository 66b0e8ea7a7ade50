#pragma once
// Opening trajectories: DCD (CHARMM/NAMD/X-PLOR, either byte order, 4- or 8-byte record markers,
// fixed atoms, unit cell), XTC (own XDR decoder), TRR, multi-model PDB and multi-frame GRO.
// Positions come out in Å, the box as lengths (Å) + angles (deg), time in ps.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "tessera/mol/traj/trajectory.hpp"

namespace tessera::io {

using TrajectoryReader = mol::TrajectoryReader;

struct TrajectoryOpenOptions {
  bool use_index_cache = true;          // read/write the frame-offset index on disk (XTC, TRR, PDB, GRO)
  std::filesystem::path cache_dir;      // empty: $XDG_CACHE_HOME/tessera/traj-index (~/.cache/...)
};

/// Opens by extension (.dcd .xtc .trr .pdb .ent .gro). atom_count_hint, when non-zero, must match
/// the file (the topology's atom count); a mismatch throws Error(invalid_input). Builds or loads the
/// frame index; a file that breaks part-way opens with the good frames and damage() set.
/// Throws Error(io_error) when unreadable, Error(unsupported) for unknown formats, ParseError when
/// not even the first frame is readable.
std::unique_ptr<TrajectoryReader> open_trajectory(const std::filesystem::path& path,
                                                  std::size_t atom_count_hint = 0,
                                                  const TrajectoryOpenOptions& options = {});

}  // namespace tessera::io
