#pragma once
// Per-element shape metrics of thesis §2.1.2 plus Verdict's skew, taper and scaled Jacobian,
// computed from corner points alone (docs/quality.md gives every definition and convention).
//
// Conventions follow Verdict (VTK vtkMeshQuality) wherever Verdict defines the metric, so VTK can
// serve as an oracle: edges e_i = p_{i+1} - p_i, corner normals c_i = e_{i-1} x e_i, degenerate
// elements get Verdict's saturated values. Pure functions: no allocation, safe on any thread.
#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <string_view>

namespace tessera::fe {

enum class Metric : std::uint8_t {
  distortion,       // shorter / longer diagonal (quads); shortest / longest median (triangles); 1 ideal
  aspect,           // shortest / longest edge (thesis "aspect ratio"); 1 ideal
  edge_ratio,       // longest / shortest edge (Verdict and solvers print this one); 1 ideal
  min_angle,        // smallest interior angle, degrees
  max_angle,        // largest interior angle, degrees (Verdict: 360 - angle when a corner is reflex)
  warping,          // largest angle between the triangle normals of the two diagonal splits, degrees; 0 for triangles
  skew,             // Verdict quad skew |cos| between the principal axes, 0 ideal; NaN for triangles
  taper,            // Verdict quad taper, 0 ideal; NaN for triangles
  scaled_jacobian,  // Verdict scaled Jacobian (min corner area / edge product), 1 ideal
};
inline constexpr int metric_count = 9;
inline constexpr std::array<Metric, metric_count> all_metrics{
    Metric::distortion, Metric::aspect,  Metric::edge_ratio, Metric::min_angle,      Metric::max_angle,
    Metric::warping,    Metric::skew,    Metric::taper,      Metric::scaled_jacobian};

/// "distortion", "aspect", "edge_ratio", "min_angle", ... (the keys of the JSON report).
const char* metric_name(Metric metric);
std::optional<Metric> metric_from_name(std::string_view name);
/// Unit for labels: "deg" for angles, "" for ratios.
const char* metric_unit(Metric metric);

/// All metrics of one element. Not-applicable metrics (skew, taper of triangles) are NaN; all are
/// NaN when a corner is not finite (compute_quality then flags every criterion as failing).
struct ElementQuality {
  double distortion = 1;       // see Metric
  double aspect = 1;
  double edge_ratio = 1;
  double min_angle_deg = 90;
  double max_angle_deg = 90;
  double warping_deg = 0;
  double skew = 0;
  double taper = 0;
  double scaled_jacobian = 1;
  double value(Metric metric) const;
};

/// Warping of each diagonal split of a quad: split02 cuts along corners 0-2 (triangles 012, 230),
/// split13 along corners 1-3 (triangles 123, 301). Degrees; 90 where a triangle is degenerate.
struct QuadWarpSplits {
  double split02_deg = 0;
  double split13_deg = 0;
};

ElementQuality quad_quality(const std::array<glm::dvec3, 4>& p);
ElementQuality tria_quality(const std::array<glm::dvec3, 3>& p);
QuadWarpSplits quad_warp_splits(const std::array<glm::dvec3, 4>& p);

}  // namespace tessera::fe
