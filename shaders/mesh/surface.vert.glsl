// Polygon meshes: flat or smooth shading, uniform, per-vertex or per-triangle colour.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;

uniform mat4 u_model_view;
uniform mat4 u_proj;

out vec3 v_view_pos;
out vec3 v_normal;
out vec4 v_color;

void main() {
  vec4 p = u_model_view * vec4(a_position, 1.0);
  v_view_pos = p.xyz;
  v_normal = mat3(u_model_view) * a_normal;  // rigid view: no inverse transpose needed
  v_color = a_color;
  gl_Position = u_proj * p;
}
