#pragma once
// The figures of a remeshed part against the original (the bars and the side-by-side
// comparison with other remeshers): element shapes with an angle histogram, Hausdorff distance
// both ways, and how far the new boundary lies from the part's boundary. Any face mesh can be
// measured, so other tools' output is judged by the same code.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "tessera/core/progress.hpp"
#include "tessera/fe/model/model.hpp"
#include "tessera/fe/remesh/dual_mesh.hpp"

namespace tessera::fe {

struct RemeshFigures {
  int quads = 0, trias = 0;
  double min_angle_deg = 0, max_angle_deg = 0, max_warping_deg = 0;  // over the new elements
  std::array<int, 18> angle_histogram{};  // element corner angles in 10-degree bins, 0-10 ... 170-180
  int out_of_range = 0;                   // elements with an angle below 30 or above 150 degrees
  int out_of_range_at_sharp_corners = 0;  // of those, elements whose angle below 30 lies on a rim corner of the part itself sharper than 30
  int degenerate = 0;                     // of those, elements with an angle below 5 or above 175 degrees (nearly no area, or folded)
  double hausdorff_to_original = 0;       // new surface -> original part, model units
  double hausdorff_from_original = 0;     // original part -> new surface
  double boundary_distance = 0;           // largest distance of the new boundary (nodes, edge midpoints) to the part's boundary
  glm::dvec3 boundary_distance_at{0.0};   // where on the new boundary it is
  int boundary_edges = 0;                 // of the new mesh (0: closed)
  int feature_edges = 0;                  // creases of the original part (elements meeting at more than feature_angle)
  int sliver_creases = 0;                 // edges of the original left out of those: at a sliver (VolumeParams::sliver_width)
  double feature_distance = 0;            // largest distance of a point of those creases to the new mesh's feature lines: creases and boundary (0: none)
  glm::dvec3 feature_distance_at{0.0};    // that point of the original crease
};

/// The quality a remesh is held to (the bars), distances in voxels: at least
/// `quad_share` quads, no element outside 30..150 degrees but on the part's own sharper corners,
/// Hausdorff both ways within `hausdorff`, the new boundary within `boundary` of the old and
/// every crease within `feature` of a new feature line.
struct RemeshBars {
  double quad_share = 0.98;
  double hausdorff = 1.0;
  double boundary = 0.5;
  double feature = 0.5;
};

/// The bars `f` misses at voxel `voxel`, each as what was measured against the bar
/// ("quads 92.7% < 98%"); empty: all met.
std::vector<std::string> bars_missed(const RemeshFigures& f, double voxel, const RemeshBars& bars = {});

/// The boundary edges of `shells` of `model` (used by one of them), as segments.
std::vector<std::array<glm::dvec3, 2>> part_boundary_segments(const FeModel& model, std::span<const std::int32_t> shells);

/// Measures `mesh` against `shells` of `model` (all shells when empty); creases on both sides
/// where element normals differ by more than `feature_angle` degrees, except at triangles of the
/// part narrower than `sliver_width` (model units) with an angle under 10 degrees.
RemeshFigures measure_remesh(const QuadMesh& mesh, const FeModel& model, std::span<const std::int32_t> shells,
                             Progress& progress = Progress::none(), double feature_angle = 30.0, double sliver_width = 0.0);

}  // namespace tessera::fe
