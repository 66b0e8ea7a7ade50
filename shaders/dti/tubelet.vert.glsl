// Hyperstreamline tubelets (thesis 3.7.4, docs/tubelets.md): the proxy is the box of the worst-case
// cylinder in the tubelet's local frame (x from -length/2 - dl_left to length/2 + dl_right, y and z
// within the largest radius), one 14-vertex strip per tubelet drawn with back faces culled, as the
// tori. The thesis' point sprite sized to the projected box needs a square bigger than the box's
// silhouette; the box's front faces are the tighter bound and keep depth_greater. What is constant
// per tubelet (its frame in view space, the box) is computed here once.
#include "common/impostor.glsl"

layout(location = 0) in vec4 a_center_length;  // centre, length between the ellipse centres
layout(location = 1) in vec4 a_orientation;    // unit quaternion (x, y, z, w), local to batch frame
layout(location = 2) in vec4 a_radii;          // r1 left, r2 left, r1 right, r2 right
layout(location = 3) in vec4 a_plane_left;     // outward normal of E_l (local), dl_left
layout(location = 4) in vec4 a_plane_right;    // outward normal of E_r (local), dl_right
layout(location = 5) in float a_rho_right;     // right ellipse's turn about x
layout(location = 6) in vec4 a_color0;         // left end
layout(location = 7) in vec4 a_color1;         // right end

flat out vec3 v_center;      // view space
flat out mat3 v_to_local;    // view directions to the local frame
flat out vec4 v_radii;
flat out vec4 v_plane_left;
flat out vec4 v_plane_right;
flat out vec3 v_shape;       // half length, rho_right, largest radius
flat out vec4 v_color0;
flat out vec4 v_color1;

// Unit-cube corners in strip order (all six faces, outward faces counter-clockwise; as the
// cylinder and torus passes).
const int kStrip[14] = int[14](3, 2, 7, 6, 4, 2, 0, 3, 1, 7, 5, 4, 1, 0);

vec3 quat_rotate(vec4 q, vec3 v) { return v + 2.0 * cross(q.xyz, cross(q.xyz, v) + q.w * v); }

void main() {
  vec4 q = normalize(a_orientation);
  mat3 to_view = mat3(u_model_view) * mat3(quat_rotate(q, vec3(1.0, 0.0, 0.0)), quat_rotate(q, vec3(0.0, 1.0, 0.0)),
                                           quat_rotate(q, vec3(0.0, 0.0, 1.0)));
  vec3 c = camera_view_position(a_center_length.xyz).xyz;
  float half_len = 0.5 * a_center_length.w;
  float rmax = max(max(a_radii.x, a_radii.y), max(a_radii.z, a_radii.w));
  v_center = c;
  v_to_local = transpose(to_view);
  v_radii = a_radii;
  v_plane_left = a_plane_left;
  v_plane_right = a_plane_right;
  v_shape = vec3(half_len, a_rho_right, rmax);
  v_color0 = a_color0;
  v_color1 = a_color1;
  // A margin for the hits the fragment stage accepts within its tolerance.
  float margin = 2e-3 * rmax;
  vec3 lo = vec3(-half_len - a_plane_left.w, -rmax, -rmax) - margin;
  vec3 hi = vec3(half_len + a_plane_right.w, rmax, rmax) + margin;
  int k = kStrip[gl_VertexID];
  impostor_emit(c + to_view * mix(lo, hi, vec3(float(k & 1), float((k >> 1) & 1), float((k >> 2) & 1))));
}
