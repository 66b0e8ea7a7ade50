// Sphere impostor: the view ray against the sphere, in the closest-approach form (stable for
// spheres far from the eye); shared ray, depth and lighting from common/impostor.glsl.
#include "common/impostor.glsl"

flat in vec4 v_sphere;
flat in vec4 v_color;

void main() {
  Ray ray = impostor_ray();
  vec3 oc = v_sphere.xyz - ray.origin;
  float b = dot(oc, ray.dir);
  vec3 q = oc - b * ray.dir;                   // centre to the ray's closest point
  float h = v_sphere.w * v_sphere.w - dot(q, q);
  if (h < 0.0) discard;
  vec3 hit = ray.origin + (b - sqrt(h)) * ray.dir;
  impostor_write(ray, hit, (hit - v_sphere.xyz) / v_sphere.w, v_color);
}
