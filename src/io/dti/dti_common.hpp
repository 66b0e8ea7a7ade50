#pragma once
// Shared by the io/dti readers and writers: one way to word an error (file first, then what was
// expected), the allocation limit every reader checks before it allocates, and staged writing
// for the libraries (nifticlib, teem, libzip) that write to a path rather than to a stream.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "tessera/core/status.hpp"
#include "tessera/dti/tensor_volume.hpp"

namespace tessera::io::dti_detail {

/// Largest decoded volume a reader allocates, bytes: a header asking for more is damage (or a
/// volume this desktop tool cannot hold) and is refused before anything is allocated.
inline constexpr std::uint64_t max_volume_bytes = std::uint64_t(8) << 30;

/// Throws Error(code, "PATH: what").
[[noreturn]] void fail(const std::filesystem::path& path, std::string_view what,
                       StatusCode code = StatusCode::invalid_input);

/// a * b * ... with overflow and the max_volume_bytes limit checked; `what` names the product.
std::uint64_t checked_bytes(const std::filesystem::path& path, const std::vector<std::uint64_t>& factors,
                            std::string_view what);

/// Refuses an index-to-world affine that is not finite or not invertible (zero spacing, two
/// equal directions): every later to_voxel() and rotation() would be nonsense.
void check_affine(const std::filesystem::path& path, const Eigen::Matrix4d& affine);

/// Tensor6 from a 3x3 and back rotated: R D R^T.
tessera::dti::Tensor6 rotate(const tessera::dti::Tensor6& t, const Eigen::Matrix3d& r);

/// Masks out voxels whose tensor is not finite, zero or not positive definite, zeroing them;
/// returns how many were newly rejected (voxels masked by the file are not counted).
std::size_t reject_bad_tensors(std::vector<tessera::dti::Tensor6>& tensors, std::vector<std::uint8_t>& mask);

/// A private folder beside `target` where a library writes its files under their final names;
/// commit() renames them over the targets (same file system, so each rename is atomic and an
/// existing file is never destroyed by a failed write). The folder is removed in any case.
class StagedOutput {
 public:
  explicit StagedOutput(const std::filesystem::path& target);
  ~StagedOutput();
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;

  /// Where to write the file that ends up as target.parent_path() / name.
  std::filesystem::path staged(const std::string& name) const { return dir_ / name; }
  /// Renames every file written in the folder into the target's folder.
  void commit();

 private:
  std::filesystem::path target_, dir_;
};

/// Lower-case file name ending: ".nii", ".nii.gz", ".nrrd", ".nhdr", ".trk", ".trx" or the last suffix.
std::string format_suffix(const std::filesystem::path& path);

}  // namespace tessera::io::dti_detail
