#pragma once
// TRX (tee-ar-ex) track archives: a zip holding header.json (DIMENSIONS, VOXEL_TO_RASMM,
// NB_STREAMLINES, NB_VERTICES), positions.3.{float16,float32,float64} in world RAS mm and
// offsets.{uint32,uint64} (one start per streamline). dps/, dpv/, groups/ are accepted and
// skipped on read. Writing streams tracks to temporary files so memory stays bounded.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "tessera/dti/tensor_volume.hpp"

namespace tessera::io::dti {

tessera::dti::Tracks read_trx(const std::filesystem::path& path);
void write_trx(const std::filesystem::path& path, const tessera::dti::Tracks& tracks);

/// Appends tracks to temporary files beside `path`; close() zips them (stored, not compressed)
/// with header.json and renames the archive into place. Destroyed without close(), it leaves
/// nothing behind and the original file untouched.
class TrxWriter {
 public:
  TrxWriter(const std::filesystem::path& path, const tessera::dti::VolumeGrid& reference);
  ~TrxWriter();
  TrxWriter(const TrxWriter&) = delete;
  TrxWriter& operator=(const TrxWriter&) = delete;

  void add(const std::vector<Eigen::Vector3f>& track);
  void add(const Eigen::Vector3f* points, std::size_t count);
  std::uint64_t track_count() const;
  void close();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace tessera::io::dti
