#pragma once
// TrackVis .trk (version 1 and 2, little or big endian). Points are stored in "voxmm" space
// (voxel index times voxel size, origin at the corner of the first voxel); they are converted to
// and from world RAS mm with the header's vox_to_ras the way nibabel does, half-voxel shift and
// voxel-order flips included. Per-point scalars and per-track properties are skipped on read.
#include <filesystem>

#include "tessera/dti/tensor_volume.hpp"

namespace tessera::io::dti {

tessera::dti::Tracks read_trk(const std::filesystem::path& path);
/// Version 2, little endian, vox_to_ras = tracks.grid.voxel_to_world, dims and voxel sizes from
/// the grid (an empty grid writes dims 1 1 1, voxel size 1, identity, as dipy does). Atomic.
void write_trk(const std::filesystem::path& path, const tessera::dti::Tracks& tracks);

}  // namespace tessera::io::dti
