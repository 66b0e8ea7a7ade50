#include "common/lighting.glsl"

in vec3 v_view_pos;
in vec3 v_normal;
in vec4 v_color;

uniform int u_smooth;
uniform int u_color_source;      // 0 uniform, 1 per vertex, 2 per triangle
uniform vec4 u_color;
uniform samplerBuffer u_face_colors;

out vec4 frag_color;

void main() {
  vec3 n = u_smooth != 0 ? normalize(v_normal) : normalize(cross(dFdx(v_view_pos), dFdy(v_view_pos)));
  vec3 v = normalize(-v_view_pos);
  if (dot(n, v) < 0.0) n = -n;  // shells are lit from whichever side is seen
  vec4 base = u_color_source == 1 ? v_color
            : u_color_source == 2 ? texelFetch(u_face_colors, gl_PrimitiveID)
            : u_color;
  frag_color = vec4(shade(base.rgb, n, v, u_material), base.a);
}
