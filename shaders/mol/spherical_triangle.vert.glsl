// Raycast concave spherical triangles of the SES (thesis 3.3.3): the proxy is the square around
// the patch's bounding sphere (common/sphere_proxy.glsl). The triangle lies in the cap the plane
// of its vertices cuts off the probe (a cap under a hemisphere holds the geodesic triangle of its
// boundary points), and that cap lies in the sphere through the vertices' circumcircle, centred
// on it: the tightest bound that needs no search.
#include "common/sphere_proxy.glsl"

layout(location = 0) in vec4 a_probe;     // centre, radius
layout(location = 1) in vec3 a_vertex0;
layout(location = 2) in vec3 a_vertex1;
layout(location = 3) in vec3 a_vertex2;
layout(location = 4) in vec4 a_color0;
layout(location = 5) in vec4 a_color1;
layout(location = 6) in vec4 a_color2;
layout(location = 7) in uvec2 a_cutting;  // first, count into u_cutting_probes

flat out vec4 v_probe;      // view-space centre, radius
flat out mat3 v_weights;    // rows: hit - centre to the barycentric weights of the three vertices
flat out vec4 v_color0;
flat out vec4 v_color1;
flat out vec4 v_color2;
flat out uvec2 v_cutting;

void main() {
  vec3 c = camera_view_position(a_probe.xyz).xyz;
  float r = a_probe.w;
  vec3 p0 = camera_view_position(a_vertex0).xyz, p1 = camera_view_position(a_vertex1).xyz,
       p2 = camera_view_position(a_vertex2).xyz;
  mat3 corners = mat3(p0 - c, p1 - c, p2 - c);
  float det = determinant(corners);
  // The weights w = A^-1 (hit - c) of A = (a0 a1 a2): all >= 0 inside the three planes through the
  // centre and each pair of vertices, and (normalised) the colour blend.
  v_weights = inverse(corners);
  v_probe = vec4(c, r);
  v_color0 = a_color0;
  v_color1 = a_color1;
  v_color2 = a_color2;
  v_cutting = a_cutting;
  if (abs(det) < 1e-12 * r * r * r) {  // vertices on one great circle: no area
    impostor_cull();
    return;
  }
  vec3 n = normalize(cross(p1 - p0, p2 - p0));
  float dist = dot(n, p0 - c);  // probe centre to the vertex plane
  impostor_emit_sphere_square(c + dist * n, sqrt(max(r * r - dist * dist, 0.0)));
}
