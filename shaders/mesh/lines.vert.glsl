// Overlay lines (element edges, boundaries, warping diagonals) of any pixel width.
#include "common/camera.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_color;
layout(location = 2) in float a_width;

out vec4 g_color;
out float g_width;

void main() {
  gl_Position = u_proj * camera_view_position(a_position);
  g_color = a_color;
  g_width = a_width;
}
