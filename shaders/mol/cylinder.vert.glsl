// Raycast cylinder impostors (bonds): the proxy is the cylinder's bounding box, drawn as one
// 14-vertex strip per instance; the fragment shader intersects the true cylinder. Caps come from
// the sphere impostors at the atoms, so only the body is drawn here.
#include "common/impostor.glsl"

layout(location = 0) in vec4 a_p0_radius;  // start, radius (world units)
layout(location = 1) in vec3 a_p1;         // end
layout(location = 2) in vec4 a_color0;     // first half
layout(location = 3) in vec4 a_color1;     // second half

uniform float u_radius_scale;

flat out vec3 v_p0;       // view space
flat out vec3 v_axis;     // unit axis, view space
flat out float v_length;
flat out float v_radius;
flat out vec4 v_color0;
flat out vec4 v_color1;

// Unit-cube corners in strip order (covers all six faces with 14 vertices).
const int kStrip[14] = int[14](3, 2, 7, 6, 4, 2, 0, 3, 1, 7, 5, 4, 1, 0);

void main() {
  vec3 p0 = camera_view_position(a_p0_radius.xyz).xyz;
  vec3 p1 = camera_view_position(a_p1).xyz;
  float r = a_p0_radius.w * u_radius_scale;
  vec3 axis = p1 - p0;
  float len = length(axis);
  vec3 d = len > 0.0 ? axis / len : vec3(0.0, 0.0, 1.0);
  vec3 u = normalize(cross(d, abs(d.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));
  vec3 v = cross(d, u);
  int c = kStrip[gl_VertexID];
  vec3 corner = vec3(float(c & 1), float((c >> 1) & 1), float((c >> 2) & 1));
  v_p0 = p0;
  v_axis = d;
  v_length = len;
  v_radius = r;
  v_color0 = a_color0;
  v_color1 = a_color1;
  impostor_emit(p0 + d * (corner.z * len) + (u * (2.0 * corner.x - 1.0) + v * (2.0 * corner.y - 1.0)) * r);
}
