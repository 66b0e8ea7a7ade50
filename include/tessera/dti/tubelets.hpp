#pragma once
// Hyperstreamline tubelets (thesis §3.7.3): one tubelet per track segment, a tube whose elliptical
// cross-sections have the two minor eigenvalues as semi-axes and turn with e2/e3, ray cast on the
// GPU by sphere tracing (shaders/dti/tubelet.*, docs/tubelets.md). This file makes the plain data;
// the renderer's TubeletBatch takes spans of TubeletArrays.
//
// Local frame of a tubelet (x along the segment, centre at the segment's midpoint): the ellipse
// centres at x = -/+ length/2; the left ellipse has rho = 0 (its semi-axis r1 along y), the right
// one is turned by rho_right about x. Cross-sections are linearly interpolated in x between
// q_l = -length/2 + dl_left and q_r = length/2 - dl_right and constant outside, so each tubelet
// ends in an elliptic cylinder that the sloped cutting plane (bisecting the joint) cuts exactly
// where its neighbour's mirror image is cut: consecutive tubelets join without cracks.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <glm/glm.hpp>

#include "tessera/core/color.hpp"
#include "tessera/dti/tensor_volume.hpp"

namespace tessera::dti {

enum class TubeletColoring {
  direction,  // |e1| as RGB (x red, y green, z blue), the DTI convention
  westin,     // cl green, cp yellow, cs red, blended by the Westin measures
};

enum class RadiusMapping { sqrt_eigenvalue, linear_eigenvalue };
enum class RadiusNormalisation {
  global,     // eigenvalues divided by the largest l1 over all tracks given to build_tubelets
  per_track,  // ... by the largest l1 along each track (every track equally thick at its thickest)
};

struct TubeletParams {
  // Semi-axis = radius_scale * f(l / l_ref), f = sqrt or identity, l_ref per `normalisation`.
  // 1 mm with sqrt: white matter (l1 1.7e-3, l2 0.4e-3, l3 0.3e-3 mm^2/s) gives 0.49 / 0.42 mm per
  // track, 0.37 / 0.32 mm against a whole-brain l_ref with CSF (3e-3).
  double radius_scale = 1.0;  // mm
  RadiusMapping mapping = RadiusMapping::sqrt_eigenvalue;
  RadiusNormalisation normalisation = RadiusNormalisation::global;
  double min_radius = 0.05;  // mm: keeps planar/degenerate tensors visible
  TubeletColoring coloring = TubeletColoring::direction;
};

/// One tubelet, world frame (double precision; the GPU record is TubeletArrays).
struct Tubelet {
  Eigen::Vector3d center{0, 0, 0};                          // midpoint of the two ellipse centres
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // local -> world: columns x_t, y_t, z_t
  double r1_left = 0, r2_left = 0, r1_right = 0, r2_right = 0;  // semi-axes along (rotated) y and z
  double rho_right = 0;       // rad, in (-pi/2, pi/2]: right ellipse turned about x (rho_left = 0)
  double length = 0;          // between the ellipse centres
  Eigen::Vector3d normal_left{-1, 0, 0}, normal_right{1, 0, 0};  // cutting planes E_l, E_r, local frame, outward
  double dl_left = 0, dl_right = 0;  // eq. 3.10: how far each cut reaches past its ellipse centre along x
  double length_total() const { return length + dl_left + dl_right; }  // eq. 3.10
  Rgba color_left = 0, color_right = 0;
};

/// The GPU record, one element per tubelet in each array (struct of arrays, as the batches).
struct TubeletArrays {
  glm::dvec3 origin{0.0};                // positions are relative to it
  std::vector<glm::vec4> center_length;  // centre, length
  std::vector<glm::vec4> orientation;    // unit quaternion (x, y, z, w), local -> world
  std::vector<glm::vec4> radii;          // r1l r2l r1r r2r
  std::vector<glm::vec4> plane_left;     // local outward normal of E_l, w = dl_left
  std::vector<glm::vec4> plane_right;    // local outward normal of E_r, w = dl_right
  std::vector<float> rho_right;
  std::vector<Rgba> colors;              // 2 per tubelet: left, right
  std::size_t size() const { return center_length.size(); }
  /// Bytes per tubelet on the GPU (the thesis uploads 644).
  static constexpr std::size_t bytes_per_tubelet = 5 * sizeof(glm::vec4) + sizeof(float) + 2 * sizeof(Rgba);
};

/// Tubelets of every track with a tensor per point (tensors[i] belongs to tracks.points[i], world
/// frame). Repeated points are skipped; a track of fewer than two distinct points gives none.
std::vector<Tubelet> build_tubelets(const Tracks& tracks, std::span<const Tensor6> tensors, const TubeletParams& params = {});

TubeletArrays to_arrays(std::span<const Tubelet> tubelets, const glm::dvec3& origin = glm::dvec3(0.0));

/// Semi-axis r(x, phi) of the cross-section at local x towards the local direction angle phi
/// (from y_t towards z_t), eq. 3.7/3.8 with the interpolation clamped to [q_l, q_r].
double tubelet_radius(const Tubelet& t, double x, double phi);
/// Eq. 3.9 at a world point: sqrt(py^2 + pz^2) - r(x, phi) in the local frame (< 0 inside).
double tubelet_radial_distance(const Tubelet& t, const Eigen::Vector3d& world);
/// Inside both cutting planes (world point).
bool tubelet_between_planes(const Tubelet& t, const Eigen::Vector3d& world, double tolerance = 1e-9);

/// The streamline mode: one segment per consecutive point pair, coloured as the tubelets.
struct StreamlineArrays {
  glm::dvec3 origin{0.0};
  std::vector<glm::vec3> positions;  // 2 per segment
  std::vector<Rgba> colors;          // 1 per segment
};
StreamlineArrays build_streamlines(const Tracks& tracks, std::span<const Tensor6> tensors, TubeletColoring coloring,
                                   const glm::dvec3& origin = glm::dvec3(0.0));

/// Colour of one tensor under `coloring` (the eigensystem's values and e1).
Rgba tensor_color(const Tensor6& tensor, TubeletColoring coloring);

}  // namespace tessera::dti
