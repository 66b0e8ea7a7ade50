// Polygon meshes: flat or smooth shading, uniform, per-vertex or per-triangle colour.
#include "common/camera.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;

out vec3 v_view_pos;
out vec3 v_normal;
out vec4 v_color;

void main() {
  vec4 p = camera_view_position(a_position);
  v_view_pos = p.xyz;
  v_normal = camera_view_direction(a_normal);
  v_color = a_color;
  gl_Position = u_proj * p;
}
