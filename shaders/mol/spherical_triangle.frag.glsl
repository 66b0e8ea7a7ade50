// Concave SES triangle: the far hit of the view ray with the probe sphere (its inside faces out
// of the molecule), kept inside the three great-circle planes and outside every cutting probe of
// this triangle (the singularity texture, Fig. 3.18d).
#include "common/impostor.glsl"

uniform samplerBuffer u_cutting_probes;  // vec4: centre in batch coordinates, radius

flat in vec4 v_probe;
flat in mat3 v_weights;
flat in vec4 v_color0;
flat in vec4 v_color1;
flat in vec4 v_color2;
flat in uvec2 v_cutting;

void main() {
  Ray ray = impostor_ray();
  vec3 oc = v_probe.xyz - ray.origin;
  float b = dot(oc, ray.dir);
  vec3 q = oc - b * ray.dir;
  float h = v_probe.w * v_probe.w - dot(q, q);
  if (h < 0.0) discard;
  vec3 hit = ray.origin + (b + sqrt(h)) * ray.dir;
  vec3 w = v_weights * (hit - v_probe.xyz);
  if (min(w.x, min(w.y, w.z)) < 0.0) discard;
  // Cutting probes are in batch coordinates: one transform of the hit instead of one per probe.
  vec3 hit_batch = (hit - u_model_view[3].xyz) * mat3(u_model_view);
  for (uint i = 0u; i < v_cutting.y; ++i) {
    vec4 cut = texelFetch(u_cutting_probes, int(v_cutting.x + i));
    vec3 e = hit_batch - cut.xyz;
    if (dot(e, e) < cut.w * cut.w) discard;
  }
  w /= w.x + w.y + w.z;
  vec4 color = w.x * v_color0 + w.y * v_color1 + w.z * v_color2;
  impostor_write(ray, hit, (v_probe.xyz - hit) / v_probe.w, color);
}
