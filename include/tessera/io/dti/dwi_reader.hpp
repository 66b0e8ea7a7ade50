#pragma once
// Diffusion weighted images as scanners export them: a 4D NIfTI plus FSL-style bval and bvec
// text files. Gradients stay in the voxel frame (FSL / dipy convention).
#include <filesystem>

#include "tessera/dti/tensor_volume.hpp"

namespace tessera::io::dti {

/// bval: one row of N b-values (s/mm^2). bvec: 3 rows of N (FSL) or N rows of 3; a NaN row is a
/// zero vector when its b-value is 0 (dipy writes "nan nan nan" for b0). Non-zero vectors are
/// normalised. Counts that differ from the NIfTI's 4th dimension, non-numbers, negative b-values
/// or a zero / NaN vector with b > 0 are refused with "file:line: ..." errors.
tessera::dti::DwiVolume read_dwi(const std::filesystem::path& nifti, const std::filesystem::path& bval,
                                 const std::filesystem::path& bvec);

}  // namespace tessera::io::dti
