#extension GL_ARB_conservative_depth : enable
#include "common/lighting.glsl"

#ifdef GL_ARB_conservative_depth
layout(depth_greater) out float gl_FragDepth;  // the box proxy is never behind the cylinder
#endif

flat in vec3 v_p0;
flat in vec3 v_axis;
flat in float v_length;
flat in float v_radius;
flat in vec4 v_color0;
flat in vec4 v_color1;
in vec3 v_ray_origin;
in vec3 v_ray_dir;

uniform mat4 u_proj;
uniform vec3 u_material;

out vec4 frag_color;

void main() {
  vec3 dir = normalize(v_ray_dir);
  vec3 oc = v_ray_origin - v_p0;
  // Components perpendicular to the axis: |a t + b| = r.
  vec3 a = dir - dot(dir, v_axis) * v_axis;
  vec3 b = oc - dot(oc, v_axis) * v_axis;
  float A = dot(a, a);
  if (A < 1e-12) discard;  // looking straight down the axis: the cap sphere covers it
  float B = dot(a, b);
  float C = dot(b, b) - v_radius * v_radius;
  float disc = B * B - A * C;
  if (disc < 0.0) discard;
  float t = (-B - sqrt(disc)) / A;
  vec3 hit = v_ray_origin + t * dir;
  float y = dot(hit - v_p0, v_axis);
  if (y < 0.0 || y > v_length) discard;
  vec3 n = (hit - v_p0 - y * v_axis) / v_radius;
  vec4 clip = u_proj * vec4(hit, 1.0);
  gl_FragDepth = clamp(0.5 * clip.z / clip.w + 0.5, 0.0, 1.0);
  vec4 base = y < 0.5 * v_length ? v_color0 : v_color1;
  frag_color = vec4(shade(base.rgb, n, -dir, u_material), base.a);
}
