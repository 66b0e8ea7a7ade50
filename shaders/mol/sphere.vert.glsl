// Raycast sphere impostors: one 4-vertex proxy per sphere, the tightest square around the
// sphere's silhouette (in the plane through the centre facing the eye), corners from gl_VertexID.
#include "common/impostor.glsl"

layout(location = 0) in vec4 a_center_radius;
layout(location = 1) in vec4 a_color;

uniform float u_radius_scale;

flat out vec4 v_sphere;   // view-space centre, radius
flat out vec4 v_color;

void main() {
  vec3 c = camera_view_position(a_center_radius.xyz).xyz;
  float r = a_center_radius.w * u_radius_scale;
  vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1)) * 2.0 - 1.0;
  v_sphere = vec4(c, r);
  v_color = a_color;
  if (u_orthographic != 0) {
    impostor_emit(c + vec3(corner * r, r));  // near face of the bounding box: depth_greater holds
    return;
  }
  float d = length(c);
  if (d <= r * 1.0001) {  // the eye is inside the sphere: nothing sensible to draw
    impostor_cull();
    return;
  }
  vec3 w = c / d;
  vec3 u = normalize(cross(w, abs(w.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));
  vec3 v = cross(u, w);
  // The proxy sits on the sphere's near tangent plane, sized to the tangent cone's section there,
  // so the true depth is never nearer than the proxy's: the fragment shader declares
  // depth_greater and the hardware may reject hidden spheres before shading them.
  float s = r * (d - r) / sqrt(d * d - r * r);
  impostor_emit(c - w * r + (corner.x * u + corner.y * v) * s);
}
