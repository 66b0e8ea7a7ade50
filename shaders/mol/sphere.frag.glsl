#extension GL_ARB_conservative_depth : enable
#include "common/lighting.glsl"

#ifdef GL_ARB_conservative_depth
layout(depth_greater) out float gl_FragDepth;
#endif

flat in vec4 v_sphere;
flat in vec4 v_color;
in vec3 v_ray_origin;
in vec3 v_ray_dir;

uniform mat4 u_proj;
uniform vec3 u_material;

out vec4 frag_color;

void main() {
  vec3 dir = normalize(v_ray_dir);
  vec3 oc = v_sphere.xyz - v_ray_origin;
  float b = dot(oc, dir);
  vec3 q = oc - b * dir;                       // centre to the ray's closest point: stable for far spheres
  float h = v_sphere.w * v_sphere.w - dot(q, q);
  if (h < 0.0) discard;
  float t = b - sqrt(h);
  vec3 hit = v_ray_origin + t * dir;
  vec3 n = (hit - v_sphere.xyz) / v_sphere.w;
  vec4 clip = u_proj * vec4(hit, 1.0);
  gl_FragDepth = clamp(0.5 * clip.z / clip.w + 0.5, 0.0, 1.0);  // default depth range
  frag_color = vec4(shade(v_color.rgb, n, -dir, u_material), v_color.a);
}
