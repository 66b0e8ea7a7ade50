#pragma once
// NRRD (attached .nrrd, detached .nhdr + raw or gzip data) through teem's nrrd library, held by
// RAII. The header is read alone first (teem's "skip data"), its sizes checked against
// max_volume_bytes, and only then the data is read; teem's messages (biff) become the error text.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace tessera::io::dti_detail {

struct NrrdAxis {
  std::uint64_t size = 0;
  int kind = 0;                              // teem's nrrdKind*
  bool has_direction = false;
  Eigen::Vector3d direction{0, 0, 0};        // space direction (RAS after conversion)
};

class NrrdFile {
 public:
  /// Reads and checks the header only; throws Error naming the file.
  explicit NrrdFile(const std::filesystem::path& path);
  ~NrrdFile();
  NrrdFile(const NrrdFile&) = delete;
  NrrdFile& operator=(const NrrdFile&) = delete;

  const std::vector<NrrdAxis>& axes() const { return axes_; }
  /// The indices of the axes with a space direction, in order; exactly three or refused by
  /// voxel_to_world().
  std::vector<int> space_axes() const;
  /// From the space axes' directions and the space origin, converted to RAS (LPS flips x, y).
  /// Refuses a missing or unknown space, fewer than three space axes, a singular transform.
  Eigen::Matrix4d voxel_to_world() const;
  /// Measurement frame (columns as in the file) converted into the RAS world frame: maps
  /// measurement-frame vectors to world vectors. Identity when the file has none.
  Eigen::Matrix3d measurement_to_world() const;
  void load();
  double value(std::size_t index) const;  // element index in memory order
  std::uint64_t element_count() const { return elements_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  // Nrrd*, kept out of this header; owned by a member, so a constructor that throws frees it too.
  static void release(void* nrrd);
  std::unique_ptr<void, void (*)(void*)> nrrd_{nullptr, &release};
  std::vector<NrrdAxis> axes_;
  std::uint64_t elements_ = 0;
  bool lps_ = false;
};

/// True when teem reads the header (sniff, never throws); `tensor` set when an axis has a
/// 3D symmetric-matrix kind.
bool looks_like_nrrd(const std::filesystem::path& path, bool* tensor = nullptr);

/// Writes float data (memory order, first axis fastest) with the given sizes and kinds; the
/// three space axes get the affine's columns, the others "none". RAS space, identity
/// measurement frame when `measurement_frame`. .nrrd attached, .nhdr detached with a .raw beside.
void write_nrrd_float(const std::filesystem::path& path, const std::vector<std::uint64_t>& sizes,
                      const std::vector<int>& kinds, const std::vector<float>& data, const Eigen::Matrix4d& affine,
                      bool measurement_frame);

}  // namespace tessera::io::dti_detail
