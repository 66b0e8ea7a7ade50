// Raycast SES saddle patches (thesis 3.3.3, Figs. 3.18-3.19): the proxy is the square around the
// visibility sphere (common/sphere_proxy.glsl); what is constant per torus (its local frame, the
// wedge angle, the contact circles) is computed here once, not per fragment.
#include "common/sphere_proxy.glsl"

layout(location = 0) in vec4 a_center_major;      // centre, major radius R
layout(location = 1) in vec4 a_axis_minor;        // unit axis (atom 0 to atom 1), minor radius r
layout(location = 2) in vec4 a_visibility;        // visibility sphere centre, radius
layout(location = 3) in vec4 a_wedge_start_full;  // unit start direction; w = 1: full revolution
layout(location = 4) in vec3 a_wedge_end;         // unit end direction
layout(location = 5) in vec4 a_color0;            // atom 0 side
layout(location = 6) in vec4 a_color1;            // atom 1 side

flat out vec3 v_center;      // torus centre, view space
flat out mat3 v_to_local;    // view directions to the torus frame: x = wedge start, z = axis
flat out vec4 v_radii;       // R, r, spindle sphere radius^2 (0 for a ring torus), quartic scale R + r
flat out vec4 v_visibility;  // visibility sphere in the torus frame: centre, radius
flat out vec3 v_patch;       // wedge angle (rad, > 2 pi: full), local z of the atom 0 and atom 1 contact circles
flat out vec4 v_color0;
flat out vec4 v_color1;

const float kTwoPi = 6.28318530718;

void main() {
  float R = a_center_major.w, r = a_axis_minor.w;
  vec3 c = camera_view_position(a_center_major.xyz).xyz;
  vec3 z = normalize(camera_view_direction(a_axis_minor.xyz));
  vec3 start = camera_view_direction(a_wedge_start_full.xyz);
  vec3 x = start - dot(start, z) * z;
  bool full = a_wedge_start_full.w > 0.5 || dot(x, x) < 1e-12;
  if (dot(x, x) < 1e-12) x = cross(z, abs(z.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0));
  x = normalize(x);
  vec3 y = cross(z, x);  // right-handed about the axis from the wedge start
  mat3 to_local = transpose(mat3(x, y, z));
  vec3 end = to_local * camera_view_direction(a_wedge_end);
  float wedge = atan(end.y, end.x);
  if (wedge < 0.0) wedge += kTwoPi;

  vec3 vis = camera_view_position(a_visibility.xyz).xyz;
  vec3 vis_local = to_local * (vis - c);
  // The contact circles are where the tube meets the visibility sphere (eq. 3.4 puts both on it).
  // In a meridian plane (rho, z): the tube circle about (R, 0) of radius r against the circle
  // about (0, zc) of radius rvs; the chord between them gives the two z.
  float zc = vis_local.z, rvs = a_visibility.w;
  float dist = max(sqrt(R * R + zc * zc), 1e-20);
  float along = (r * r - rvs * rvs + dist * dist) / (2.0 * dist);
  float half_chord = sqrt(max(r * r - along * along, 0.0));
  vec2 contact_z = vec2(along * zc - half_chord * R, along * zc + half_chord * R) / dist;

  v_center = c;
  v_to_local = to_local;
  v_radii = vec4(R, r, max(r * r - R * R, 0.0), R + r);
  v_visibility = vec4(vis_local, rvs);
  v_patch = vec3(full ? 2.0 * kTwoPi : wedge, contact_z);
  v_color0 = a_color0;
  v_color1 = a_color1;
  impostor_emit_sphere_square(vis, rvs);
}
