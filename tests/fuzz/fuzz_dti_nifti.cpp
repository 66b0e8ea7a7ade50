// libFuzzer target: NIfTI-1/2 tensor and scalar images through nifticlib (.nii: header checks
// before the data is allocated, then the data).
#include "fuzz_dti_common.hpp"
#include "tessera/io/dti/scalar_reader.hpp"
#include "tessera/io/dti/tensor_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tessera::fuzz::dti_file(data, size, ".nii", [](const std::filesystem::path& p) {
    const auto v = tessera::io::dti::read_tensor_volume(p);
    if (v.tensors.size() != v.grid.voxel_count() || v.mask.size() != v.grid.voxel_count()) __builtin_trap();
    for (std::size_t i = 0; i < v.tensors.size(); ++i)
      if (v.mask[i] && !v.tensors[i].finite()) __builtin_trap();
  });
  tessera::fuzz::dti_file(data, size, ".nii", [](const std::filesystem::path& p) {
    const auto v = tessera::io::dti::read_scalar_volume(p);
    if (v.values.size() != v.grid.voxel_count()) __builtin_trap();
  });
  return 0;
}
