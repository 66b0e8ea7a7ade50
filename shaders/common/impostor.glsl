// Ray-cast impostors (thesis 1.1): a pass draws a proxy around its surface and computes the true
// surface per pixel. This snippet holds what every impostor shares, so a pass (sphere, cylinder,
// torus, spherical triangle, tubelet) writes only its own proxy corners and intersection:
//   vertex:   impostor_emit(corner)        clip position and view ray of one proxy corner
//             impostor_cull()              draws nothing for this instance
//   fragment: Ray ray = impostor_ray();    the view ray through this pixel (dir unit length)
//             impostor_write(ray, hit, n, color)   depth through gl_FragDepth, lit colour
//             impostor_light(base, n, ray)         the lighting hook every impostor goes through
// Contract: the proxy is nowhere nearer the eye than the surface it stands for (it bounds the
// surface on the eye's side), so gl_FragDepth is declared depth_greater and the GPU may reject
// hidden proxies before shading. A fragment that misses the surface discards.
// Include this file first in a fragment shader: it opens with an #extension line.
// docs/rendering.md "How to add an impostor" has a worked example.
#ifdef TESSERA_FRAGMENT_SHADER
#extension GL_ARB_conservative_depth : enable
#endif

#include "common/camera.glsl"
#include "common/lighting.glsl"

#ifdef TESSERA_VERTEX_SHADER

out vec3 v_ray_origin;  // view space
out vec3 v_ray_dir;     // view space, not normalised: interpolates linearly across the proxy

// One proxy corner in view space. Perspective rays start at the eye and pass through the corner;
// orthographic rays run along -z from the eye plane.
void impostor_emit(vec3 corner) {
  if (u_orthographic != 0) {
    v_ray_origin = vec3(corner.xy, 0.0);
    v_ray_dir = vec3(0.0, 0.0, -1.0);
  } else {
    v_ray_origin = vec3(0.0);
    v_ray_dir = corner;
  }
  gl_Position = camera_clip(corner);
}

// Every corner outside the clip volume: the instance is not rasterised.
void impostor_cull() { gl_Position = vec4(2.0, 2.0, 2.0, 1.0); }

#endif  // TESSERA_VERTEX_SHADER

#ifdef TESSERA_FRAGMENT_SHADER

#ifdef GL_ARB_conservative_depth
layout(depth_greater) out float gl_FragDepth;  // the proxy bounds the surface on the eye's side
#endif

in vec3 v_ray_origin;
in vec3 v_ray_dir;
out vec4 frag_color;

struct Ray {
  vec3 origin;  // view space
  vec3 dir;     // view space, unit length
};

Ray impostor_ray() { return Ray(v_ray_origin, normalize(v_ray_dir)); }

// The lighting hook: every impostor is lit here, so a change of lighting (or a new term such as
// ambient occlusion) reaches all of them at once. n: unit view-space normal facing the ray.
vec3 impostor_light(vec3 base, vec3 n, Ray ray) { return shade(base, n, -ray.dir, u_material); }

// Finishes a hit at view-space point `hit` with unit normal `n`: writes its depth (default depth
// range) and its lit colour.
void impostor_write(Ray ray, vec3 hit, vec3 n, vec4 color) {
  vec4 clip = u_proj * vec4(hit, 1.0);
  gl_FragDepth = clamp(0.5 * clip.z / clip.w + 0.5, 0.0, 1.0);
  frag_color = vec4(impostor_light(color.rgb, n, ray), color.a);
}

#endif  // TESSERA_FRAGMENT_SHADER
