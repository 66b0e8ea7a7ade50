// Raycast sphere impostors: one 4-vertex proxy per sphere, the tightest square around the
// sphere's silhouette (common/sphere_proxy.glsl), corners from gl_VertexID.
#include "common/sphere_proxy.glsl"

layout(location = 0) in vec4 a_center_radius;
layout(location = 1) in vec4 a_color;

uniform float u_radius_scale;

flat out vec4 v_sphere;   // view-space centre, radius
flat out vec4 v_color;

void main() {
  vec3 c = camera_view_position(a_center_radius.xyz).xyz;
  float r = a_center_radius.w * u_radius_scale;
  v_sphere = vec4(c, r);
  v_color = a_color;
  impostor_emit_sphere_square(c, r);
}
