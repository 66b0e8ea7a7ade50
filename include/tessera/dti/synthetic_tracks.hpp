#pragma once
// Synthetic tracks with a tensor per point, for tests, benchmarks and the tubelet docs: helices
// whose principal direction e1 follows the tangent and whose minor axes (e2, e3) turn about it,
// so the elliptical cross-sections of tubelets (docs/tubelets.md) are visible.
#include <vector>

#include <Eigen/Core>

#include "tessera/dti/tensor_volume.hpp"

namespace tessera::dti {

struct HelixParams {
  Eigen::Vector3d center{0, 0, 0};  // of the helix axis' start; the axis is world z
  double radius = 10.0;             // mm
  double pitch = 8.0;               // mm rise per turn
  double turns = 1.5;
  int points_per_turn = 32;
  double twist_turns = 1.0;         // turns of e2/e3 about the tangent over the whole helix
  Eigen::Vector3d eigenvalues{1.7e-3, 0.6e-3, 0.2e-3};  // mm^2/s, l1 > l2 > l3: clearly elliptical
  bool vary_shape = false;          // blend linear -> planar -> spherical along the track (Westin colours)
};

struct SyntheticTracks {
  Tracks tracks;
  std::vector<Tensor6> tensors;  // one per point
};

/// Appends one helix to `out`.
void add_helix(SyntheticTracks& out, const HelixParams& params);

}  // namespace tessera::dti
