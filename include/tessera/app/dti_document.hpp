#pragma once
// A diffusion tensor volume and its layers (FA slice, fibres), shown in the molecular
// workspace's viewer: the same world-millimetre trackball, lights and ray-cast impostor passes
// serve hyperstreamlines and molecules, so DTI needs no workspace of its own (docs/dti.md).
// Tracks are computed from the volume (the fibres layer's tracking parameters) or attached from
// a .trk/.trx file; the FA map is derived once.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tessera/app/document.hpp"
#include "tessera/app/layer.hpp"
#include "tessera/core/progress.hpp"
#include "tessera/dti/tensor_volume.hpp"
#include "tessera/dti/tracking.hpp"

namespace tessera::app {

/// A .trk or .trx file's tracks; throws tessera::Error naming it.
dti::Tracks read_tracks(const std::filesystem::path& path);

class DtiDocument final : public Document {
 public:
  /// With an FA slice through the middle and a fibres layer (not yet tracked).
  explicit DtiDocument(std::shared_ptr<const dti::TensorVolume> volume);
  ~DtiDocument() override;
  const char* kind() const override { return "dti"; }
  Bounds bounds() const override;  // the grid's box in world mm
  nlohmann::json settings() const override;
  void apply_settings(const nlohmann::json& s) override;
  std::string summary() const override;
  LayerStack& layers() override { return layers_; }
  const LayerStack& layers() const { return layers_; }

  const dti::TensorVolume& volume() const { return *volume_; }
  std::shared_ptr<const dti::TensorVolume> shared_volume() const { return volume_; }
  const dti::ScalarVolume& fa() const { return *fa_; }

  /// The tracks shown (null before the first tracking or attach) and where they came from.
  const dti::Tracks* tracks() const { return tracks_ ? &*tracks_ : nullptr; }
  const dti::TrackingStats* tracking_stats() const { return stats_ ? &*stats_ : nullptr; }
  const std::string& tracks_source() const { return tracks_source_; }  // "" (tracked here) or the attached file
  void set_tracks(dti::TrackingResult result);

  /// What the next tracking run uses (the panel edits them; saved in the session).
  dti::TrackingParams tracking;
  std::string seeds = "fa 0.2";  // app::parse_seed_spec syntax, world mm
  /// Tracks the volume with `tracking` and `seeds`; pure, safe on a job thread (the volume is
  /// shared and const). Apply the result with set_tracks on the UI thread.
  dti::TrackingResult run_tracking(Progress& progress) const;
  /// Reads a .trk/.trx file in the volume's space; throws tessera::Error naming it.
  void attach_tracks(const std::filesystem::path& path);
  void attach_tracks(const std::filesystem::path& path, dti::Tracks tracks);

  /// The tensor at every track point (tracks().points order, world frame): trilinear where the
  /// field has a sample, else the nearest masked-in voxel's; computed once per set of tracks.
  const std::vector<dti::Tensor6>& point_tensors() const;

  /// Moves when the tracks change; layers key their batches on it.
  std::uint64_t revision() const { return revision_; }
  /// Model-space origin of the render batches (the grid's centre).
  glm::dvec3 origin() const;

 private:
  std::shared_ptr<const dti::TensorVolume> volume_;
  std::unique_ptr<dti::ScalarVolume> fa_;
  std::size_t masked_in_ = 0;  // the summary is drawn every frame: counted once
  std::optional<dti::Tracks> tracks_;
  std::optional<dti::TrackingStats> stats_;
  std::string tracks_source_;
  mutable std::vector<dti::Tensor6> point_tensors_;
  mutable std::uint64_t point_tensors_revision_ = ~0ull;
  std::uint64_t revision_ = 0;
  LayerStack layers_;
};

}  // namespace tessera::app
