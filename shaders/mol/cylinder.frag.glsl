// Cylinder impostor: the view ray against the infinite cylinder around the axis, clipped to the
// body between the ends; shared ray, depth and lighting from common/impostor.glsl.
#include "common/impostor.glsl"

flat in vec3 v_p0;
flat in vec3 v_axis;
flat in float v_length;
flat in float v_radius;
flat in vec4 v_color0;
flat in vec4 v_color1;

void main() {
  Ray ray = impostor_ray();
  vec3 oc = ray.origin - v_p0;
  // Components perpendicular to the axis: |a t + b| = r.
  vec3 a = ray.dir - dot(ray.dir, v_axis) * v_axis;
  vec3 b = oc - dot(oc, v_axis) * v_axis;
  float A = dot(a, a);
  if (A < 1e-12) discard;  // looking straight down the axis: the cap sphere covers it
  float B = dot(a, b);
  float C = dot(b, b) - v_radius * v_radius;
  float disc = B * B - A * C;
  if (disc < 0.0) discard;
  vec3 hit = ray.origin + ((-B - sqrt(disc)) / A) * ray.dir;
  float y = dot(hit - v_p0, v_axis);
  if (y < 0.0 || y > v_length) discard;
  impostor_write(ray, hit, (hit - v_p0 - y * v_axis) / v_radius, y < 0.5 * v_length ? v_color0 : v_color1);
}
