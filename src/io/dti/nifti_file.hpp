#pragma once
// NIfTI-1 and NIfTI-2 (.nii, .nii.gz) through nifticlib's nifti2_io, held by RAII. The header is
// read and checked (dims, data size against the file) before nifticlib allocates the data, so a
// damaged header is refused with a sentence, never a multi-gigabyte malloc.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

namespace tessera::io::dti_detail {

class NiftiFile {
 public:
  /// Reads and checks the header only; throws Error naming the file.
  explicit NiftiFile(const std::filesystem::path& path);
  ~NiftiFile();
  NiftiFile(const NiftiFile&) = delete;
  NiftiFile& operator=(const NiftiFile&) = delete;

  /// dim[1..7] (1 for unused dimensions), ndim = dim[0].
  std::array<std::int64_t, 8> dims() const;
  int intent_code() const;
  int datatype() const;
  /// sform when its code is set, else qform, else the pixdim scaling (ANALYZE-style).
  Eigen::Matrix4d voxel_to_world() const;
  /// Reads the data (after the size checks of the constructor).
  void load();
  /// Element `index` of the data as double, with scl_slope / scl_inter applied when slope != 0.
  double value(std::size_t index) const;
  std::uint64_t element_count() const;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  // nifti_image*, kept out of this header; owned by a member, so a constructor that throws frees it too.
  static void release(void* image);
  std::unique_ptr<void, void (*)(void*)> image_{nullptr, &release};
  double slope_ = 1, inter_ = 0;
};

/// True when the file has a readable NIfTI header (sniffs, never throws).
bool looks_like_nifti(const std::filesystem::path& path, std::array<std::int64_t, 8>* dims = nullptr);

/// Writes a float32 NIfTI-1 image (data in NIfTI order, dim[1] fastest) with sform = qform =
/// `affine` (qform as nifticlib's nearest orthonormal fit), atomically (StagedOutput).
void write_nifti_float(const std::filesystem::path& path, const std::vector<std::int64_t>& dims,
                       const std::vector<float>& data, const Eigen::Matrix4d& affine, int intent_code);

}  // namespace tessera::io::dti_detail
