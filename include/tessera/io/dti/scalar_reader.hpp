#pragma once
// Scalar volumes (FA and MD maps, masks, T1 or b0 images) from NIfTI or NRRD, 3D (a NIfTI with
// trailing dimensions of size 1 counts as 3D), and back. Values are returned as float with the
// NIfTI scl_slope / scl_inter applied.
#include <filesystem>

#include "tessera/dti/tensor_volume.hpp"

namespace tessera::io::dti {

tessera::dti::ScalarVolume read_scalar_volume(const std::filesystem::path& path);
/// By the name's ending: NIfTI-1 float32 (.nii, .nii.gz) or NRRD float (.nrrd, .nhdr), atomic.
void write_scalar_volume(const std::filesystem::path& path, const tessera::dti::ScalarVolume& volume);

}  // namespace tessera::io::dti
