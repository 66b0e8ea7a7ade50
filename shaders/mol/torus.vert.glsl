// Raycast SES saddle patches (thesis 3.3.3, Figs. 3.18-3.19): the proxy is the box of the patch in
// the torus frame (the annulus sector between the throat and the contact circles, swept over the
// wedge, times the contact circles' z range), one 14-vertex strip per torus drawn with back faces
// culled; where the box reaches the near or far plane (or holds the eye) the square around the
// visibility sphere (common/sphere_proxy.glsl) is drawn instead. What is constant per torus (its
// local frame, the wedge angle, the contact circles, the box) is computed here once.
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
flat out vec4 v_clip;        // early reject: wedge end direction (cos, sin; 0, 0: no wedge test), box radius, margin
flat out vec2 v_clip_z;      // early reject: local z range of the box
flat out vec4 v_color0;
flat out vec4 v_color1;

const float kTwoPi = 6.28318530718;
const float kHalfPi = 1.57079632679;
// Unit-cube corners in strip order (all six faces, outward faces counter-clockwise; as the
// cylinder pass).
const int kStrip[14] = int[14](3, 2, 7, 6, 4, 2, 0, 3, 1, 7, 5, 4, 1, 0);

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

  // The patch: inner-arc points (rho = R - sqrt(r^2 - z^2), both contact points have rho < R) with
  // z between the contact circles, angle in [0, wedge], off the spindle (rho >= 0). Its box: rho
  // from the throat (0 for a spindle) to the larger contact radius, the annulus sector's extremes
  // (the corners and the outer arc's axis crossings), clipped to the visibility sphere's box and
  // widened by a margin that covers single-precision hits the fragment stage accepts.
  float margin = 2e-3 * (R + r);
  float sweep = full ? kTwoPi : wedge;
  float rho_in = max(R - r, 0.0);
  vec2 contact_rho = R - sqrt(max(r * r - contact_z * contact_z, vec2(0.0)));
  float rho_out = min(max(max(contact_rho.x, contact_rho.y), rho_in), R);
  vec2 end_dir = vec2(cos(sweep), sin(sweep));
  vec2 lo = min(vec2(rho_in, 0.0), min(rho_in * end_dir, rho_out * end_dir));
  vec2 hi = max(vec2(rho_out, 0.0), max(rho_in * end_dir, rho_out * end_dir));
  if (sweep >= kHalfPi) hi.y = rho_out;
  if (sweep >= 2.0 * kHalfPi) lo.x = -rho_out;
  if (sweep >= 3.0 * kHalfPi) lo.y = -rho_out;
  vec3 box_lo = max(vec3(lo, min(contact_z.x, contact_z.y)) - margin, vis_local - rvs);
  vec3 box_hi = min(vec3(hi, max(contact_z.x, contact_z.y)) + margin, vis_local + rvs);
  v_clip = vec4(full || wedge > 2.0 * kHalfPi ? vec2(0.0) : end_dir, rho_out + margin, margin);
  v_clip_z = vec2(box_lo.z, box_hi.z);

  // Front faces of the box lie before the patch along every ray (depth_greater holds) as long as
  // the whole box is between the near and far planes (which also puts the eye outside it); back
  // faces are culled by the renderer. Else the old square, corners 0..3, then degenerate.
  mat3 to_view = transpose(to_local);
  vec3 half_size = 0.5 * (box_hi - box_lo);
  vec3 box_center = c + to_view * (0.5 * (box_lo + box_hi));
  float reach = dot(abs(to_view[0] * half_size.x) + abs(to_view[1] * half_size.y) + abs(to_view[2] * half_size.z),
                    vec3(0.0, 0.0, 1.0));
  float p22 = u_proj[2][2], p32 = u_proj[3][2];
  float near_plane = u_orthographic != 0 ? (p32 + 1.0) / p22 : p32 / (p22 - 1.0);
  float far_plane = u_orthographic != 0 ? (p32 - 1.0) / p22 : p32 / (p22 + 1.0);
  bool box_fits = all(lessThanEqual(box_lo, box_hi)) && box_center.z + reach < -near_plane * 1.001 &&
                  box_center.z - reach > -far_plane * 0.999;
  if (!box_fits) {
    impostor_emit_sphere_square_corner(vis, rvs, min(gl_VertexID, 3));
    return;
  }
  int k = kStrip[gl_VertexID];
  vec3 corner = mix(box_lo, box_hi, vec3(float(k & 1), float((k >> 1) & 1), float((k >> 2) & 1)));
  impostor_emit(c + to_view * corner);
}
