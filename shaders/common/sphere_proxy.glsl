// The minimal proxy of anything a sphere bounds (thesis 3.3.3: every SES patch has a tight
// bounding sphere): a 4-vertex strip per instance, the tightest square around the sphere's
// silhouette. Used by the sphere and spherical-triangle passes, and by the torus pass where its
// box cannot be drawn.
#include "common/impostor.glsl"

#ifdef TESSERA_VERTEX_SHADER

// Emits corner `corner_id` (0..3, strip order, counter-clockwise as seen from the eye) of the
// square around the view-space sphere (c, r), or culls the instance when the eye is inside the
// sphere (nothing sensible to draw).
void impostor_emit_sphere_square_corner(vec3 c, float r, int corner_id) {
  vec2 corner = vec2(float(corner_id & 1), float(corner_id >> 1)) * 2.0 - 1.0;
  if (u_orthographic != 0) {
    impostor_emit(c + vec3(corner * r, r));  // near face of the bounding box: depth_greater holds
    return;
  }
  float d = length(c);
  if (d <= r * 1.0001) {
    impostor_cull();
    return;
  }
  vec3 w = c / d;
  vec3 u = normalize(cross(w, abs(w.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));
  vec3 v = cross(u, w);
  // The square sits on the sphere's near tangent plane, sized to the tangent cone's section there:
  // everything inside the sphere lies behind it along every ray, so depth_greater holds.
  float s = r * (d - r) / sqrt(d * d - r * r);
  impostor_emit(c - w * r + (corner.x * u + corner.y * v) * s);
}

// Emits corner gl_VertexID (0..3) of the square around the view-space sphere (c, r).
void impostor_emit_sphere_square(vec3 c, float r) { impostor_emit_sphere_square_corner(c, r, gl_VertexID); }

#endif  // TESSERA_VERTEX_SHADER
