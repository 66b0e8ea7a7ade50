#pragma once
// Tensors from what users have: a tensor volume (NRRD, NIfTI), or scanner output (a DWI with its
// bvals/bvecs) fitted by weighted least squares on the way in. Shared by the workbench and
// `tessera dti`.
#include <filesystem>
#include <string>

#include "tessera/dti/tensor_fit.hpp"
#include "tessera/dti/tensor_volume.hpp"
#include "tessera/dti/tracking.hpp"

namespace tessera::app {

struct LoadedTensors {
  dti::TensorVolume volume;
  bool fitted = false;         // from a DWI
  dti::TensorFitResult fit;    // counts of the fit (its volume moved into `volume`)
};

/// A DWI's gradient files: given, or FILE.bval / FILE.bvec beside FILE.nii[.gz] (FSL and dipy
/// naming); empty when absent.
std::filesystem::path dwi_sibling(const std::filesystem::path& nifti, const char* extension);

/// A file tessera opens as a DTI document: .nhdr .nrrd .nii .nii.gz (tensors, or a DWI with
/// its .bval and .bvec beside it); load_tensors says what is wrong with one it cannot read.
bool is_tensor_or_dwi_file(const std::filesystem::path& path);

/// Throws tessera::Error naming the file (not tensors, no gradient table, a mask of another size).
LoadedTensors load_tensors(const std::filesystem::path& file, std::filesystem::path bval = {}, std::filesystem::path bvec = {},
                           const std::filesystem::path& mask = {});

/// Seeds as users write them, in world mm: "sphere X Y Z R", "box X0 Y0 Z0 X1 Y1 Z1",
/// "mask FILE" (read into `mask_storage`, which must outlive the spec) or "fa T". Throws
/// tessera::Error saying what was expected.
dti::SeedSpec parse_seed_spec(const std::string& spec, dti::ScalarVolume& mask_storage);

}  // namespace tessera::app
