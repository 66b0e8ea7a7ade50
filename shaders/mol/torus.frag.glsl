// SES saddle patch: the view ray against the torus in its local frame (quartic of eq. 3.3, the
// stabilised Ferrari solver of common/quartic.glsl); the nearest root on the patch wins: inside
// the visibility sphere (the inner part facing the axis, the thesis' second root), outside the
// spindle sphere of a spindle torus (else the root behind it, the fourth), inside the wedge.
#include "common/impostor.glsl"
#include "common/quartic.glsl"

flat in vec3 v_center;
flat in mat3 v_to_local;
flat in vec4 v_radii;
flat in vec4 v_visibility;
flat in vec3 v_patch;
flat in vec4 v_clip;
flat in vec2 v_clip_z;
flat in vec4 v_color0;
flat in vec4 v_color1;

const float kTwoPi = 6.28318530718;

bool on_patch(vec3 p) {
  vec3 e = p - v_visibility.xyz;
  if (dot(e, e) > v_visibility.w * v_visibility.w) return false;
  if (dot(p, p) < v_radii.z) return false;  // on the spindle
  float phi = atan(p.y, p.x);
  return (phi < 0.0 ? phi + kTwoPi : phi) <= v_patch.x;
}

// Clips the ray interval [span.x, span.y] to the half-space n . p <= limit (p = o + t d).
vec2 clip_half_space(vec2 span, vec3 o, vec3 d, vec3 n, float limit) {
  float dn = dot(n, d), excess = dot(n, o) - limit;
  if (abs(dn) < 1e-20) return excess > 0.0 ? vec2(1.0, 0.0) : span;
  float t = -excess / dn;
  return dn > 0.0 ? vec2(span.x, min(span.y, t)) : vec2(max(span.x, t), span.y);
}

// Early reject, before the quartic: the part of the ray inside the visibility sphere misses the
// slab between the contact circles (widened), the cylinder of the box radius, or, for a wedge of
// at most 180 deg, the wedge (the intersection of two half-spaces, widened by the margin).
bool misses_box(vec3 o, vec3 d, vec2 span) {
  float m = v_clip.w;
  span += vec2(-m, m);
  span = clip_half_space(span, o, d, vec3(0.0, 0.0, 1.0), v_clip_z.y);
  span = clip_half_space(span, o, d, vec3(0.0, 0.0, -1.0), -v_clip_z.x);
  if (v_clip.xy != vec2(0.0)) {
    span = clip_half_space(span, o, d, vec3(0.0, -1.0, 0.0), m);                   // y >= 0
    span = clip_half_space(span, o, d, vec3(-v_clip.y, v_clip.x, 0.0), m);         // end x p <= 0
  }
  if (span.x > span.y) return true;
  // rho <= box radius on the remaining interval: a quadratic in the xy plane.
  float a = dot(d.xy, d.xy), b = dot(o.xy, d.xy), c = dot(o.xy, o.xy) - v_clip.z * v_clip.z;
  if (a < 1e-20) return c > 0.0;
  float h = b * b - a * c;
  if (h < 0.0) return true;
  float sq = sqrt(h);
  return max(span.x, (-b - sq) / a) > min(span.y, (-b + sq) / a);
}

void main() {
  Ray ray = impostor_ray();
  vec3 o = v_to_local * (ray.origin - v_center);
  vec3 d = v_to_local * ray.dir;
  // The patch lies inside the visibility sphere: a miss there is a miss, and its near hit is the
  // base of the ray for the quartic, so the coefficients carry no eye distance (precision).
  vec3 oc = v_visibility.xyz - o;
  float b = dot(oc, d);
  vec3 q = oc - b * d;
  float h = v_visibility.w * v_visibility.w - dot(q, q);
  if (h < 0.0) discard;
  float t0 = max(b - sqrt(h), 0.0);
  if (misses_box(o, d, vec2(t0, b + sqrt(h)))) discard;
  float s = v_radii.w;  // lengths in units of R + r: coefficients of order one
  vec3 os = (o + t0 * d) / s;
  float R = v_radii.x / s, r = v_radii.y / s;
  // (|p|^2 + R^2 - r^2)^2 = 4 R^2 (px^2 + py^2) along p = os + u d, |d| = 1.
  float k = dot(os, os) + R * R - r * r;
  float bo = dot(os, d);
  float R4 = 4.0 * R * R;
  vec4 u;
  float qa = 4.0 * bo, qb = 4.0 * bo * bo + 2.0 * k - R4 * (1.0 - d.z * d.z);
  float qc = 4.0 * bo * k - 2.0 * R4 * dot(os.xy, d.xy), qd = k * k - R4 * dot(os.xy, os.xy);
  int n = quartic_roots(qa, qb, qc, qd, u);
  // Newton steps on the quartic: the factored roots carry single-precision error that put hits
  // just off the patch (pixel-wide cracks on crambin); a step is kept only when it improves.
  for (int i = 0; i < 4; ++i) {
    for (int it = 0; it < 2; ++it) {
      float x = u[i];
      float f = (((x + qa) * x + qb) * x + qc) * x + qd;
      float df = ((4.0 * x + 3.0 * qa) * x + 2.0 * qb) * x + qc;
      if (df == 0.0) break;
      float y = x - f / df;
      if (abs((((y + qa) * y + qb) * y + qc) * y + qd) >= abs(f)) break;
      u[i] = y;
    }
  }
  if (n == 0) discard;
  if (n == 2) u.zw = vec2(1e30);
  // Sorting network: roots front to back.
  u.xy = vec2(min(u.x, u.y), max(u.x, u.y));
  u.zw = vec2(min(u.z, u.w), max(u.z, u.w));
  u.xz = vec2(min(u.x, u.z), max(u.x, u.z));
  u.yw = vec2(min(u.y, u.w), max(u.y, u.w));
  u.yz = vec2(min(u.y, u.z), max(u.y, u.z));
  float t = -1.0;
  vec3 p;
  for (int i = 0; i < 4; ++i) {
    if (i >= n) break;
    p = (os + u[i] * d) * s;
    if (u[i] >= -1e-4 && on_patch(p)) {
      t = t0 + u[i] * s;
      break;
    }
  }
  if (t < 0.0) discard;
  float rho = length(p.xy);
  vec3 tube = vec3(p.xy * (v_radii.x / max(rho, 1e-20)), 0.0);  // the probe centre of this hit
  vec3 n_local = (tube - p) / v_radii.y;
  float side = clamp((p.z - v_patch.y) / max(v_patch.z - v_patch.y, 1e-20), 0.0, 1.0);
  impostor_write(ray, ray.origin + t * ray.dir, n_local * v_to_local, mix(v_color0, v_color1, side));
}
