// Expands each segment into a screen-space quad: core profile has no wide lines.
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;

uniform vec2 u_viewport;

in vec4 g_color[];
in float g_width[];
out vec4 f_color;

void main() {
  vec4 a = gl_in[0].gl_Position, b = gl_in[1].gl_Position;
  if (a.w <= 0.0 || b.w <= 0.0) return;  // behind the eye
  vec2 sa = a.xy / a.w * u_viewport, sb = b.xy / b.w * u_viewport;
  vec2 d = sb - sa;
  float len = length(d);
  vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
  vec2 off = vec2(-dir.y, dir.x) * max(g_width[0], 1.0) / u_viewport;  // half width in NDC*2 units
  f_color = g_color[0];
  gl_Position = vec4(a.xy + off * a.w, a.zw); EmitVertex();
  gl_Position = vec4(a.xy - off * a.w, a.zw); EmitVertex();
  gl_Position = vec4(b.xy + off * b.w, b.zw); EmitVertex();
  gl_Position = vec4(b.xy - off * b.w, b.zw); EmitVertex();
  EndPrimitive();
}
