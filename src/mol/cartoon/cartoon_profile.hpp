#pragma once
// Cross-sections of the cartoon (thesis Figs. 3.11, 3.12), in the plane of a ring: x along the
// ribbon's width (the C→O direction, v34 of Fig. 3.10), y along its thickness (v34 × v15). Corners
// run counter-clockwise seen from ahead along the curve, so side quads built from them face out.
#include <cstdint>
#include <vector>

#include "tessera/mol/cartoon/cartoon.hpp"

namespace tessera::mol::cartoon_detail {

enum class ProfileKind : std::uint8_t { tube, helix, strand, arrow, nucleic };

struct ProfileVertex {
  float x = 0, y = 0;    // Å in the ring plane
  float nx = 0, ny = 0;  // unit normal in the ring plane
};

struct Profile {
  std::vector<ProfileVertex> vertices;  // one ring
  std::vector<std::uint8_t> edges;      // pairs of ring vertices joined by a quad to the next ring
  std::vector<std::uint8_t> outline;    // ring vertices of the convex end cap, counter-clockwise
  bool scale_x = false;                 // the arrow: x scaled per ring, side normals tilted
};

/// The cross-section of `kind` under `params` (the arrow at its base width arrow_width).
Profile make_profile(ProfileKind kind, const CartoonParams& params);

}  // namespace tessera::mol::cartoon_detail
