#pragma once
// Deviation map (thesis §2.3.2, Fig. 2.18): how far the current mesh lies from a reference
// surface — the mesh as loaded before a repair, or any other model. Unsigned distances from each
// node (and optionally from points sampled on the elements) to the nearest point of the
// reference triangles, through Embree closest-point queries (core/triangle_bvh.hpp); statistics
// and the Hausdorff distance in both directions. docs/deviation.md has the choices and limits.
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "tessera/core/params.hpp"
#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/fe/model/model.hpp"

namespace tessera::fe {

struct DeviationParams {
  std::optional<double> lower;   // colour map: distances at or below are neutral; none = 0; model units
  std::optional<double> upper;   // colour map: top of the ramp; none = the maximum node distance; model units
  bool sample_elements = true;   // also measure points inside the elements (Hausdorff in both directions)
  int samples = 2;               // k: centroids of the k x k sub-triangles, k^2 points per triangle, 2k^2 per quad
  bool backward = true;          // also reference -> current (Hausdorff both ways); off: the map alone
};

inline const FieldTable<DeviationParams> deviation_fields{
    "deviation", "Deviation map: distance of the current mesh to a reference surface (thesis Fig. 2.18)", {
    field<&DeviationParams::lower>("lower", at_least(0.0), "model units", "distances at or below are neutral (none: 0)"),
    field<&DeviationParams::upper>("upper", at_least(0.0), "model units", "top of the colour ramp (none: the largest node distance)"),
    field<&DeviationParams::sample_elements>("sample_elements", "", "also measure points sampled inside the elements, both directions"),
    field<&DeviationParams::samples>("samples", range(1, 32), "per edge", "k: k^2 points per triangle, 2k^2 per quad (sub-triangle centroids)"),
    field<&DeviationParams::backward>("backward", "", "also measure the reference against the current mesh (Hausdorff both ways)"),
}};

/// A triangle soup to measure against (or from): any loaded model or mesh can be one.
struct TriangleSurface {
  std::vector<glm::dvec3> positions;        // global
  std::vector<std::uint32_t> triangles;     // 3 indices into positions each
  std::vector<std::uint8_t> used;           // per position: 1 when a triangle uses it (nodes measured)
};

/// The shells of `model` as triangles (quads split along corners 0-2, as the viewer draws them);
/// positions are every node of the model, so indices are node indices.
TriangleSurface shell_surface(const FeModel& model);

/// Distances along one direction (from the points of A to the surface of B).
struct DistanceStats {
  std::size_t point_count = 0;   // nodes plus samples measured
  double max = 0;                // over nodes and samples = the one-sided Hausdorff distance
  double mean = 0, rms = 0;      // over nodes and samples
};

struct DeviationResult {
  std::vector<double> node_distances;  // per node of `current`; NaN for nodes no shell uses
  std::size_t node_count = 0;          // nodes measured (used by a shell)
  double max = 0, mean = 0, rms = 0;   // over the measured nodes, model units
  DistanceStats forward;               // current -> reference (nodes and, when sampling, samples)
  DistanceStats backward;              // reference -> current (zeros when params.backward is off)
  double hausdorff_forward = 0;        // = forward.max
  double hausdorff_backward = 0;       // = backward.max
  double hausdorff = 0;                // symmetric: the larger of the two
  double lower = 0, upper = 0;         // colour limits in effect (params or automatic)
  Status status;
};

/// The reference prepared once (its BVH), measured against many times: the map of a mesh being
/// edited against the mesh as loaded. Queries from any thread.
class DeviationSolver {
 public:
  explicit DeviationSolver(TriangleSurface reference);  // throws Error(invalid_input) as deviation() reports
  ~DeviationSolver();
  DeviationSolver(const DeviationSolver&) = delete;
  DeviationSolver& operator=(const DeviationSolver&) = delete;
  DeviationResult measure(const TriangleSurface& current, const DeviationParams& params = {},
                          Progress& progress = Progress::none()) const;
  const TriangleSurface& reference() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Distance of `current` to `reference`. The result does not depend on the thread count.
/// \pre both have at least one triangle; otherwise status is invalid_input.
DeviationResult deviation(const TriangleSurface& current, const TriangleSurface& reference,
                          const DeviationParams& params = {}, Progress& progress = Progress::none());
DeviationResult deviation(const FeModel& current, const FeModel& reference, const DeviationParams& params = {},
                          Progress& progress = Progress::none());

/// The sample points of one triangle at density k (k^2 sub-triangle centroids), appended to `out`.
void sample_triangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, int k, std::vector<glm::dvec3>& out);

}  // namespace tessera::fe
