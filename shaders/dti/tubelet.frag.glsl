// Tubelet sphere tracing (thesis 3.7.4): the view ray in the tubelet's local frame starts where it
// enters the worst-case cylinder and steps by the radial distance of eq. 3.9, d_tmp =
// |p_yz| - r(x, phi), until |d_tmp| < omega, within the part of the ray between E_l and E_r (the
// neighbour draws the rest); the normal is eq. 3.11, depth and light come from
// common/impostor.glsl.
// Adaptive step: d_tmp shrinks along the ray at the rate the ray approaches the axis, so each step
// is d_tmp over that rate (the factor capped at u_max_step_scale), a Newton step on |p_yz|. The
// thesis' factor (1 - cos) + 1 for rays nearly along x is the same idea in two levels; see
// docs/tubelets.md "Step rule".
#include "common/impostor.glsl"

flat in vec3 v_center;
flat in mat3 v_to_local;
flat in vec4 v_radii;
flat in vec4 v_plane_left;
flat in vec4 v_plane_right;
flat in vec3 v_shape;
flat in vec4 v_color0;
flat in vec4 v_color1;

uniform int u_max_steps;          // 32: iterations before the pixel is given up
uniform float u_hit_tolerance;    // omega as a fraction of the largest radius (1e-3)
uniform float u_max_step_scale;   // cap of the adaptive step factor (2)

// Interpolation range [q_l, q_r] along x and the parameter s in [0, 1] at x.
vec2 tubelet_range() { return vec2(-v_shape.x + v_plane_left.w, v_shape.x - v_plane_right.w); }
float tubelet_s(float x) {
  vec2 q = tubelet_range();
  if (q.y - q.x <= 1e-6 * v_shape.x) return x < 0.5 * (q.x + q.y) ? 0.0 : 1.0;  // shorter than its cuts
  return clamp((x - q.x) / (q.y - q.x), 0.0, 1.0);
}

// The cross-section at p.x: semi-axes, turn, and the ellipse angle psi of p's direction (as cos, sin).
struct Section {
  float r1, r2, rho, s;
  vec2 dir;  // unit (cos theta, sin theta) of p about x
  vec2 cs;   // (cos psi, sin psi), psi = theta - rho
  float d;   // sqrt(r2^2 cos^2 psi + r1^2 sin^2 psi)
  float r;   // eq. 3.7: r1 r2 / d
};

Section tubelet_section(vec3 p) {
  Section sec;
  sec.s = tubelet_s(p.x);
  sec.r1 = mix(v_radii.x, v_radii.z, sec.s);
  sec.r2 = mix(v_radii.y, v_radii.w, sec.s);
  sec.rho = sec.s * v_shape.y;
  float len = length(p.yz);
  sec.dir = len > 0.0 ? p.yz / len : vec2(1.0, 0.0);
  float cr = cos(sec.rho), sr = sin(sec.rho);
  sec.cs = vec2(sec.dir.x * cr + sec.dir.y * sr, sec.dir.y * cr - sec.dir.x * sr);
  sec.d = sqrt(sec.r2 * sec.r2 * sec.cs.x * sec.cs.x + sec.r1 * sec.r1 * sec.cs.y * sec.cs.y);
  sec.r = sec.r1 * sec.r2 / sec.d;
  return sec;
}

// Eq. 3.11: N' = dX/dpsi x dX/dx for X(x, psi) = (x, r cos(rho + psi), r sin(rho + psi)), outward.
vec3 tubelet_normal(vec3 p) {
  Section sec = tubelet_section(p);
  vec2 q = tubelet_range();
  float inside = (sec.s > 0.0 && sec.s < 1.0 && q.y > q.x) ? 1.0 / (q.y - q.x) : 0.0;  // ds/dx
  float c = sec.cs.x, sn = sec.cs.y, d3 = sec.d * sec.d * sec.d;
  float r_psi = -sec.r * (sec.r1 * sec.r1 - sec.r2 * sec.r2) * sn * c / (sec.d * sec.d);
  float r_x = inside * ((sec.r2 * sec.r2 * sec.r2 * c * c / d3) * (v_radii.z - v_radii.x) +
                        (sec.r1 * sec.r1 * sec.r1 * sn * sn / d3) * (v_radii.w - v_radii.y));
  float rho_x = inside * v_shape.y;
  vec2 radial = sec.dir, tangential = vec2(-sec.dir.y, sec.dir.x);
  vec3 d_psi = vec3(0.0, r_psi * radial + sec.r * tangential);
  vec3 d_x = vec3(1.0, r_x * radial + sec.r * rho_x * tangential);
  vec3 n = cross(d_psi, d_x);
  return dot(n.yz, radial) < 0.0 ? -n : n;
}

void main() {
  Ray ray = impostor_ray();
  vec3 o = v_to_local * (ray.origin - v_center);
  vec3 d = v_to_local * ray.dir;
  float rmax = v_shape.z;
  // Start: where the ray enters the worst-case cylinder between the cutting planes. Clipping to
  // the planes first (rather than discarding a hit beyond them) draws the union of neighbours:
  // a ray that grazes the part of this tube beyond E_r still finds the part before it.
  float t0 = 0.0, t1 = 1e30;
  vec3 ends[2] = vec3[2](vec3(-v_shape.x, 0.0, 0.0), vec3(v_shape.x, 0.0, 0.0));
  vec3 normals[2] = vec3[2](v_plane_left.xyz, v_plane_right.xyz);
  for (int k = 0; k < 2; ++k) {
    float side = dot(normals[k], o - ends[k]), speed = dot(normals[k], d);  // inside: side <= 0
    if (abs(speed) < 1e-8) {
      if (side > 0.0) discard;
    } else if (speed > 0.0) {
      t1 = min(t1, -side / speed);
    } else {
      t0 = max(t0, -side / speed);
    }
  }
  float A = dot(d.yz, d.yz), B = dot(o.yz, d.yz), C = dot(o.yz, o.yz) - rmax * rmax;
  if (A < 1e-12) {
    if (C > 0.0) discard;
  } else {
    float disc = B * B - A * C;
    if (disc < 0.0) discard;
    float sq = sqrt(disc);
    t0 = max(t0, (-B - sq) / A);
    t1 = min(t1, (-B + sq) / A);
  }
  if (t0 > t1) discard;

  float omega = u_hit_tolerance * rmax;
  float rate_floor = 1.0 / u_max_step_scale;
  // March from outside; once a step lands inside, the root is bracketed by the last outside and
  // inside points and regula falsi (Illinois: the stale end's value halved) closes in. d_tmp of
  // an ellipse is not convex along the ray, so the marching alone can overshoot and oscillate.
  float t = t0, t_out = t0, f_out = 0.0, t_in = t0, f_in = 0.0;
  bool bracketed = false, hit = false;
  int side = 0;
  for (int i = 0; i < u_max_steps; ++i) {
    vec3 p = o + t * d;
    float len = length(p.yz);
    float f = len - tubelet_section(p).r;
    if (abs(f) < omega) {
      hit = true;
      break;
    }
    if (f > 0.0) {
      if (side == 1) f_in *= 0.5;
      t_out = t;
      f_out = f;
      side = 1;
    } else {
      if (i == 0) break;  // enters through a cut already inside the tube: hidden, or an open end
      if (side == -1) f_out *= 0.5;
      t_in = t;
      f_in = f;
      side = -1;
      bracketed = true;
    }
    if (bracketed) {
      t = t_out + (t_in - t_out) * f_out / (f_out - f_in);
    } else {
      // How fast the ray nears the axis. Leaving it, the ray may still meet the far side of a
      // turned ellipse: then the plain d_tmp step of the thesis, until it leaves the cylinder.
      float rate = len > 0.0 ? -dot(d.yz, p.yz) / len : 1.0;
      float next = t + (rate > 0.0 ? f / max(rate, rate_floor) : f);
      // A step past the interval's end stops on it first: a hit just before a cutting plane is
      // this tubelet's (the neighbour starts inside there and draws nothing: no crack).
      if (next > t1) {
        if (t >= t1) break;  // still outside at the end: missed
        next = t1;
      }
      t = next;
    }
  }
  if (!hit) discard;
  vec3 p = o + t * d;
  if (dot(v_plane_left.xyz, p - vec3(-v_shape.x, 0.0, 0.0)) > omega ||
      dot(v_plane_right.xyz, p - vec3(v_shape.x, 0.0, 0.0)) > omega)
    discard;
  mat3 to_view = transpose(v_to_local);
  vec3 n = normalize(to_view * tubelet_normal(p));
  if (dot(n, ray.dir) > 0.0) n = -n;
  impostor_write(ray, v_center + to_view * p, n, mix(v_color0, v_color1, tubelet_s(p.x)));
}
