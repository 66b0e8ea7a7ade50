#pragma once
// Diffusion tensor volumes from NRRD (.nrrd, .nhdr) and NIfTI (.nii, .nii.gz), and back
// (docs/formats_dti.md). Tensors come back in the world frame (RAS mm) whatever frame the file
// stores them in; voxels whose tensor is not finite, zero or not positive definite are masked
// out and counted in TensorVolume::rejected_voxels.
#include <filesystem>

#include "tessera/dti/tensor_volume.hpp"

namespace tessera::io::dti {

/// NRRD: kind 3D-masked-symmetric-matrix (mask Dxx Dxy Dxz Dyy Dyz Dzz) or 3D-symmetric-matrix
/// on the first or last axis, three space axes; space RAS or LPS; measurement frame applied.
/// NIfTI: 5D with dim[4] = 1, dim[5] = 6, lower-triangular Dxx Dxy Dyy Dxz Dyz Dzz in the voxel
/// frame (rotated into the world frame by the affine's rotation). Throws tessera::Error naming
/// the file with what was expected.
tessera::dti::TensorVolume read_tensor_volume(const std::filesystem::path& path);

/// NRRD, kind 3D-masked-symmetric-matrix first, float, RAS, identity measurement frame, world
/// frame tensors; .nrrd attached, .nhdr detached (with a .raw). Atomic (original kept on failure).
void write_tensor_nrrd(const std::filesystem::path& path, const tessera::dti::TensorVolume& volume);
/// NIfTI-1 float32 10x..x1x6, intent SYMMATRIX, lower-triangular, voxel frame; masked voxels 0.
void write_tensor_nifti(const std::filesystem::path& path, const tessera::dti::TensorVolume& volume);
/// By the name's ending (.nrrd/.nhdr or .nii/.nii.gz).
void write_tensor_volume(const std::filesystem::path& path, const tessera::dti::TensorVolume& volume);

}  // namespace tessera::io::dti
