#pragma once
// The signed distance volume of an open FE part (thesis §2.2.2): a uniform grid of voxels (sample
// points) around the part's shells, each holding the distance to the nearest point of the surface,
// signed by the element normal there, or invalid: farther than the cut-off, or nearest to the
// part's boundary at an angle the thesis's test rejects (beyond the rim, where a distance would
// make the reconstruction run on past the boundary). Only a narrow band is stored, in 8^3 blocks:
// memory grows with the surface area, not the bounding box. Cells (the cubes between 8 voxels)
// crossed by a feature line are marked with the segments that cross them, and cells holding a
// feature corner with that corner, for the dual mesh to snap to (§2.2.3 "Feature Line
// Preservation").
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/core/params.hpp"
#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/fe/model/model.hpp"

namespace tessera::fe {

enum class VoxelSizeFrom : std::uint8_t {
  median_edge,    // the part's median element edge: a new mesh of about the old element size
  shortest_edge,  // the thesis's choice: no detail is missed, but one short edge makes the mesh very fine
};
inline constexpr int voxel_size_from_count = 2;
const char* to_string(VoxelSizeFrom from);  // "median_edge", "shortest_edge"

struct VolumeParams {
  std::optional<double> voxel_size;  // model units; none: from size_from (at least the part's extent / 2048)
  VoxelSizeFrom size_from = VoxelSizeFrom::median_edge;
  double cutoff = 2.0;               // x voxel diagonal: voxels farther from the surface are invalid
  double boundary_angle = 20.0;      // deg: a voxel nearest to the boundary is beyond the rim when its distance vector leaves the normal by more
  double rim_extension = 2.0;        // voxels: beyond the rim the surface runs on in its tangent plane this far, then voxels are invalid
  double feature_angle = 30.0;       // deg: element normals differing more make an edge a feature line
  double sliver_width = 0.25;        // voxels: a triangle narrower with an angle under 10 deg marks no crease (its normal is noise)
  double max_megabytes = 2048;       // a volume needing more is refused, saying how much it would need
  // Voxels (0..1 per axis): the grid moved back by this from the part's corner. Not a user
  // setting: remesh_part's grid tries set it (RemeshParams::grid_tries), and the volume layer
  // shows the grid a remesh used.
  glm::dvec3 grid_shift{0.0};
};

inline const FieldTable<VolumeParams> volume_fields{"volume", "Signed distance volume of a part (thesis §2.2.2)", {
    field<&VolumeParams::voxel_size>("voxel_size", at_least(0.0), "model units", "voxel edge = new element size (none: from size_from)"),
    choice_field<&VolumeParams::size_from>("size_from", choices<VoxelSizeFrom, voxel_size_from_count, to_string>(),
                                           "without voxel_size: the part's median edge, or its shortest (thesis; fine meshes)"),
    field<&VolumeParams::cutoff>("cutoff", range(0.5, 10.0), "voxel diagonal", "voxels farther from the surface are invalid"),
    field<&VolumeParams::boundary_angle>("boundary_angle", range(0.0, 90.0), "deg",
                                         "a voxel nearest to the part boundary is beyond the rim when its distance vector leaves the normal by more"),
    field<&VolumeParams::rim_extension>("rim_extension", range(0.0, 4.0), "voxels",
                                        "beyond the rim the surface runs on in its tangent plane this far (the dual mesh is trimmed on the rim); 0: invalid at once (thesis)"),
    field<&VolumeParams::feature_angle>("feature_angle", range(1.0, 179.0), "deg", "element normals differing more make a feature line"),
    field<&VolumeParams::sliver_width>("sliver_width", range(0.0, 1.0), "voxels",
                                       "a triangle of the part narrower than this with an angle under 10 deg marks no crease (0: every triangle does)"),
    field<&VolumeParams::max_megabytes>("max_megabytes", range(1.0, 1e6), "MiB", "larger volumes are refused"),
}};

/// Voxel (i, j, k) sits at origin + h (i, j, k); cell (i, j, k) is the cube between voxels
/// (i..i+1, j..j+1, k..k+1).
class DistanceVolume {
 public:
  static constexpr int kBlock = 8;  // voxels per block edge

  DistanceVolume() = default;
  DistanceVolume(const glm::dvec3& origin, double h, const glm::ivec3& dims) : origin_(origin), h_(h), dims_(dims) {}

  const glm::dvec3& origin() const { return origin_; }
  double voxel_size() const { return h_; }
  const glm::ivec3& dims() const { return dims_; }  // voxels per axis
  glm::dvec3 position(const glm::ivec3& v) const { return origin_ + h_ * glm::dvec3(v); }
  bool inside(const glm::ivec3& v) const {
    return v.x >= 0 && v.y >= 0 && v.z >= 0 && v.x < dims_.x && v.y < dims_.y && v.z < dims_.z;
  }

  /// Signed distance at a valid voxel (model units); nullopt where invalid or not stored.
  std::optional<float> distance(const glm::ivec3& v) const;
  /// Stores a valid voxel (allocates its block); beyond_rim: its closest point is on the part's
  /// boundary, past which the distance is the tangent plane's (VolumeParams::rim_extension).
  void set(const glm::ivec3& v, float distance, bool beyond_rim = false);
  /// Whether v is a valid voxel beyond the rim.
  bool beyond_rim(const glm::ivec3& v) const;
  /// Allocates the block holding v (all its voxels invalid until set).
  void touch_block(const glm::ivec3& v);
  /// Every stored block's voxel origin (multiples of kBlock), in a fixed order.
  std::vector<glm::ivec3> blocks() const;
  std::size_t valid_count() const { return valid_; }
  std::size_t memory_bytes() const;

  /// Feature marks of cells (filled by build_distance_volume).
  std::span<const std::uint32_t> features_in_cell(const glm::ivec3& c) const;  // indices into feature_segments
  std::int32_t corner_in_cell(const glm::ivec3& c) const;                      // index into feature_corners, -1 none
  void mark_feature(const glm::ivec3& c, std::uint32_t segment);
  void mark_corner(const glm::ivec3& c, std::int32_t corner);

  std::vector<std::array<glm::dvec3, 2>> feature_segments;  // the part's feature edges (creases, part borders), as segments
  std::vector<std::uint8_t> feature_segment_joins;          // per segment: 1 on a T-joint line or part border (sheets join there)
  std::vector<glm::dvec3> feature_corners;                  // feature corners (where lines meet or turn sharply)
  std::vector<std::array<glm::dvec3, 2>> boundary_segments; // the part's boundary edges, for the dual mesh's boundary repair

 private:
  struct Block {
    std::array<float, kBlock * kBlock * kBlock> d;
    std::array<std::uint8_t, kBlock * kBlock * kBlock> valid{};  // 0 invalid, 1 valid, 2 valid beyond the rim
  };
  static std::uint64_t key(const glm::ivec3& b);  // block coordinates (v / kBlock)
  glm::dvec3 origin_{0.0};
  double h_ = 1;
  glm::ivec3 dims_{0};
  std::unordered_map<std::uint64_t, Block> blocks_;
  std::size_t valid_ = 0;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> features_;
  std::unordered_map<std::uint64_t, std::int32_t> corners_;
};

struct DistanceVolumeResult {
  DistanceVolume volume;
  int shells = 0;               // the part's shells voxelized
  int flipped_shells = 0;       // shells turned to orient the part consistently (the sign needs it)
  int invalid_boundary = 0;     // voxels within the cut-off beyond the rim and its extension (invalid)
  int extended = 0;             // voxels beyond the rim within the extension (the tangent plane's distance)
  double seconds = 0;
  Status status;                // invalid_input: no shells, a non-orientable part; resource_exhausted-like: too large (message says how large)
};

/// The signed distance volume of `shells` of `model` (all shells when empty). Feature lines are
/// those of `feature_shells` (default: `shells`) along edges of `shells`: a sheet of a part
/// (sheets.hpp) keeps the T-joint lines where the other sheets stand on it.
DistanceVolumeResult build_distance_volume(const FeModel& model, std::span<const std::int32_t> shells, const VolumeParams& params = {},
                                           Progress& progress = Progress::none(), std::span<const std::int32_t> feature_shells = {});

}  // namespace tessera::fe
