#pragma once
// The remesh distance volume (fe/remesh, thesis §2.2.2) as a diagnostic layer, for an engineer
// whose remesh looks wrong near a rim: the voxels near the surface as small spheres, blue where
// the distance is negative and orange where positive, those beyond the rim (tangent-plane
// distances, VolumeParams::rim_extension) teal, the invalid voxels that stop the mesh red, and the
// cells the isosurface crosses as thin line boxes. The volume comes from the Repair panel's
// "Show volume" (a job: prepare_remesh_volume); it is not saved in the session, so after a load
// the label asks to recompute it. docs/remesh_volume_layer.md.
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "tessera/app/layer.hpp"
#include "tessera/core/color.hpp"
#include "tessera/core/params.hpp"
#include "tessera/core/progress.hpp"
#include "tessera/fe/remesh/distance_volume.hpp"

namespace tessera::app {

class MeshDocument;

/// The voxels and cells a volume shows, sorted out once off the UI thread (a large volume has
/// millions of voxels; toggling a kind must not scan them again). Voxel indices; cells by their
/// lowest corner. Kinds are disjoint.
struct VolumeDiagnosis {
  std::vector<glm::ivec3> near_negative;  // valid, not beyond the rim, -h < d < 0 (h: voxel size)
  std::vector<glm::ivec3> near_positive;  // valid, not beyond the rim, 0 <= d < h
  std::vector<glm::ivec3> beyond_rim;     // valid beyond the rim, |d| < h
  /// Invalid corners of cubes whose valid corners have both signs: the cubes that would hold
  /// surface but give none, i.e. where the mesh stops. Each voxel once.
  std::vector<glm::ivec3> invalid_edge;
  std::vector<glm::ivec3> crossed_cells;  // cubes with eight valid corners of both signs
  std::size_t valid = 0;                  // every valid voxel
  std::size_t beyond_rim_total = 0;       // every valid voxel beyond the rim, whatever its distance
  std::size_t memory_bytes = 0;           // DistanceVolume::memory_bytes
};

/// Sorts the voxels of `vol` into the kinds above, block by block (DistanceVolume API only).
VolumeDiagnosis diagnose_volume(const fe::DistanceVolume& vol, Progress& progress = Progress::none());

/// One computed volume: immutable once made, shared by the layer and the panel's figures.
struct RemeshVolume {
  std::int64_t part_id = 0;
  fe::VolumeParams params;
  std::uint64_t model_revision = 0;  // of the model it was computed from
  fe::DistanceVolumeResult result;   // the volume and its figures
  VolumeDiagnosis diagnosis;
};

/// The work of one volume for a job: `part` (an index) of a copy of `model` made here, on the
/// calling (UI) thread, so the job reads nothing an edit could change. The job throws on failure
/// (the volume's status: no shells, too large, ...).
std::function<std::shared_ptr<const RemeshVolume>(Progress&)> prepare_remesh_volume(const fe::FeModel& model, std::int32_t part,
                                                                                     const fe::VolumeParams& params);

/// What the layer shows (keys of the mesh document's session entry, flat like the other layers').
struct RemeshVolumeSettings {
  bool near_voxels = true;
  bool beyond_rim = true;
  bool invalid_edge = true;
  bool cells = false;
  int max_spheres = 200000;
  int max_cells = 50000;
};

inline const FieldTable<RemeshVolumeSettings> remesh_volume_layer_fields{
    "remesh_volume_layer", "The remesh distance volume layer of a mesh document (keys of its session entry; docs/remesh_volume_layer.md)", {
    field<&RemeshVolumeSettings::near_voxels>("volume_near_voxels", "", "valid voxels within one voxel of the surface: blue negative, orange positive"),
    field<&RemeshVolumeSettings::beyond_rim>("volume_beyond_rim", "", "valid voxels beyond the rim (tangent-plane distance), teal"),
    field<&RemeshVolumeSettings::invalid_edge>("volume_invalid_edge", "", "invalid voxels of cubes whose valid corners change sign: where the mesh stops, red"),
    field<&RemeshVolumeSettings::cells>("volume_cells", "", "the cells the isosurface crosses, as line boxes"),
    field<&RemeshVolumeSettings::max_spheres>("volume_max_spheres", range(1, 1e7), "", "at most this many voxels drawn (evenly thinned beyond; invalid ones first)"),
    field<&RemeshVolumeSettings::max_cells>("volume_max_cells", range(1, 1e6), "", "at most this many cells drawn (evenly thinned beyond)"),
}};

/// How many of each kind the settings draw (after the caps).
struct VolumeDrawCounts {
  std::size_t near_negative = 0, near_positive = 0, beyond_rim = 0, invalid_edge = 0, cells = 0;
  std::size_t spheres_wanted = 0, cells_wanted = 0;  // before the caps
  std::size_t spheres() const { return near_negative + near_positive + beyond_rim + invalid_edge; }
  bool capped() const { return spheres() < spheres_wanted || cells < cells_wanted; }
};

class RemeshVolumeLayer final : public Layer {
 public:
  static constexpr Rgba negative_color = pack_rgba(40, 90, 225);
  static constexpr Rgba positive_color = pack_rgba(250, 150, 30);
  static constexpr Rgba beyond_rim_color = pack_rgba(0, 175, 165);
  static constexpr Rgba invalid_color = pack_rgba(225, 20, 20);
  static constexpr Rgba cell_color = pack_rgba(90, 90, 105);
  static constexpr float sphere_radius = 0.15f;   // x voxel size
  static constexpr float invalid_radius = 0.2f;   // x voxel size: the few that matter most stand out

  explicit RemeshVolumeLayer(MeshDocument& doc) : Layer("remesh_volume"), doc_(doc) {}
  std::string label() const override;
  nlohmann::json settings() const override;
  void apply_settings(const nlohmann::json& s) override;
  /// Edit in place, then touch().
  RemeshVolumeSettings& params() { return params_; }
  const RemeshVolumeSettings& params() const { return params_; }

  void set_volume(std::shared_ptr<const RemeshVolume> volume);
  const std::shared_ptr<const RemeshVolume>& volume() const { return volume_; }
  /// The model was edited since the volume was computed.
  bool stale() const;
  VolumeDrawCounts draw_counts() const;

 protected:
  std::uint64_t source_revision() const override;
  void build(LayerBatches& out) override;

 private:
  MeshDocument& doc_;
  RemeshVolumeSettings params_;
  std::shared_ptr<const RemeshVolume> volume_;
};

}  // namespace tessera::app
