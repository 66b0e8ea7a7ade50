#pragma once
// Diffusion tensor fit from diffusion weighted images (thesis §3.7.2): weighted least squares on
// the log signal as dipy's TensorModel(fit_method='WLS') computes it (Chung et al. 2006): an
// ordinary least-squares pass gives the predicted signal, whose square weights the second pass.
// Tensors come out in the voxel frame of the gradients and are rotated into the world frame.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/dti/tensor_volume.hpp"

namespace tessera::dti {

struct TensorFitParams {
  std::vector<std::uint8_t> mask;  // voxels to fit (1) or skip (0), grid.voxel_count(); empty: voxels whose b0 mean > 0
  double min_signal = 1e-4;        // signal values below are clamped to it before the log (dipy MIN_POSITIVE_SIGNAL), signal units; default 1e-4
  double b0_threshold = 50.0;      // volumes with b <= this count as b0 for the default mask, s/mm^2; default 50 (dipy's gtab)
  double pd_tolerance = 0.0;       // a fit whose l3 <= pd_tolerance * l1 is not positive definite, ratio; default 0
  bool reject_zero_signal = true;  // any DWI value <= 0 rejects the voxel; false clamps it to min_signal as dipy does; default true
  bool clamp_eigenvalues = false;  // non positive definite fits: false rejects the voxel, true raises eigenvalues to
                                   // 1e-6 / max|design matrix| as dipy's eig_from_lo_tri does; default false
  std::size_t threads = 0;         // worker threads, 0 = all cores; default 0
};

struct TensorFitResult {
  TensorVolume volume;               // world-frame tensors, mask = fitted voxels
  std::size_t masked_in_voxels = 0;  // voxels the (user or default) mask selected
  std::size_t fitted_voxels = 0;     // of those, positive definite fits kept
  std::size_t rejected_voxels = 0;   // of those, NaN / zero signal / non positive definite: zero tensor, masked out
  std::size_t rejected_signal = 0;   // of the rejected, for a NaN, zero b0 mean or (reject_zero_signal) a zero value
  std::size_t clamped_voxels = 0;    // fits made positive definite by clamp_eigenvalues
  Status status;
};

/// Builds the mask from a scalar volume of the DWI's grid size (value > 0.5 is in).
std::vector<std::uint8_t> mask_from_scalar(const ScalarVolume& mask);

TensorFitResult fit_tensors(const DwiVolume& dwi, const TensorFitParams& params = {},
                            Progress& progress = Progress::none());

}  // namespace tessera::dti
