#include "cartoon_profile.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tessera::mol::cartoon_detail {

namespace {

// An n-gon of radius r: v34 turned n times by 2π/n about the curve (Fig. 3.12); radial normals
// so the tube shades round.
Profile tube(int sides, float r) {
  Profile p;
  const int n = std::clamp(sides, 3, 255);
  for (int m = 0; m < n; ++m) {
    const float a = 2.0f * std::numbers::pi_v<float> * float(m) / float(n);
    const float c = std::cos(a), s = std::sin(a);
    p.vertices.push_back({r * c, r * s, c, s});
    p.edges.push_back(std::uint8_t(m));
    p.edges.push_back(std::uint8_t((m + 1) % n));
    p.outline.push_back(std::uint8_t(m));
  }
  return p;
}

// A box of half width a and half thickness h (Fig. 3.11): four flat faces, each with its own two
// vertices so the edges stay sharp.
Profile box(float a, float h) {
  Profile p;
  p.vertices = {{a, -h, 1, 0}, {a, h, 1, 0}, {a, h, 0, 1}, {-a, h, 0, 1},
                {-a, h, -1, 0}, {-a, -h, -1, 0}, {-a, -h, 0, -1}, {a, -h, 0, -1}};
  p.edges = {0, 1, 2, 3, 4, 5, 6, 7};
  p.outline = {0, 1, 3, 5};
  return p;
}

// The helix ribbon: flat faces, lateral edges bevelled to a point at half thickness. The bevel's
// outer vertex has the lateral normal and its inner ones the face normal, so the shading turns
// smoothly from face to edge: the "normals that round them" of §3.3.2.
Profile helix(float a, float h) {
  Profile p;
  const float b = std::min(h, a);  // 45° bevels while the ribbon is wider than thick
  p.vertices = {{a, 0, 1, 0}, {a - b, h, 0, 1}, {-(a - b), h, 0, 1}, {-a, 0, -1, 0}, {-(a - b), -h, 0, -1}, {a - b, -h, 0, -1}};
  for (std::uint8_t m = 0; m < 6; ++m) {
    p.edges.push_back(m);
    p.edges.push_back(std::uint8_t((m + 1) % 6));
    p.outline.push_back(m);
  }
  return p;
}

}  // namespace

Profile make_profile(ProfileKind kind, const CartoonParams& params) {
  switch (kind) {
    case ProfileKind::helix: return helix(0.5f * params.helix_width, 0.5f * params.helix_thickness);
    case ProfileKind::strand: return box(0.5f * params.sheet_width, 0.5f * params.sheet_thickness);
    case ProfileKind::arrow: {
      Profile p = box(0.5f * params.arrow_width, 0.5f * params.sheet_thickness);
      p.scale_x = true;
      return p;
    }
    case ProfileKind::nucleic: return tube(params.tube_sides, params.nucleic_radius);
    case ProfileKind::tube: break;
  }
  return tube(params.tube_sides, params.coil_radius);
}

}  // namespace tessera::mol::cartoon_detail
